// VkInstance: the one physical device vksim exposes, the instance-level extensions, and the
// application's debug messengers (debug.h).
#pragma once

#include <memory>

#include "vulkan/debug.h"
#include "vulkan/object.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {

class Instance : public Dispatchable {
 public:
  using VkHandle = VkInstance;

  // Also registers the messengers and report callbacks chained into `info`, if given.
  explicit Instance(uint32_t api_version, const VkInstanceCreateInfo* info = nullptr);
  ~Instance();

  PhysicalDevice& physical_device() { return physical_device_; }
  uint32_t api_version() const { return api_version_; }
  DebugMessengers& messengers() { return messengers_; }

 private:
  uint32_t api_version_;
  DebugMessengers messengers_;  // before physical_device_: messages may be sent while it exists
  PhysicalDevice physical_device_;
};

}  // namespace vksim::icd
