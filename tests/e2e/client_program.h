// The little an ordinary Vulkan program needs to check a driver from outside, shared by the
// "real client" e2e programs (unimplemented_commands, queue_requests, newer_compiler_module):
// an instance through the system loader (optionally with VK_LAYER_KHRONOS_validation) whose
// debug-utils messenger keeps every message, the first physical device, a device with one
// compute queue, and a checklist that prints "ok"/"FAIL" lines and gives the exit code. It
// knows nothing of vksim: the driver is whatever VK_DRIVER_FILES names.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace client {

#define CLIENT_CHECK_VK(call)                                                           \
  do {                                                                                  \
    const VkResult r_ = (call);                                                         \
    if (r_ != VK_SUCCESS) {                                                             \
      std::fprintf(stderr, "%s failed: %d\n", #call, static_cast<int>(r_));             \
      std::exit(1);                                                                     \
    }                                                                                   \
  } while (0)

// What the debug messenger heard: driver and layer messages alike, in order.
struct Messages {
  std::vector<std::string> driver;      // pMessageIdName starts with the driver prefix
  std::vector<std::string> validation;  // everything else at warning level or above
  std::string driver_prefix = "vksim";

  bool DriverSaid(const std::string& text) const {
    for (const std::string& m : driver) {
      if (m.find(text) != std::string::npos) return true;
    }
    return false;
  }
  void Clear() {
    driver.clear();
    validation.clear();
  }
};

inline VKAPI_ATTR VkBool32 VKAPI_CALL OnMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                void* user) {
  auto* messages = static_cast<Messages*>(user);
  const std::string id = data->pMessageIdName != nullptr ? data->pMessageIdName : "";
  const std::string text = data->pMessage != nullptr ? data->pMessage : "";
  if (id.rfind(messages->driver_prefix, 0) == 0) {
    messages->driver.push_back(id + ": " + text);
  } else if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    messages->validation.push_back(id + ": " + text);
  }
  return VK_FALSE;
}

class Instance {
 public:
  // `validate`: enable VK_LAYER_KHRONOS_validation. Messages of either kind land in messages().
  explicit Instance(const char* name, bool validate) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = name;
    app.apiVersion = VK_API_VERSION_1_3;
    VkDebugUtilsMessengerCreateInfoEXT messenger{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messenger.pfnUserCallback = &OnMessage;
    messenger.pUserData = &messages_;
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = &messenger;
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &extension;
    info.enabledLayerCount = validate ? 1 : 0;
    info.ppEnabledLayerNames = &layer;
    CLIENT_CHECK_VK(vkCreateInstance(&info, nullptr, &instance_));
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    CLIENT_CHECK_VK(create(instance_, &messenger, nullptr, &messenger_));
    uint32_t count = 1;
    const VkResult r = vkEnumeratePhysicalDevices(instance_, &count, &physical_);
    if ((r != VK_SUCCESS && r != VK_INCOMPLETE) || count == 0) {
      std::fprintf(stderr, "no Vulkan device\n");
      std::exit(1);
    }
    uint32_t families = 0;  // the validation layer wants these queried before vkCreateDevice
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &families, nullptr);
    family_properties_.resize(families);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &families, family_properties_.data());
  }
  ~Instance() {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
    vkDestroyInstance(instance_, nullptr);
  }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  const std::vector<VkQueueFamilyProperties>& families() const { return family_properties_; }
  Messages& messages() { return messages_; }

  // The first family with a compute queue.
  uint32_t ComputeFamily() const {
    for (uint32_t i = 0; i < family_properties_.size(); ++i) {
      if (family_properties_[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return i;
    }
    std::fprintf(stderr, "no compute queue family\n");
    std::exit(1);
  }

  // A device with one queue of the compute family and nothing else enabled.
  VkDevice CreateComputeDevice() const {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = ComputeFamily();
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    VkDevice device = VK_NULL_HANDLE;
    CLIENT_CHECK_VK(vkCreateDevice(physical_, &info, nullptr, &device));
    return device;
  }

 private:
  Messages messages_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  std::vector<VkQueueFamilyProperties> family_properties_;
};

// "ok"/"FAIL" lines; the exit code is 0 only when every check passed.
class Checklist {
 public:
  bool Check(bool passed, const std::string& what) {
    std::printf("%s %s\n", passed ? "ok  " : "FAIL", what.c_str());
    std::fflush(stdout);
    failures_ += passed ? 0 : 1;
    return passed;
  }
  int ExitCode() const {
    std::printf("%s: %d failed check(s)\n", failures_ == 0 ? "PASS" : "FAIL", failures_);
    return failures_ == 0 ? 0 : 1;
  }

 private:
  int failures_ = 0;
};

inline bool HasArgument(int argc, char** argv, const char* wanted) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], wanted) == 0) return true;
  }
  return false;
}

}  // namespace client
