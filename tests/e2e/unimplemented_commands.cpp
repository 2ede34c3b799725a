// Every Vulkan 1.3 command can be resolved and called, also where the driver does not implement
// it yet (issue 10, item 6: a graphics test harness crashed because the loader's trampolines
// jumped to a null pointer). An ordinary program, through the system loader:
//   1. resolves every core 1.0-1.3 command by name (the list the build derives from vk.xml):
//      device-level ones with vkGetDeviceProcAddr, which hands back the driver's own pointers,
//      instance-level ones with vkGetInstanceProcAddr; none may be null;
//   2. calls graphics commands vksim does not have yet (vkCreateRenderPass, vkCreateRenderPass2,
//      vkCreateGraphicsPipelines, vkCmdDraw): each must fail with VK_ERROR_FEATURE_NOT_PRESENT,
//      clear its output handles and name itself to the debug messenger; a command buffer that
//      recorded vkCmdDraw must fail vkEndCommandBuffer and vkQueueSubmit the same way, and work
//      again after a reset. Destroying VK_NULL_HANDLE stays silent.
// With --validate, VK_LAYER_KHRONOS_validation is on and only calls that are valid usage are
// made (step 2 keeps the two render-pass creations); any layer message fails the run.
// When graphics lands, these commands become implemented and this test must pick others.
//
//   unimplemented_commands <core_commands.txt> [--validate]
#include <fstream>
#include <set>

#include "client_program.h"

namespace {

// Commands that need no instance: vkGetInstanceProcAddr(NULL, name) resolves them.
bool IsGlobal(const std::string& name) {
  static const std::set<std::string> kGlobalCommands = {
      "vkCreateInstance", "vkEnumerateInstanceExtensionProperties",
      "vkEnumerateInstanceLayerProperties", "vkEnumerateInstanceVersion"};
  return kGlobalCommands.count(name) != 0;
}

// Commands a VkInstance (not a VkDevice) dispatches: vkGetDeviceProcAddr returns null for them.
bool IsInstanceLevel(const std::string& name) {
  static const std::set<std::string> kInstanceCommands = {
      "vkDestroyInstance", "vkEnumeratePhysicalDevices", "vkGetInstanceProcAddr",
      "vkCreateDevice", "vkEnumerateDeviceExtensionProperties",
      "vkEnumerateDeviceLayerProperties", "vkEnumeratePhysicalDeviceGroups"};
  return kInstanceCommands.count(name) != 0 || name.rfind("vkGetPhysicalDevice", 0) == 0;
}

VkRenderPassCreateInfo EmptyRenderPass(VkSubpassDescription* subpass) {
  *subpass = {};
  subpass->pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.subpassCount = 1;
  info.pSubpasses = subpass;
  return info;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <core_commands.txt> [--validate]\n", argv[0]);
    return 2;
  }
  const bool validate = client::HasArgument(argc, argv, "--validate");
  client::Checklist checks;
  client::Instance instance("unimplemented_commands", validate);
  VkDevice device = instance.CreateComputeDevice();

  // 1. Every core command resolves.
  std::ifstream list(argv[1]);
  std::string name;
  size_t resolved = 0, total = 0;
  while (std::getline(list, name)) {
    if (name.empty()) continue;
    ++total;
    const PFN_vkVoidFunction function =
        IsGlobal(name)          ? vkGetInstanceProcAddr(VK_NULL_HANDLE, name.c_str())
        : IsInstanceLevel(name) ? vkGetInstanceProcAddr(instance.handle(), name.c_str())
                                : vkGetDeviceProcAddr(device, name.c_str());
    if (function != nullptr) {
      ++resolved;
    } else {
      checks.Check(false, name + " resolves to a function");
    }
  }
  checks.Check(total >= 200, "the command list has every core command (" +
                                 std::to_string(total) + " names)");
  checks.Check(resolved == total, std::to_string(resolved) + " of " + std::to_string(total) +
                                      " core commands resolve to non-null functions");

