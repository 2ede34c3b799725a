// Texel access to one subresource of an image in memory, and the scaled copy vkCmdBlitImage
// performs (Vulkan spec, "Image Copies With Scaling"). A SubresourceView is plain data (a
// pointer, an extent and pitches) that the ICD fills in from its image objects, so transfers,
// shader image instructions and, later, the rasterizer's attachments reach texels the same way.
//
// Images are stored linearly: texel (x, y, z) of a level lives at
//   data + z * slice_pitch + (y / block_height) * row_pitch + (x / block_width) * texel_bytes
// (compressed formats address whole blocks).
#pragma once

#include <cstddef>
#include <cstdint>

#include "graphics/format.h"

namespace vksim::graphics {

struct SubresourceView {
  const FormatInfo* format = nullptr;
  std::byte* data = nullptr;
  uint32_t width = 0, height = 0, depth = 0;  // in texels
  size_t row_pitch = 0;                       // bytes between rows of texels (or of blocks)
  size_t slice_pitch = 0;                     // bytes between depth slices
  // Bytes between the sample planes of a multisampled image (multisample.h): sample s of a texel
  // lies at the same place in the plane at data + s * sample_pitch. 0 for single-sampled images.
  size_t sample_pitch = 0;

  std::byte* BlockAt(uint32_t x, uint32_t y, uint32_t z) const {
    // Uncompressed formats (1x1 blocks) need no division: a branch costs less than two.
    if (format->block_width == 1 && format->block_height == 1) {
      return data + z * slice_pitch + y * row_pitch + size_t{x} * format->texel_bytes;
    }
    return data + z * slice_pitch + (y / format->block_height) * row_pitch +
           (x / format->block_width) * format->texel_bytes;
  }
};

// Decodes texel (x, y, z), which must lie inside the view; compressed formats decode its block.
Texel ReadTexel(const SubresourceView& view, uint32_t x, uint32_t y, uint32_t z, uint32_t aspect);
// Encodes `value` into texel (x, y, z) of an uncompressed view.
void WriteTexel(const SubresourceView& view, uint32_t x, uint32_t y, uint32_t z, uint32_t aspect,
                const Texel& value);

enum class BlitFilter : uint8_t { kNearest, kLinear };

struct Offset3 {
  int32_t x = 0, y = 0, z = 0;
};

// One VkImageBlit region between two views: every destination texel inside [dst0, dst1) (either
// corner may be the larger: that flips) takes the source at the mapped position, filtered with
// `filter` and clamped to the source's edges, converted through the formats' decode and encode.
void BlitRegion(const SubresourceView& src, Offset3 src0, Offset3 src1, const SubresourceView& dst,
                Offset3 dst0, Offset3 dst1, uint32_t aspect, BlitFilter filter);

}  // namespace vksim::graphics
