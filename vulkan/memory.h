// VkDeviceMemory: one block of host memory that is also the simulated device's memory. Mapping
// returns a pointer into the block itself (persistent mapping, no staging copies), and shaders
// see BufferViews into the same bytes.
#pragma once

#include <cstddef>

#include "vulkan/object.h"

namespace vksim::icd {

class Device;

class DeviceMemory {
 public:
  using VkHandle = VkDeviceMemory;

  // Allocates `size` zeroed bytes; check data() for failure.
  DeviceMemory(Device* device, VkDeviceSize size, uint32_t type_index);
  ~DeviceMemory();
  DeviceMemory(const DeviceMemory&) = delete;
  DeviceMemory& operator=(const DeviceMemory&) = delete;

  std::byte* data() const { return data_; }
  VkDeviceSize size() const { return size_; }
  uint32_t type_index() const { return type_index_; }

 private:
  Device* device_;
  std::byte* data_ = nullptr;
  VkDeviceSize size_;
  VkDeviceSize mapped_size_ = 0;  // bytes obtained from the OS
  uint32_t type_index_;
};

}  // namespace vksim::icd
