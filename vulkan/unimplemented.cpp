// How the generated stand-ins for unimplemented commands report (see unimplemented.h): one
// message of kind kUnsupported ("vksim-unsupported") naming the command, to the instance of the
// object the command was called on. They never throw: a message that cannot be built is lost.
#include "vulkan/unimplemented.h"

#include <string>

#include "vulkan/command_buffer.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/instance.h"
#include "vulkan/physical_device.h"
#include "vulkan/queue.h"

namespace vksim::icd {
namespace {

std::string Message(const char* command) {
  return std::string(command) + " is not implemented by vksim (the call fails with "
                                "VK_ERROR_FEATURE_NOT_PRESENT)";
}

template <typename F>
VkResult Guard(F&& report) {
  try {
    report();
  } catch (...) {  // out of memory for the message: the failing result still tells
  }
  return VK_ERROR_FEATURE_NOT_PRESENT;
}

}  // namespace

VkResult ReportUnimplementedCommand(const char* command, VkInstance instance) {
  return Guard([&] {
    Report(FromHandle<Instance>(instance), MessageKind::kUnsupported, Message(command),
           ObjectOf(VK_OBJECT_TYPE_INSTANCE, instance));
  });
}

VkResult ReportUnimplementedCommand(const char* command, VkPhysicalDevice physical_device) {
  return Guard([&] {
    PhysicalDevice* physical = FromHandle<PhysicalDevice>(physical_device);
    Report(physical != nullptr ? physical->instance() : nullptr, MessageKind::kUnsupported,
           Message(command), ObjectOf(VK_OBJECT_TYPE_PHYSICAL_DEVICE, physical_device));
  });
}

VkResult ReportUnimplementedCommand(const char* command, VkDevice device) {
  return Guard([&] {
    Report(FromHandle<Device>(device), MessageKind::kUnsupported, Message(command),
           ObjectOf(VK_OBJECT_TYPE_DEVICE, device));
  });
}

VkResult ReportUnimplementedCommand(const char* command, VkQueue queue) {
  return Guard([&] {
    Queue* q = FromHandle<Queue>(queue);
    Report(q != nullptr ? q->device() : nullptr, MessageKind::kUnsupported, Message(command),
           ObjectOf(VK_OBJECT_TYPE_QUEUE, queue));
  });
}

VkResult ReportUnimplementedCommand(const char* command, VkCommandBuffer command_buffer) {
  return Guard([&] {
    CommandBuffer* cb = FromHandle<CommandBuffer>(command_buffer);
    if (cb == nullptr) return;
    cb->MarkUnimplemented(command);
    Report(cb->device(), MessageKind::kUnsupported,
           std::string(command) +
               " is not implemented by vksim; the command buffer cannot be ended or submitted "
               "(VK_ERROR_FEATURE_NOT_PRESENT)",
           ObjectOf(VK_OBJECT_TYPE_COMMAND_BUFFER, command_buffer));
  });
}

}  // namespace vksim::icd
