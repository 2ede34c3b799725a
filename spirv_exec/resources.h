// The resources a SPIR-V shader sees, as plain data: descriptor sets of buffer views, images and
// samplers (the texture unit's, simt/texture_unit.h), push constants and the
// buffer-device-address map. The Vulkan layer fills these from its own
// objects; the executor binds them to the Program's roots (compute_runner.cpp), and the
// machine below sees only root views (simt/resources.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "simt/kernel.h"
#include "simt/resources.h"
#include "simt/texture_unit.h"

namespace vksim::spirv_exec {

enum class DescriptorKind : uint8_t {
  kNone,  // not written, or written as null (robustness2 nullDescriptor)
  kStorageBuffer,
  kUniformBuffer,
  kSampler,
  kSampledImage,
  kCombinedImageSampler,
  kStorageImage,
  kUniformTexelBuffer,
  kStorageTexelBuffer,
  kInputAttachment,  // an image view the fragment shader reads at its own pixel (subpassLoad)
};

struct Descriptor {
  DescriptorKind kind = DescriptorKind::kNone;
  simt::BufferView buffer;                       // storage and uniform buffers
  const simt::ShaderImage* image = nullptr;      // images, texel buffers, input attachments; null: a null descriptor
  const simt::ShaderSampler* sampler = nullptr;  // samplers and combined image samplers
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
inline constexpr uint32_t kMaxDescriptorArrayElements = simt::kMaxRootElements;
inline constexpr uint32_t kMaxPushConstantsSize = 256;

// Everything bound for one dispatch or draw.
struct BoundResources {
  std::array<const DescriptorSetContents*, kMaxBoundDescriptorSets> sets{};  // null: not bound
  std::span<const std::byte> push_constants;
  const simt::DeviceAddressMap* addresses = nullptr;  // null: no buffer device addresses
};

}  // namespace vksim::spirv_exec
