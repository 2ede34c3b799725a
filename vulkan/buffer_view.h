// VkBufferView: a texel buffer, i.e. a range of a bound buffer read (uniform texel buffer) or
// read and written (storage texel buffer) by shaders one formatted texel per element. It owns
// the texture unit's image over those bytes (graphics/texture_unit.h), which descriptors point at.
#pragma once

#include <string>

#include "graphics/texture_unit.h"
#include "vulkan/object.h"

namespace vksim::icd {

// maxTexelBufferElements: the elements of one texel buffer view.
inline constexpr uint32_t kMaxTexelBufferElements = 1u << 27;
// minTexelBufferOffsetAlignment (and the 1.3 per-type alignments).
inline constexpr VkDeviceSize kTexelBufferOffsetAlignment = 16;

class BufferView {
 public:
  using VkHandle = VkBufferView;

  // An empty string when `info` is valid; else the rule that fails.
  static std::string Validate(const VkBufferViewCreateInfo& info);
  explicit BufferView(const VkBufferViewCreateInfo& info);

  const graphics::TextureImage& texture() const { return texture_; }

 private:
  graphics::TextureImage texture_;
};

}  // namespace vksim::icd
