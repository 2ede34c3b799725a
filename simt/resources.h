// The resources a shader sees, as plain data the executors understand. The Vulkan layer fills
// these from its descriptor sets; executors never see Vulkan objects. A BufferView is a window
// onto the application's own VkDeviceMemory: no copies are made (docs/architecture.md,
// "Memory"), and every access through it is checked against `size`.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vksim::simt {

struct BufferView {
  std::byte* data = nullptr;  // first byte of the bound range; null when unbound
  uint64_t size = 0;          // bytes in the bound range
};

enum class DescriptorKind : uint8_t {
  kNone,  // not written, or written as null (robustness2 nullDescriptor)
  kStorageBuffer,
  kUniformBuffer,
  // Images, samplers and texel buffers arrive with the images issue.
};

struct Descriptor {
  DescriptorKind kind = DescriptorKind::kNone;
  BufferView buffer;
};

// One descriptor set: bindings[binding][array_element].
struct DescriptorSetContents {
  std::vector<std::vector<Descriptor>> bindings;

  const Descriptor* Find(uint32_t binding, uint32_t element) const {
    if (binding >= bindings.size() || element >= bindings[binding].size()) return nullptr;
    return &bindings[binding][element];
  }
};

inline constexpr uint32_t kMaxBoundDescriptorSets = 8;
// The most elements one descriptor array may have (the pointer encoding's element bits,
// simt/kernel.h); the ICD advertises it as the per-stage buffer descriptor limits.
inline constexpr uint32_t kMaxDescriptorArrayElements = 0xffff;
inline constexpr uint32_t kMaxPushConstantsSize = 256;

// Buffer device addresses (VK_KHR_buffer_device_address, SPIR-V PhysicalStorageBuffer): the
// device address of a byte is its host address, so the shader's 64-bit pointers need no
// translation, only a bounds check: Find returns the live allocation (or buffer) that contains
// `address`, or an empty view. Called concurrently from worker threads; must not block long.
class DeviceAddressMap {
 public:
  virtual ~DeviceAddressMap() = default;
  virtual BufferView Find(uint64_t address) const = 0;
};

// Everything bound for one dispatch or draw.
struct BoundResources {
  std::array<const DescriptorSetContents*, kMaxBoundDescriptorSets> sets{};  // null: not bound
  std::span<const std::byte> push_constants;
  const DeviceAddressMap* addresses = nullptr;  // null: no buffer device addresses
};

}  // namespace vksim::simt
