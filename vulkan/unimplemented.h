// Callable stand-ins for the Vulkan commands vksim does not implement yet. Applications and the
// loader resolve every core command by name and call through the pointer they get; a null
// pointer would crash them (the loader's trampolines jump to it). So every Vulkan 1.0-1.3
// command vksim lacks resolves to a generated function of its exact signature
// (generate_unimplemented_commands.py, from the Khronos registry vk.xml) that reports
// "<command> is not implemented by vksim" on stderr and to the debug messengers, then fails:
//   - commands returning VkResult return VK_ERROR_FEATURE_NOT_PRESENT (handle outputs are set
//     to VK_NULL_HANDLE, counts to 0);
//   - vkCmd* commands (void) mark the command buffer: vkEndCommandBuffer then returns
//     VK_ERROR_FEATURE_NOT_PRESENT, and vkQueueSubmit/vkQueueSubmit2 refuse a submission that
//     holds it with the same result, before anything of that submission runs;
//   - other void commands only report (vkDestroy* of VK_NULL_HANDLE stays silent).
#pragma once

#include <span>

#include "vulkan/entry_points.h"

namespace vksim::icd {

struct UnimplementedCommand {
  const char* name;
  CommandLevel level;
  PFN_vkVoidFunction function;
  const char* extension;  // null for a core name; else the extension whose alias this is
};

// Every stand-in, sorted by name (generated).
std::span<const UnimplementedCommand> UnimplementedCommands();

// Reports that `command` was called and returns VK_ERROR_FEATURE_NOT_PRESENT. The overload for
// a command buffer also marks it (CommandBuffer::MarkUnimplemented).
VkResult ReportUnimplementedCommand(const char* command, VkInstance instance);
VkResult ReportUnimplementedCommand(const char* command, VkPhysicalDevice physical_device);
VkResult ReportUnimplementedCommand(const char* command, VkDevice device);
VkResult ReportUnimplementedCommand(const char* command, VkQueue queue);
VkResult ReportUnimplementedCommand(const char* command, VkCommandBuffer command_buffer);

}  // namespace vksim::icd
