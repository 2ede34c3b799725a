// Every Vulkan 1.3 command can be resolved and called, also where the driver does not implement
// it yet (issue 10, item 6: a graphics test harness crashed because the loader's trampolines
// jumped to a null pointer). An ordinary program, through the system loader:
//   1. resolves every core 1.0-1.3 command by name (the list the build derives from vk.xml):
//      device-level ones with vkGetDeviceProcAddr, which hands back the driver's own pointers,
//      instance-level ones with vkGetInstanceProcAddr; none may be null;
//   2. calls commands vksim does not have (vkCreateSamplerYcbcrConversion,
//      vkCmdDrawIndirectCount): each must fail with VK_ERROR_FEATURE_NOT_PRESENT, clear its
//      output handles and name itself to the debug messenger; a command buffer that recorded
//      vkCmdDrawIndirectCount must fail vkEndCommandBuffer and vkQueueSubmit the same way, and
//      work again after a reset. Destroying VK_NULL_HANDLE stays silent.
// With --validate, VK_LAYER_KHRONOS_validation is on and only calls that are valid usage are
// made (step 2 keeps only the silent destroy); any layer message fails the run. When these
// commands become implemented this test must pick others.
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
  vkDestroySamplerYcbcrConversion(device, VK_NULL_HANDLE, nullptr);
  checks.Check(heard.driver.empty(), "vkDestroySamplerYcbcrConversion(VK_NULL_HANDLE) is silent");

  if (!validate) {
    // Not valid usage (samplerYcbcrConversion and drawIndirectCount are not enabled): only
    // without the layer.
    VkSamplerYcbcrConversionCreateInfo conversion_info{VK_STRUCTURE_TYPE_SAMPLER_YCBCR_CONVERSION_CREATE_INFO};
    conversion_info.format = VK_FORMAT_G8_B8R8_2PLANE_420_UNORM;
    auto conversion = reinterpret_cast<VkSamplerYcbcrConversion>(uintptr_t{0xdead});
    VkResult r = vkCreateSamplerYcbcrConversion(device, &conversion_info, nullptr, &conversion);
    checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
                 "vkCreateSamplerYcbcrConversion returns VK_ERROR_FEATURE_NOT_PRESENT (" +
                     std::to_string(r) + ")");
    checks.Check(conversion == VK_NULL_HANDLE, "vkCreateSamplerYcbcrConversion leaves a null handle");
    checks.Check(heard.DriverSaid("vkCreateSamplerYcbcrConversion is not implemented"),
                 "the debug messenger hears that vkCreateSamplerYcbcrConversion is not implemented");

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
    vkCmdDrawIndirectCount(commands, VK_NULL_HANDLE, 0, VK_NULL_HANDLE, 0, 1, 16);
    checks.Check(heard.DriverSaid("vkCmdDrawIndirectCount is not implemented"),
                 "the debug messenger hears that vkCmdDrawIndirectCount is not implemented");
    r = vkEndCommandBuffer(commands);
    checks.Check(r == VK_ERROR_FEATURE_NOT_PRESENT,
                 "vkEndCommandBuffer after vkCmdDrawIndirectCount returns VK_ERROR_FEATURE_NOT_PRESENT (" +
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
