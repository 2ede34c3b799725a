// VkSampler: the sampler state, validated at creation against the spec's valid-usage rules and
// against what vksim supports (no anisotropy, no custom border colors, no min/max reduction,
// no Y'CbCr conversion; each refusal names the feature). Sampling itself is graphics/'s.
#pragma once

#include <string>

#include "graphics/texture_unit.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Sampler {
 public:
  using VkHandle = VkSampler;

  // An empty string when `info` is valid and supported; else the rule or feature that fails,
  // and whether it is a refusal (unsupported) rather than invalid usage.
  static std::string Validate(const VkSamplerCreateInfo& info, bool* unsupported);
  explicit Sampler(const VkSamplerCreateInfo& info);

  const VkSamplerCreateInfo& state() const { return state_; }  // pNext cleared
  // What shaders sample with (descriptors point at it).
  const graphics::TextureSampler& texture() const { return texture_; }

 private:
  VkSamplerCreateInfo state_;
  graphics::TextureSampler texture_;
};

// The sampling state of a valid VkSamplerCreateInfo.
graphics::SamplerState SamplerStateOf(const VkSamplerCreateInfo& info);

}  // namespace vksim::icd
