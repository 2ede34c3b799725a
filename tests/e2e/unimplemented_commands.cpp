// Every Vulkan 1.3 command can be resolved and called, also where the driver does not implement
// it yet (issue 10, item 6: a graphics test harness crashed because the loader's trampolines
// jumped to a null pointer). An ordinary program, through the system loader:
//   1. resolves every core 1.0-1.3 command by name (the list the build derives from vk.xml):
//      device-level ones with vkGetDeviceProcAddr, which hands back the driver's own pointers,
//      instance-level ones with vkGetInstanceProcAddr; none may be null;
//   2. calls a command vksim does not have (vkCreateSamplerYcbcrConversion): it must fail with
//      VK_ERROR_FEATURE_NOT_PRESENT, clear its output handle and name itself to the debug
//      messenger. Destroying VK_NULL_HANDLE stays silent. (vksim implements every core vkCmd*
//      command since vkCmdDraw(Indexed)IndirectCount, so no core command reaches the stand-ins'
//      marking of a command buffer, unimplemented.h, any more.)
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
    // Not valid usage (samplerYcbcrConversion is not enabled): only without the layer.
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
  }

  vkDestroyDevice(device, nullptr);
  for (const std::string& m : heard.validation) checks.Check(false, "the layer said: " + m);
  return checks.ExitCode();
}
