// Views of global memory the machine reads and writes: a BufferView is a window onto memory
// the application owns (for vksim, its VkDeviceMemory): no copies are made
// (docs/architecture.md, "Memory"), and every access through it is checked against `size`.
// How views are bound to a shader (descriptor sets, push constants) is the executor's
// business (spirv_exec/resources.h).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vksim::simt {

struct BufferView {
  std::byte* data = nullptr;  // first byte of the bound range; null when unbound
  uint64_t size = 0;          // bytes in the bound range
};

// Buffer device addresses (VK_KHR_buffer_device_address, SPIR-V PhysicalStorageBuffer): the
// device address of a byte is its host address, so the shader's 64-bit pointers need no
// translation, only a bounds check: Find returns the live allocation (or buffer) that contains
// `address`, or an empty view. Called concurrently from worker threads; must not block long.
class DeviceAddressMap {
 public:
  virtual ~DeviceAddressMap() = default;
  virtual BufferView Find(uint64_t address) const = 0;
};

}  // namespace vksim::simt
