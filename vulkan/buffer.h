// VkBuffer: a size, a usage, and once bound, a range of one DeviceMemory.
#pragma once

#include "simt/resources.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Buffer {
 public:
  using VkHandle = VkBuffer;

  Buffer(VkDeviceSize size, VkBufferUsageFlags usage) : size_(size), usage_(usage) {}

  VkDeviceSize size() const { return size_; }
  VkBufferUsageFlags usage() const { return usage_; }
  // Binds the buffer to the bytes starting at `first` (memory data + memoryOffset).
  void Bind(std::byte* first) { data_ = first; }
  // First byte of the buffer in memory (null while unbound).
  std::byte* data() const { return data_; }
  // The bytes [offset, offset + range) of the buffer; VK_WHOLE_SIZE runs to the end. Clamped to
  // the buffer, so a view never reaches past it.
  simt::BufferView View(VkDeviceSize offset, VkDeviceSize range) const;

 private:
  VkDeviceSize size_;
  VkBufferUsageFlags usage_;
  std::byte* data_ = nullptr;
};

}  // namespace vksim::icd
