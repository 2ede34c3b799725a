// VK_EXT_debug_utils and VK_EXT_debug_report for the driver's own messages (see debug.h), plus
// the device-level debug_utils commands. Object names, tags and labels are accepted and not
// kept: vksim has no tool that would show them, and the loader calls these commands whenever an
// application does, so they must exist (a missing one is a null call in the loader's
// trampoline).
#include "vulkan/debug.h"

#include <algorithm>
#include <cstdio>
#include <mutex>

#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/instance.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {

namespace {

struct Classification {
  VkDebugUtilsMessageSeverityFlagBitsEXT severity;
  VkDebugUtilsMessageTypeFlagsEXT types;
  VkDebugReportFlagsEXT report_flags;
};

Classification Classify(MessageKind kind) {
  constexpr auto kError = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  constexpr auto kWarning = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  constexpr auto kValidation = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  constexpr auto kGeneral = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
  switch (kind) {
    case MessageKind::kInvalidShader:
    case MessageKind::kLayoutMismatch:
    case MessageKind::kInvalidUsage:
      return {kError, kValidation, VK_DEBUG_REPORT_ERROR_BIT_EXT};
    case MessageKind::kPipelineBuild:  // usually SPIR-V the interpreter does not do yet
    case MessageKind::kUnsupported:
    case MessageKind::kDeviceLost:
      return {kError, kGeneral, VK_DEBUG_REPORT_ERROR_BIT_EXT};
    case MessageKind::kUnsupportedNote:
      return {kWarning, kGeneral, VK_DEBUG_REPORT_WARNING_BIT_EXT};
  }
  return {kError, kGeneral, VK_DEBUG_REPORT_ERROR_BIT_EXT};
}

// VkDebugReportObjectTypeEXT shares its values with VkObjectType up to VK_OBJECT_TYPE_COMMAND_POOL;
// the objects vksim reports about are all among them.
VkDebugReportObjectTypeEXT ReportObjectType(VkObjectType type) {
  return type <= VK_OBJECT_TYPE_COMMAND_POOL ? static_cast<VkDebugReportObjectTypeEXT>(type)
                                             : VK_DEBUG_REPORT_OBJECT_TYPE_UNKNOWN_EXT;
}

// The object behind a messenger or report-callback handle: only its address matters.
struct CallbackHandleObject {
  char unused;
};

}  // namespace

const char* MessageIdName(MessageKind kind) {
  switch (kind) {
    case MessageKind::kInvalidShader: return "vksim-invalid-shader";
    case MessageKind::kPipelineBuild: return "vksim-pipeline-build";
    case MessageKind::kLayoutMismatch: return "vksim-layout-mismatch";
    case MessageKind::kUnsupported: return "vksim-unsupported";
    case MessageKind::kUnsupportedNote: return "vksim-unsupported-note";
    case MessageKind::kInvalidUsage: return "vksim-invalid-usage";
    case MessageKind::kDeviceLost: return "vksim-device-lost";
  }
  return "vksim";
}

void DebugMessengers::Add(const VkDebugUtilsMessengerCreateInfoEXT& info, const void* key) {
  std::unique_lock lock(mutex_);
  entries_.push_back({key, false, info.messageSeverity, info.messageType, 0, info.pfnUserCallback,
                      nullptr, info.pUserData});
}

void DebugMessengers::Add(const VkDebugReportCallbackCreateInfoEXT& info, const void* key) {
  std::unique_lock lock(mutex_);
  entries_.push_back({key, true, 0, 0, info.flags, nullptr, info.pfnCallback, info.pUserData});
}

void DebugMessengers::Remove(const void* key) {
  std::unique_lock lock(mutex_);
  std::erase_if(entries_, [key](const Entry& e) { return e.key == key; });
}

void DebugMessengers::Send(MessageKind kind, const std::string& text, MessageObject object) const {
  const Classification c = Classify(kind);
  const char* id = MessageIdName(kind);
  VkDebugUtilsObjectNameInfoEXT name{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  name.objectType = object.type;
  name.objectHandle = object.handle;
  VkDebugUtilsMessengerCallbackDataEXT data{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CALLBACK_DATA_EXT};
  data.pMessageIdName = id;
  data.messageIdNumber = static_cast<int32_t>(kind) + 1;
  data.pMessage = text.c_str();
  data.objectCount = object.type != VK_OBJECT_TYPE_UNKNOWN ? 1 : 0;
  data.pObjects = data.objectCount != 0 ? &name : nullptr;
  // Callbacks run under the shared lock, so a messenger cannot be destroyed mid-call; they must
  // not call Vulkan commands (the extension forbids it), so they cannot deadlock on it.
  std::shared_lock lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.is_report) {
      if ((e.report_flags & c.report_flags) == 0) continue;
      e.report(c.report_flags, ReportObjectType(object.type), object.handle, 0, data.messageIdNumber,
               "vksim", data.pMessage, e.user_data);
    } else {
      if ((e.severities & c.severity) == 0 || (e.types & c.types) == 0) continue;
      e.messenger(c.severity, c.types, &data, e.user_data);
    }
  }
}

