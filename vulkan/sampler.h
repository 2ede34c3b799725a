// VkSampler: the sampler state, validated at creation against the spec's valid-usage rules and
// against what vksim supports (no anisotropy, no custom border colors, no min/max reduction,
// no Y'CbCr conversion; each refusal names the feature). Sampling itself is graphics/'s.
#pragma once

#include <string>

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

 private:
  VkSamplerCreateInfo state_;
};

}  // namespace vksim::icd
