// Driver messages (VK_EXT_debug_utils, VK_EXT_debug_report): every "vksim: ..." line the driver
// prints on stderr also reaches the application's messengers and report callbacks of the
// instance, those created with vkCreateDebugUtilsMessengerEXT / vkCreateDebugReportCallbackEXT
// and those chained into VkInstanceCreateInfo. The loader forwards messenger creation to an ICD
// that exposes these commands (its terminator calls the ICD's vkCreateDebugUtilsMessengerEXT),
// but it cannot see what the ICD has to say, so the ICD calls the application's callbacks
// itself. Messages are sent from whichever thread finds the problem (device loss: a queue
// thread), which the extensions allow.
#pragma once

#include <shared_mutex>
#include <string>
#include <vector>

#include "vulkan/object.h"

namespace vksim::icd {

class Device;
class Instance;

// One message id per kind of finding, so that applications can filter on pMessageIdName.
enum class MessageKind : uint8_t {
  kInvalidShader,    // vkCreateShaderModule: the module fails SPIR-V validation
  kPipelineBuild,    // vkCreateComputePipelines: the program cannot be built
  kLayoutMismatch,   // the shader does not fit its pipeline layout or the device limits
  kUnsupported,      // a feature, extension or object vksim does not have (the call fails)
  kUnsupportedNote,  // something vksim accepts but ignores (a warning; the call succeeds)
  kInvalidUsage,     // the application broke a valid-usage rule vksim checks (the call fails)
  kDeviceLost,       // a shader fault or a watchdog stop: the device is lost
};

// "vksim-invalid-shader", ...: the pMessageIdName of messages of this kind.
const char* MessageIdName(MessageKind kind);

struct MessageObject {
  VkObjectType type = VK_OBJECT_TYPE_UNKNOWN;
  uint64_t handle = 0;
};

// The messengers and report callbacks of one instance. Thread-safe: messages may be sent from
// queue threads while the application creates or destroys messengers.
class DebugMessengers {
 public:
  void Add(const VkDebugUtilsMessengerCreateInfoEXT& info, const void* key);
  void Add(const VkDebugReportCallbackCreateInfoEXT& info, const void* key);
  void Remove(const void* key);
  // Delivers `text` (the full "vksim: ..." line, without newline) to every callback whose
  // filters accept it.
  void Send(MessageKind kind, const std::string& text, MessageObject object) const;

 private:
  struct Entry {
    const void* key;  // the handle's object, or the create info chained into the instance
    bool is_report;
    VkDebugUtilsMessageSeverityFlagsEXT severities;
    VkDebugUtilsMessageTypeFlagsEXT types;
    VkDebugReportFlagsEXT report_flags;
    PFN_vkDebugUtilsMessengerCallbackEXT messenger;
    PFN_vkDebugReportCallbackEXT report;
    void* user_data;
  };
  mutable std::shared_mutex mutex_;
  std::vector<Entry> entries_;
};

// Prints "vksim: <text>" on stderr and sends it to the instance's callbacks. `instance` (or the
// device's instance) may be null: then stderr only.
void Report(Instance* instance, MessageKind kind, const std::string& text,
            MessageObject object = {});
void Report(const Device* device, MessageKind kind, const std::string& text,
            MessageObject object = {});

template <typename H>
MessageObject ObjectOf(VkObjectType type, H handle) {
  return {type, reinterpret_cast<uint64_t>(handle)};
}

}  // namespace vksim::icd
