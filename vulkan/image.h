// VkImage and VkImageView. An image is a format, an extent, mip levels and array layers, and
// once bound, a range of one DeviceMemory holding every subresource linearly (both tilings):
// array layer by array layer, each layer its mip levels from 0 down, each level its depth slices,
// rows and texels (blocks for compressed formats) tightly packed. vkGetImageSubresourceLayout
// reports exactly these offsets and pitches. Combined depth/stencil texels keep both aspects
// in one texel (graphics/format.h says where).
#pragma once

#include <string>
#include <vector>

#include "graphics/image_access.h"
#include "graphics/texture_unit.h"
#include "vulkan/format_map.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Device;

class Image {
 public:
  using VkHandle = VkImage;

  // Checks `info` against the spec's valid-usage rules vksim relies on and its own limits;
  // returns an empty string when valid, else the rule that fails.
  static std::string Validate(const VkImageCreateInfo& info);
  Image(const VkImageCreateInfo& info, const graphics::FormatInfo& format);

  const graphics::FormatInfo& format() const { return *format_; }
  VkImageType type() const { return type_; }
  VkExtent3D extent() const { return extent_; }
  VkExtent3D LevelExtent(uint32_t level) const;
  uint32_t mip_levels() const { return mip_levels_; }
  uint32_t array_layers() const { return array_layers_; }
  VkImageTiling tiling() const { return tiling_; }
  VkImageUsageFlags usage() const { return usage_; }
  VkImageCreateFlags flags() const { return flags_; }
  VkDeviceSize size() const { return size_; }
  // Samples per texel; a multisampled image (one level) holds, per layer, one plane per sample
  // (graphics/multisample.h), each laid out like level 0 of a single-sampled image.
  uint32_t samples() const { return samples_; }

  void Bind(std::byte* first) { data_ = first; }
  std::byte* data() const { return data_; }

  // Where subresource (level, layer) lives, relative to the bound memory offset.
  VkSubresourceLayout Layout(uint32_t level, uint32_t layer) const;
  // Texel access to (level, layer) of the bound image; for 3-D images all depth slices; for
  // multisampled images every sample plane (SubresourceView::sample_pitch).
  graphics::SubresourceView View(uint32_t level, uint32_t layer) const;

 private:
  const graphics::FormatInfo* format_;
  VkImageType type_;
  VkExtent3D extent_;
  uint32_t mip_levels_, array_layers_;
  VkImageTiling tiling_;
  VkImageUsageFlags usage_;
  VkImageCreateFlags flags_;
  uint32_t samples_ = 1;
  VkDeviceSize sample_pitch_ = 0;           // bytes between sample planes (multisampled images)
  std::vector<VkDeviceSize> level_offsets_;  // within one layer
  VkDeviceSize layer_size_ = 0;
  VkDeviceSize size_ = 0;
  std::byte* data_ = nullptr;
};

class ImageView {
 public:
  using VkHandle = VkImageView;

  static std::string Validate(const VkImageViewCreateInfo& info);
  ImageView(const VkImageViewCreateInfo& info, const graphics::FormatInfo& format);

  const Image& image() const { return *image_; }
  const graphics::FormatInfo& format() const { return *format_; }
  VkImageViewType view_type() const { return view_type_; }
  VkComponentMapping components() const { return components_; }
  VkImageSubresourceRange range() const { return range_; }
  VkImageUsageFlags usage() const { return usage_; }
  // What shaders read and write through (descriptors point at it): the view's levels and
  // layers of the bound memory, in the view's format, aspect and swizzle.
  const graphics::TextureImage& texture() const { return texture_; }
  // Whether every swizzle is the identity (storage image descriptors need it).
  bool identity_swizzle() const;

 private:
  const Image* image_;
  const graphics::FormatInfo* format_;
  VkImageViewType view_type_;
  VkComponentMapping components_;
  VkImageSubresourceRange range_;  // with REMAINING counts resolved
  VkImageUsageFlags usage_;        // the image's, or VkImageViewUsageCreateInfo's
  graphics::TextureImage texture_;
};

// The usage of the view `info` creates: VkImageViewUsageCreateInfo's, else its image's.
VkImageUsageFlags ViewUsage(const VkImageViewCreateInfo& info);

// The aspect bits `mask` names that `format` has; false (with `why`) when it names others.
bool AspectsValid(const graphics::FormatInfo& format, VkImageAspectFlags mask);
// Resolves VK_REMAINING_MIP_LEVELS / VK_REMAINING_ARRAY_LAYERS against `image`, and checks the
// range lies inside it: an empty string when it does, else the rule that fails.
std::string ResolveRange(const Image& image, VkImageSubresourceRange* range);

}  // namespace vksim::icd