void Report(Instance* instance, MessageKind kind, const std::string& text, MessageObject object) {
  const std::string line = "vksim: " + text;
  std::fprintf(stderr, "%s\n", line.c_str());
  if (instance != nullptr) instance->messengers().Send(kind, line, object);
}

void Report(const Device* device, MessageKind kind, const std::string& text, MessageObject object) {
  Report(device != nullptr ? device->physical_device()->instance() : nullptr, kind, text, object);
}

// --- Commands -----------------------------------------------------------------------------

VkResult vkCreateDebugUtilsMessengerEXT(VkInstance instance,
                                        const VkDebugUtilsMessengerCreateInfoEXT* pCreateInfo,
                                        const VkAllocationCallbacks* pAllocator,
                                        VkDebugUtilsMessengerEXT* pMessenger) {
  auto* object = NewObject<CallbackHandleObject>(pAllocator, VK_SYSTEM_ALLOCATION_SCOPE_OBJECT);
  if (object == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  FromHandle<Instance>(instance)->messengers().Add(*pCreateInfo, object);
  *pMessenger = reinterpret_cast<VkDebugUtilsMessengerEXT>(object);
  return VK_SUCCESS;
}

void vkDestroyDebugUtilsMessengerEXT(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                                     const VkAllocationCallbacks* pAllocator) {
  if (messenger == VK_NULL_HANDLE) return;
  auto* object = reinterpret_cast<CallbackHandleObject*>(messenger);
  FromHandle<Instance>(instance)->messengers().Remove(object);
  DeleteObject(pAllocator, object);
}

void vkSubmitDebugUtilsMessageEXT(VkInstance, VkDebugUtilsMessageSeverityFlagBitsEXT,
                                  VkDebugUtilsMessageTypeFlagsEXT,
                                  const VkDebugUtilsMessengerCallbackDataEXT*) {
  // The loader delivers application-submitted messages itself and never calls down; an ICD
  // that also delivered them would duplicate every one.
}

VkResult vkCreateDebugReportCallbackEXT(VkInstance instance,
                                        const VkDebugReportCallbackCreateInfoEXT* pCreateInfo,
                                        const VkAllocationCallbacks* pAllocator,
                                        VkDebugReportCallbackEXT* pCallback) {
  auto* object = NewObject<CallbackHandleObject>(pAllocator, VK_SYSTEM_ALLOCATION_SCOPE_OBJECT);
  if (object == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  FromHandle<Instance>(instance)->messengers().Add(*pCreateInfo, object);
  *pCallback = reinterpret_cast<VkDebugReportCallbackEXT>(object);
  return VK_SUCCESS;
}

void vkDestroyDebugReportCallbackEXT(VkInstance instance, VkDebugReportCallbackEXT callback,
                                     const VkAllocationCallbacks* pAllocator) {
  if (callback == VK_NULL_HANDLE) return;
  auto* object = reinterpret_cast<CallbackHandleObject*>(callback);
  FromHandle<Instance>(instance)->messengers().Remove(object);
  DeleteObject(pAllocator, object);
}

void vkDebugReportMessageEXT(VkInstance, VkDebugReportFlagsEXT, VkDebugReportObjectTypeEXT,
                             uint64_t, size_t, int32_t, const char*, const char*) {
  // As vkSubmitDebugUtilsMessageEXT: the loader delivers these itself.
}

VkResult vkSetDebugUtilsObjectNameEXT(VkDevice, const VkDebugUtilsObjectNameInfoEXT*) {
  return VK_SUCCESS;
}

VkResult vkSetDebugUtilsObjectTagEXT(VkDevice, const VkDebugUtilsObjectTagInfoEXT*) {
  return VK_SUCCESS;
}

void vkQueueBeginDebugUtilsLabelEXT(VkQueue, const VkDebugUtilsLabelEXT*) {}
void vkQueueEndDebugUtilsLabelEXT(VkQueue) {}
void vkQueueInsertDebugUtilsLabelEXT(VkQueue, const VkDebugUtilsLabelEXT*) {}
void vkCmdBeginDebugUtilsLabelEXT(VkCommandBuffer, const VkDebugUtilsLabelEXT*) {}
void vkCmdEndDebugUtilsLabelEXT(VkCommandBuffer) {}
void vkCmdInsertDebugUtilsLabelEXT(VkCommandBuffer, const VkDebugUtilsLabelEXT*) {}

}  // namespace vksim::icd
