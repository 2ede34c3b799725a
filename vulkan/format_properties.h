// What each format supports, derived from the format table (graphics/format.h) and from what
// vksim can do with it today; and the image limits the format queries and vkCreateImage share.
// The rule: advertise exactly what works. Images are transfer sources and destinations (copies,
// blits, clears), sampled images (every format with channels of at most 32 bits, ASTC included),
// storage images and storage texel buffers (the color formats with a SPIR-V Image Format, atomics
// on R32_UINT/R32_SINT) and uniform texel buffers (uncompressed color), color attachments
// (independent channels of at most 32 bits; blending for float-class ones), depth/stencil
// attachments (formats with depth) and vertex buffers (uncompressed color of at most 32 bits).
#pragma once

#include "vulkan/format_map.h"
#include "vulkan/object.h"

namespace vksim::icd {

inline constexpr uint32_t kMaxImageDimension1D = 16384;
inline constexpr uint32_t kMaxImageDimension2D = 16384;
inline constexpr uint32_t kMaxImageDimension3D = 2048;
inline constexpr uint32_t kMaxImageDimensionCube = 16384;
inline constexpr uint32_t kMaxImageArrayLayers = 2048;
inline constexpr VkDeviceSize kMaxImageResourceSize = VkDeviceSize{1} << 32;
inline constexpr VkDeviceSize kImageAlignment = 64;
inline constexpr float kMaxSamplerLodBias = 15.0f;

// The features of `format` for images of `tiling` (0 for an unsupported format).
VkFormatFeatureFlags2 ImageFormatFeatures(const graphics::FormatInfo& format, VkImageTiling tiling);
// Whether graphics/ can render into `format` as a color attachment, and read it as a vertex
// attribute.
bool ColorAttachmentCapable(const graphics::FormatInfo& format);
bool VertexInputCapable(const graphics::FormatInfo& format);
// The texel-buffer features of `format` (0 when it cannot be one).
VkFormatFeatureFlags2 BufferFormatFeatures(const graphics::FormatInfo& format);
// The image usages whose features `features` has.
VkImageUsageFlags UsagesAllowedBy(VkFormatFeatureFlags2 features);
// The image create flags vksim supports.
inline constexpr VkImageCreateFlags kSupportedImageCreateFlags =
    VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT |
    VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;

// vkGetPhysicalDeviceImageFormatProperties: the limits of images with these parameters, or
// VK_ERROR_FORMAT_NOT_SUPPORTED.
// The sample counts of multisampled attachments (graphics/multisample.h's standard patterns):
// the framebuffer sample-count limits and the sampleCounts of attachment images.
inline constexpr VkSampleCountFlags kAttachmentSampleCounts =
    VK_SAMPLE_COUNT_1_BIT | VK_SAMPLE_COUNT_2_BIT | VK_SAMPLE_COUNT_4_BIT;

VkResult ImageFormatLimits(VkFormat format, VkImageType type, VkImageTiling tiling,
                           VkImageUsageFlags usage, VkImageCreateFlags flags,
                           VkImageFormatProperties* out);

// Sets the image and sampler limits of `limits`.
void FillImageLimits(VkPhysicalDeviceLimits& limits);

}  // namespace vksim::icd