  // 2. Unimplemented commands fail cleanly.
  client::Messages& heard = instance.messages();
  VkSubpassDescription subpass;
  const VkRenderPassCreateInfo render_pass_info = EmptyRenderPass(&subpass);
  auto render_pass = reinterpret_cast<VkRenderPass>(uintptr_t{0xdead});
  VkResult r = vkCreateRenderPass(device, &render_pass_info, nullptr, &render_pass);
  checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
               "vkCreateRenderPass returns VK_ERROR_FEATURE_NOT_PRESENT (" + std::to_string(r) + ")");
  checks.Check(render_pass == VK_NULL_HANDLE, "vkCreateRenderPass leaves a null handle");
  checks.Check(heard.DriverSaid("vkCreateRenderPass is not implemented"),
               "the debug messenger hears that vkCreateRenderPass is not implemented");

  VkSubpassDescription2 subpass2{VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_2};
  subpass2.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  VkRenderPassCreateInfo2 render_pass2_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO_2};
  render_pass2_info.subpassCount = 1;
  render_pass2_info.pSubpasses = &subpass2;
  r = vkCreateRenderPass2(device, &render_pass2_info, nullptr, &render_pass);
  checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
               "vkCreateRenderPass2 returns VK_ERROR_FEATURE_NOT_PRESENT (" + std::to_string(r) + ")");

  heard.driver.clear();
  vkDestroyRenderPass(device, VK_NULL_HANDLE, nullptr);
  checks.Check(heard.driver.empty(), "vkDestroyRenderPass(VK_NULL_HANDLE) is silent");

  if (!validate) {
    // Not valid usage (no render pass, no graphics queue): only without the layer.
    VkGraphicsPipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    VkPipeline pipelines[2] = {reinterpret_cast<VkPipeline>(uintptr_t{1}),
                               reinterpret_cast<VkPipeline>(uintptr_t{2})};
    VkGraphicsPipelineCreateInfo infos[2] = {pipeline_info, pipeline_info};
    r = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 2, infos, nullptr, pipelines);
    checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
                 "vkCreateGraphicsPipelines returns VK_ERROR_FEATURE_NOT_PRESENT (" +
                     std::to_string(r) + ")");
    checks.Check(pipelines[0] == VK_NULL_HANDLE && pipelines[1] == VK_NULL_HANDLE,
                 "vkCreateGraphicsPipelines leaves null handles");

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = instance.ComputeFamily();
    VkCommandPool pool;
    CLIENT_CHECK_VK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    VkCommandBuffer commands;
    CLIENT_CHECK_VK(vkAllocateCommandBuffers(device, &allocate, &commands));
    VkQueue queue;
    vkGetDeviceQueue(device, instance.ComputeFamily(), 0, &queue);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands;

    const VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    CLIENT_CHECK_VK(vkBeginCommandBuffer(commands, &begin));
    vkCmdDraw(commands, 3, 1, 0, 0);
    checks.Check(heard.DriverSaid("vkCmdDraw is not implemented"),
                 "the debug messenger hears that vkCmdDraw is not implemented");
    r = vkEndCommandBuffer(commands);
    checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
                 "vkEndCommandBuffer after vkCmdDraw returns VK_ERROR_FEATURE_NOT_PRESENT (" +
                     std::to_string(r) + ")");
    r = vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE);
    checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
                 "vkQueueSubmit of it returns VK_ERROR_FEATURE_NOT_PRESENT (" + std::to_string(r) +
                     ")");
    CLIENT_CHECK_VK(vkResetCommandBuffer(commands, 0));
    CLIENT_CHECK_VK(vkBeginCommandBuffer(commands, &begin));
    r = vkEndCommandBuffer(commands);
    checks.Check(r == VK_SUCCESS, "after a reset the command buffer ends (" + std::to_string(r) + ")");
    r = vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE);
    checks.Check(r == VK_SUCCESS, "and submits (" + std::to_string(r) + ")");
    CLIENT_CHECK_VK(vkQueueWaitIdle(queue));
    vkDestroyCommandPool(device, pool, nullptr);
  }

  vkDestroyDevice(device, nullptr);
  for (const std::string& m : heard.validation) checks.Check(false, "the layer said: " + m);
  return checks.ExitCode();
}
