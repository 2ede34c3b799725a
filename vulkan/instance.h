// VkInstance: the one physical device vksim exposes, and the instance-level extensions.
#pragma once

#include <memory>

#include "vulkan/object.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {

class Instance : public Dispatchable {
 public:
  using VkHandle = VkInstance;

  explicit Instance(uint32_t api_version);

  PhysicalDevice& physical_device() { return physical_device_; }
  uint32_t api_version() const { return api_version_; }

 private:
  uint32_t api_version_;
  PhysicalDevice physical_device_;
};

}  // namespace vksim::icd
