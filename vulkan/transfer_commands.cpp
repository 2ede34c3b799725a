// Image transfers (transfer_commands.h): recording checks every region against its resources,
// execution moves texels through graphics/'s format table. Same-layout copies move rows of
// texel blocks with memcpy; copies of one aspect of a combined depth/stencil format, blits and
// clears go texel by texel through DecodeTexel/EncodeTexel, so depth and stencil bits never mix.
#include "vulkan/transfer_commands.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "graphics/multisample.h"
#include "vulkan/buffer.h"
#include "vulkan/command_buffer.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/image.h"

namespace vksim::icd {
namespace {

using graphics::FormatInfo;
using graphics::SubresourceView;
using graphics::Texel;

uint32_t Blocks(uint32_t texels, uint32_t block) { return (texels + block - 1) / block; }

// The aspect bits of `mask`, one at a time.
std::vector<uint32_t> EachAspect(uint32_t mask) {
  std::vector<uint32_t> aspects;
  for (uint32_t bit : {graphics::kAspectColor, graphics::kAspectDepth, graphics::kAspectStencil}) {
    if (mask & bit) aspects.push_back(bit);
  }
  return aspects;
}

// One 2-D slice of a copy: an array layer of a 1-D/2-D image, or a depth slice of a 3-D one.
struct Slice {
  SubresourceView view;
  uint32_t z;
};

Slice SliceOf(const Image& image, const VkImageSubresourceLayers& sub, int32_t offset_z, uint32_t i) {
  if (image.type() == VK_IMAGE_TYPE_3D) {
    return {image.View(sub.mipLevel, 0), static_cast<uint32_t>(offset_z) + i};
  }
  return {image.View(sub.mipLevel, sub.baseArrayLayer + i), 0};
}

// Blocks covering `texels`, in 64 bits so that no extent near 2^32 wraps around.
uint64_t Blocks64(uint64_t texels, uint32_t block) { return (texels + block - 1) / block; }

// Checks that `sub` at `offset` with `extent` (texels) lies inside `image`, in whole blocks.
// Sums are taken in 64 bits: a region whose base plus count wraps a 32-bit field is refused.
std::string CheckImageRegion(const Image& image, const VkImageSubresourceLayers& sub,
                             VkOffset3D offset, VkExtent3D extent) {
  const FormatInfo& format = image.format();
  if (!AspectsValid(format, sub.aspectMask)) {
    return "VUID-VkImageSubresourceLayers-aspectMask: the aspect mask names aspects " +
           FormatName(format) + " does not have";
  }
  if (sub.mipLevel >= image.mip_levels()) {
    return "VUID-vkCmdCopyImage-srcSubresource-07967: mipLevel must be less than the image's mipLevels";
  }
  if (sub.layerCount == 0 || uint64_t{sub.baseArrayLayer} + sub.layerCount > image.array_layers()) {
    return "VUID-vkCmdCopyImage-srcSubresource-07968: the array layers must lie inside the image";
  }
  if (extent.width == 0 || extent.height == 0 || extent.depth == 0) {
    return "VUID-VkImageCopy-extent-06668: extents must not be 0";
  }
  if (offset.x < 0 || offset.y < 0 || offset.z < 0) {
    return "VUID-VkBufferImageCopy-imageOffset-00197: offsets must not be negative";
  }
  const VkExtent3D level = image.LevelExtent(sub.mipLevel);
  const uint32_t bw = format.block_width, bh = format.block_height;
  const auto x = static_cast<uint32_t>(offset.x), y = static_cast<uint32_t>(offset.y),
             z = static_cast<uint32_t>(offset.z);
  if (x % bw != 0 || y % bh != 0) {
    return "VUID-VkBufferImageCopy-bufferOffset-07737: offsets of compressed images must be "
           "multiples of the block size";
  }
  if (x / bw + Blocks64(extent.width, bw) > Blocks(level.width, bw) ||
      y / bh + Blocks64(extent.height, bh) > Blocks(level.height, bh) ||
      uint64_t{z} + extent.depth > level.depth) {
    return "VUID-VkBufferImageCopy-imageOffset-00197/00198/00200: the region must lie inside the "
           "image subresource";
  }
  if (image.type() == VK_IMAGE_TYPE_3D && (sub.baseArrayLayer != 0 || sub.layerCount != 1)) {
    return "VUID-vkCmdCopyImage-apiVersion-07932: a 3-D image has one array layer";
  }
  return {};
}

// The buffer side of a buffer/image copy, in blocks.
struct BufferLayout {
  VkDeviceSize row_pitch, slice_pitch, texel_bytes;
};

BufferLayout BufferLayoutOf(const VkBufferImageCopy& r, const FormatInfo& copy_format) {
  const uint32_t row_length = r.bufferRowLength != 0 ? r.bufferRowLength : r.imageExtent.width;
  const uint32_t image_height = r.bufferImageHeight != 0 ? r.bufferImageHeight : r.imageExtent.height;
  const VkDeviceSize tb = copy_format.texel_bytes;
  const VkDeviceSize row = VkDeviceSize{Blocks(row_length, copy_format.block_width)} * tb;
  return {row, row * Blocks(image_height, copy_format.block_height), tb};
}

uint32_t SliceCount(const Image& image, const VkImageSubresourceLayers& sub, VkExtent3D extent) {
  return image.type() == VK_IMAGE_TYPE_3D ? extent.depth : sub.layerCount;
}


// Moves `count` blocks between a buffer and an image row, in either direction, converting
// between the buffer's aspect layout and the image's texel when they differ.
void MoveRow(const FormatInfo& image_format, const FormatInfo& copy_format, uint32_t aspect,
             std::byte* image_row, std::byte* buffer_row, uint32_t count, bool to_image) {
  const size_t it = image_format.texel_bytes, bt = copy_format.texel_bytes;
  if (&image_format == &copy_format) {
    if (to_image) {
      std::memmove(image_row, buffer_row, count * it);
    } else {
      std::memmove(buffer_row, image_row, count * it);
    }
    return;
  }
  for (uint32_t b = 0; b < count; ++b) {
    if (to_image) {
      graphics::EncodeTexel(image_format, graphics::DecodeTexel(copy_format, buffer_row + b * bt, aspect),
                            image_row + b * it, aspect);
    } else {
      graphics::EncodeTexel(copy_format, graphics::DecodeTexel(image_format, image_row + b * it, aspect),
                            buffer_row + b * bt, aspect);
    }
  }
}

std::string Plural(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

std::string CheckBufferImageCopy(const Buffer& buffer, const Image& image, const VkBufferImageCopy& r) {
  if (image.samples() != 1) {
    return "VUID-vkCmdCopyBufferToImage-dstImage-07973: buffer copies need a single-sampled image";
  }
  if (std::string why = CheckImageRegion(image, r.imageSubresource, r.imageOffset, r.imageExtent);
      !why.empty()) {
    return why;
  }
  const FormatInfo& format = image.format();
  if ((format.has_depth() || format.has_stencil()) &&
      EachAspect(r.imageSubresource.aspectMask).size() != 1) {
    return "VUID-vkCmdCopyBufferToImage-aspectMask-00212: a buffer copy names exactly one aspect";
  }
  if ((r.bufferRowLength != 0 && r.bufferRowLength < r.imageExtent.width) ||
      (r.bufferImageHeight != 0 && r.bufferImageHeight < r.imageExtent.height)) {
    return "VUID-VkBufferImageCopy-bufferRowLength-09101/09102: bufferRowLength and "
           "bufferImageHeight must be 0 or at least the extent";
  }
  const FormatInfo& copy_format = graphics::CopyFormatOfAspect(format, r.imageSubresource.aspectMask);
  const uint32_t slices = SliceCount(image, r.imageSubresource, r.imageExtent);
  // The end of the region's last block in the buffer, in 128 bits: row lengths, image heights
  // and offsets near the top of their types must not wrap around to something small.
  using Wide = unsigned __int128;
  const uint32_t row_length = r.bufferRowLength != 0 ? r.bufferRowLength : r.imageExtent.width;
  const uint32_t image_height = r.bufferImageHeight != 0 ? r.bufferImageHeight : r.imageExtent.height;
  const Wide row_pitch = Wide{Blocks64(row_length, copy_format.block_width)} * copy_format.texel_bytes;
  const Wide slice_pitch = row_pitch * Blocks64(image_height, copy_format.block_height);
  const Wide last = Wide{r.bufferOffset} + Wide{slices - 1} * slice_pitch +
                    Wide{Blocks64(r.imageExtent.height, copy_format.block_height) - 1} * row_pitch +
                    Wide{Blocks64(r.imageExtent.width, copy_format.block_width)} * copy_format.texel_bytes;
  if (last > buffer.size()) {
    return "VUID-vkCmdCopyBufferToImage-pRegions-00171: the region must lie inside the buffer";
  }
  return {};
}

void CopyBufferToImageCommand::Execute(ExecutionContext&) const {
  for (const VkBufferImageCopy& r : regions_) {
    const FormatInfo& format = image_->format();
    const uint32_t aspect = r.imageSubresource.aspectMask;
    const FormatInfo& copy_format = graphics::CopyFormatOfAspect(format, aspect);
    const BufferLayout layout = BufferLayoutOf(r, copy_format);
    const uint32_t rows = Blocks(r.imageExtent.height, format.block_height);
    const uint32_t blocks = Blocks(r.imageExtent.width, format.block_width);
    const uint32_t slices = SliceCount(*image_, r.imageSubresource, r.imageExtent);
    for (uint32_t i = 0; i < slices; ++i) {
      const Slice slice = SliceOf(*image_, r.imageSubresource, r.imageOffset.z, i);
      for (uint32_t row = 0; row < rows; ++row) {
        std::byte* image_row = slice.view.BlockAt(static_cast<uint32_t>(r.imageOffset.x),
                                                  static_cast<uint32_t>(r.imageOffset.y) +
                                                      row * format.block_height,
                                                  slice.z);
        std::byte* buffer_row = buffer_->data() + r.bufferOffset + i * layout.slice_pitch +
                                row * layout.row_pitch;
        MoveRow(format, copy_format, aspect, image_row, buffer_row, blocks, to_image_);
      }
    }
  }
}

std::string CopyBufferToImageCommand::Describe() const {
  return std::string(to_image_ ? "vkCmdCopyBufferToImage(" : "vkCmdCopyImageToBuffer(") +
         FormatName(image_->format()) + ", " + Plural(regions_.size(), "region") + ")";
}

void CopyImageCommand::Execute(ExecutionContext&) const {
  const FormatInfo& sf = src_->format();
  const FormatInfo& df = dst_->format();
  for (const VkImageCopy& r : regions_) {
    const uint32_t rows = Blocks(r.extent.height, sf.block_height);
    const uint32_t blocks = Blocks(r.extent.width, sf.block_width);
    const uint32_t slices = std::max(r.srcSubresource.layerCount, r.extent.depth);
    for (uint32_t aspect : EachAspect(r.srcSubresource.aspectMask)) {
      // Texel by texel only for one aspect of a combined depth/stencil texel.
      const bool per_texel = sf.has_depth() && sf.has_stencil();
      for (uint32_t i = 0; i < slices; ++i) {
        const Slice s = SliceOf(*src_, r.srcSubresource, r.srcOffset.z, i);
        const Slice d = SliceOf(*dst_, r.dstSubresource, r.dstOffset.z, i);
        for (uint32_t row = 0; row < rows * src_->samples(); ++row) {  // every sample's rows
          const uint32_t sample = row / rows, y = row % rows;
          std::byte* from = graphics::SamplePlane(s.view, sample)
                                .BlockAt(static_cast<uint32_t>(r.srcOffset.x),
                                         static_cast<uint32_t>(r.srcOffset.y) + y * sf.block_height, s.z);
          std::byte* to = graphics::SamplePlane(d.view, sample)
                              .BlockAt(static_cast<uint32_t>(r.dstOffset.x),
                                       static_cast<uint32_t>(r.dstOffset.y) + y * df.block_height, d.z);
          if (!per_texel) {
            std::memmove(to, from, size_t{blocks} * sf.texel_bytes);
            continue;
          }
          for (uint32_t b = 0; b < blocks; ++b) {
            graphics::EncodeTexel(df, graphics::DecodeTexel(sf, from + b * sf.texel_bytes, aspect),
                                  to + b * df.texel_bytes, aspect);
          }
        }
      }
    }
  }
}

std::string CopyImageCommand::Describe() const {
  return std::string("vkCmdCopyImage(") + FormatName(src_->format()) + " -> " + FormatName(dst_->format()) + ", " +
         Plural(regions_.size(), "region") + ")";
}

void BlitImageCommand::Execute(ExecutionContext&) const {
  for (const VkImageBlit& r : regions_) {
    const bool is_3d = src_->type() == VK_IMAGE_TYPE_3D;
    const uint32_t layers = is_3d ? 1 : r.srcSubresource.layerCount;
    auto offset = [&](const VkOffset3D& o) {
      return graphics::Offset3{o.x, o.y, is_3d ? o.z : 0};
    };
    for (uint32_t aspect : EachAspect(r.srcSubresource.aspectMask)) {
      for (uint32_t i = 0; i < layers; ++i) {
        const SubresourceView src = src_->View(r.srcSubresource.mipLevel, r.srcSubresource.baseArrayLayer + i);
        const SubresourceView dst = dst_->View(r.dstSubresource.mipLevel, r.dstSubresource.baseArrayLayer + i);
        graphics::Offset3 s0 = offset(r.srcOffsets[0]), s1 = offset(r.srcOffsets[1]);
        graphics::Offset3 d0 = offset(r.dstOffsets[0]), d1 = offset(r.dstOffsets[1]);
        if (!is_3d) {
          s1.z = d1.z = 1;
        }
        graphics::BlitRegion(src, s0, s1, dst, d0, d1, aspect, filter_);
      }
    }
  }
}

std::string BlitImageCommand::Describe() const {
  return std::string("vkCmdBlitImage(") + FormatName(src_->format()) + " -> " + FormatName(dst_->format()) + ", " +
         Plural(regions_.size(), "region") +
         (filter_ == graphics::BlitFilter::kLinear ? ", linear)" : ", nearest)");
}

void ClearImageCommand::Execute(ExecutionContext&) const {
  const FormatInfo& format = image_->format();
  for (const VkImageSubresourceRange& range : ranges_) {
    for (uint32_t level = range.baseMipLevel; level < range.baseMipLevel + range.levelCount; ++level) {
      for (uint32_t layer = range.baseArrayLayer; layer < range.baseArrayLayer + range.layerCount; ++layer) {
        for (uint32_t sample = 0; sample < image_->samples(); ++sample) {
        const SubresourceView view = graphics::SamplePlane(image_->View(level, layer), sample);
        for (uint32_t z = 0; z < view.depth; ++z) {
          for (uint32_t y = 0; y < view.height; ++y) {
            for (uint32_t x = 0; x < view.width; ++x) {
              for (uint32_t aspect : EachAspect(aspects_ & range.aspectMask)) {
                graphics::EncodeTexel(format, value_, view.BlockAt(x, y, z), aspect);
              }
            }
          }
        }
        }
      }
    }
  }
}

std::string ClearImageCommand::Describe() const {
  return std::string(name_) + "(" + FormatName(image_->format()) + ", " + Plural(ranges_.size(), "range") + ")";
}

namespace {

bool LayoutValidForBarrier(VkImageLayout layout) {
  return layout != VK_IMAGE_LAYOUT_UNDEFINED && layout != VK_IMAGE_LAYOUT_PREINITIALIZED;
}

void CheckBarrier(const Device* device, const char* command, VkImage handle,
                  VkImageSubresourceRange range, VkImageLayout new_layout) {
  const Image* image = FromHandle<Image>(handle);
  if (image == nullptr) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-VkImageMemoryBarrier-image-parameter: image must be valid");
    return;
  }
  if (std::string why = ResolveRange(*image, &range); !why.empty()) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-VkImageMemoryBarrier-subresourceRange-01486..01725: " + why);
  }
  if (!LayoutValidForBarrier(new_layout)) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-VkImageMemoryBarrier-newLayout-01198: newLayout must not "
           "be UNDEFINED or PREINITIALIZED");
  }
}

}  // namespace

void ValidateImageBarriers(const Device* device, const char* command, uint32_t count,
                           const VkImageMemoryBarrier* barriers) {
  for (uint32_t i = 0; i < count; ++i) {
    CheckBarrier(device, command, barriers[i].image, barriers[i].subresourceRange, barriers[i].newLayout);
  }
}

void ValidateImageBarriers2(const Device* device, const char* command, const VkDependencyInfo* info) {
  if (info == nullptr) return;
  for (uint32_t i = 0; i < info->imageMemoryBarrierCount; ++i) {
    const VkImageMemoryBarrier2& b = info->pImageMemoryBarriers[i];
    CheckBarrier(device, command, b.image, b.subresourceRange, b.newLayout);
  }
}

// --- Recording ------------------------------------------------------------------------------

namespace {

// Keeps the regions that pass `check`, reporting the others.
template <typename Region, typename Check>
std::vector<Region> CheckedRegions(const CommandBuffer* cb, const char* command, const Region* regions,
                                   uint32_t count, Check check) {
  std::vector<Region> kept;
  for (uint32_t i = 0; i < count; ++i) {
    if (std::string why = check(regions[i]); !why.empty()) {
      Report(cb->device(), MessageKind::kInvalidUsage,
             std::string(command) + ": region " + std::to_string(i) + " dropped: " + why);
      continue;
    }
    kept.push_back(regions[i]);
  }
  return kept;
}

VkBufferImageCopy Narrow(const VkBufferImageCopy2& r) {
  return {r.bufferOffset, r.bufferRowLength, r.bufferImageHeight, r.imageSubresource,
          r.imageOffset, r.imageExtent};
}

void RecordBufferImageCopy(VkCommandBuffer commandBuffer, VkBuffer buffer, VkImage image,
                           const VkBufferImageCopy* regions, uint32_t count, bool to_image) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Buffer* b = FromHandle<Buffer>(buffer);
  const Image* img = FromHandle<Image>(image);
  const char* name = to_image ? "vkCmdCopyBufferToImage" : "vkCmdCopyImageToBuffer";
  auto kept = CheckedRegions(cb, name, regions, count, [&](const VkBufferImageCopy& r) {
    return CheckBufferImageCopy(*b, *img, r);
  });
  cb->Record<CopyBufferToImageCommand>(b, img, std::move(kept), to_image);
}

}  // namespace

std::string CheckImageCopy(const Image& src, const Image& dst, const VkImageCopy& r) {
  if (std::string why = CheckImageRegion(src, r.srcSubresource, r.srcOffset, r.extent); !why.empty()) {
    return "source: " + why;
  }
  const FormatInfo& sf = src.format();
  const FormatInfo& df = dst.format();
  if (src.samples() != dst.samples()) {
    return "VUID-vkCmdCopyImage-srcImage-00136: both images must have the same sample count";
  }
  if (sf.texel_bytes != df.texel_bytes) {
    return "VUID-vkCmdCopyImage-srcImage-01548: the formats must be size-compatible";
  }
  if ((sf.has_depth() || sf.has_stencil() || df.has_depth() || df.has_stencil()) && &sf != &df) {
    return "VUID-vkCmdCopyImage-srcImage-01548: depth/stencil images copy only to the same format";
  }
  if (r.srcSubresource.aspectMask != r.dstSubresource.aspectMask) {
    return "VUID-vkCmdCopyImage-srcImage-01551: source and destination aspects must match";
  }
  // The destination extent, in its own texels: the same number of blocks.
  const VkExtent3D dst_extent{Blocks(r.extent.width, sf.block_width) * df.block_width,
                              Blocks(r.extent.height, sf.block_height) * df.block_height,
                              dst.type() == VK_IMAGE_TYPE_3D ? std::max(r.extent.depth, r.srcSubresource.layerCount) : 1};
  if (std::string why = CheckImageRegion(dst, r.dstSubresource, r.dstOffset, dst_extent); !why.empty()) {
    return "destination: " + why;
  }
  if (std::max(r.srcSubresource.layerCount, r.extent.depth) !=
      std::max(r.dstSubresource.layerCount, dst.type() == VK_IMAGE_TYPE_3D ? dst_extent.depth : 1u)) {
    return "VUID-vkCmdCopyImage-srcImage-08793: the number of layers or slices must match";
  }
  return {};
}

std::string CheckBlit(const Image& src, const Image& dst, const VkImageBlit& r, VkFilter filter) {
  auto check_side = [](const Image& image, const VkImageSubresourceLayers& sub, const VkOffset3D* o) -> std::string {
    VkOffset3D lo{std::min(o[0].x, o[1].x), std::min(o[0].y, o[1].y), std::min(o[0].z, o[1].z)};
    // Differences in 64 bits: two offsets of opposite sign may be 2^32 - 1 apart.
    auto span = [](int32_t a, int32_t b) { return static_cast<uint32_t>(std::llabs(int64_t{b} - int64_t{a})); };
    VkExtent3D e{span(o[0].x, o[1].x), span(o[0].y, o[1].y), span(o[0].z, o[1].z)};
    if (image.type() != VK_IMAGE_TYPE_3D) {
      if (lo.z != 0 || e.depth != 1) return "VUID-vkCmdBlitImage-srcImage-00247: z offsets of a 1-D or 2-D image are 0 and 1";
    }
    if (e.width == 0 || e.height == 0 || e.depth == 0) return {};  // an empty region blits nothing
    return CheckImageRegion(image, sub, lo, e);
  };
  if (src.samples() != 1 || dst.samples() != 1) {
    return "VUID-vkCmdBlitImage-srcImage-00233/dstImage-00234: blits need single-sampled images";
  }
  if (std::string why = check_side(src, r.srcSubresource, r.srcOffsets); !why.empty()) return "source: " + why;
  if (std::string why = check_side(dst, r.dstSubresource, r.dstOffsets); !why.empty()) return "destination: " + why;
  const FormatInfo& sf = src.format();
  const FormatInfo& df = dst.format();
  if (df.compressed()) return "VUID-vkCmdBlitImage-dstImage-02000: the destination format must support BLIT_DST";
  const auto sc = sf.texel_class(graphics::kAspectColor), dc = df.texel_class(graphics::kAspectColor);
  if ((sc == graphics::TexelClass::kFloat) != (dc == graphics::TexelClass::kFloat) ||
      (sc != dc && sc != graphics::TexelClass::kFloat)) {
    return "VUID-vkCmdBlitImage-srcImage-00229/00230: integer formats blit only to integer formats "
           "of the same signedness";
  }
  if ((sf.has_depth() || sf.has_stencil() || df.has_depth() || df.has_stencil()) && &sf != &df) {
    return "VUID-vkCmdBlitImage-srcImage-00231: depth/stencil images blit only to the same format";
  }
  if (filter == VK_FILTER_LINEAR && (sc != graphics::TexelClass::kFloat || sf.has_depth() || sf.has_stencil())) {
    return "VUID-vkCmdBlitImage-filter-02001: linear blits need SAMPLED_IMAGE_FILTER_LINEAR";
  }
  if (r.srcSubresource.layerCount != r.dstSubresource.layerCount ||
      r.srcSubresource.aspectMask != r.dstSubresource.aspectMask) {
    return "VUID-VkImageBlit-layerCount-08800/aspectMask-00238: layers and aspects must match";
  }
  return {};
}

void vkCmdCopyBufferToImage(VkCommandBuffer commandBuffer, VkBuffer srcBuffer, VkImage dstImage,
                            VkImageLayout, uint32_t regionCount, const VkBufferImageCopy* pRegions) {
  RecordBufferImageCopy(commandBuffer, srcBuffer, dstImage, pRegions, regionCount, true);
}

void vkCmdCopyImageToBuffer(VkCommandBuffer commandBuffer, VkImage srcImage, VkImageLayout,
                            VkBuffer dstBuffer, uint32_t regionCount, const VkBufferImageCopy* pRegions) {
  RecordBufferImageCopy(commandBuffer, dstBuffer, srcImage, pRegions, regionCount, false);
}

void vkCmdCopyBufferToImage2(VkCommandBuffer commandBuffer, const VkCopyBufferToImageInfo2* pInfo) {
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t i = 0; i < pInfo->regionCount; ++i) regions.push_back(Narrow(pInfo->pRegions[i]));
  RecordBufferImageCopy(commandBuffer, pInfo->srcBuffer, pInfo->dstImage, regions.data(),
                        pInfo->regionCount, true);
}

void vkCmdCopyImageToBuffer2(VkCommandBuffer commandBuffer, const VkCopyImageToBufferInfo2* pInfo) {
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t i = 0; i < pInfo->regionCount; ++i) regions.push_back(Narrow(pInfo->pRegions[i]));
  RecordBufferImageCopy(commandBuffer, pInfo->dstBuffer, pInfo->srcImage, regions.data(),
                        pInfo->regionCount, false);
}

void vkCmdCopyImage(VkCommandBuffer commandBuffer, VkImage srcImage, VkImageLayout, VkImage dstImage,
                    VkImageLayout, uint32_t regionCount, const VkImageCopy* pRegions) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Image* src = FromHandle<Image>(srcImage);
  const Image* dst = FromHandle<Image>(dstImage);
  auto kept = CheckedRegions(cb, "vkCmdCopyImage", pRegions, regionCount,
                             [&](const VkImageCopy& r) { return CheckImageCopy(*src, *dst, r); });
  cb->Record<CopyImageCommand>(src, dst, std::move(kept));
}

void vkCmdCopyImage2(VkCommandBuffer commandBuffer, const VkCopyImageInfo2* pInfo) {
  std::vector<VkImageCopy> regions;
  for (uint32_t i = 0; i < pInfo->regionCount; ++i) {
    const VkImageCopy2& r = pInfo->pRegions[i];
    regions.push_back({r.srcSubresource, r.srcOffset, r.dstSubresource, r.dstOffset, r.extent});
  }
  vkCmdCopyImage(commandBuffer, pInfo->srcImage, pInfo->srcImageLayout, pInfo->dstImage,
                 pInfo->dstImageLayout, pInfo->regionCount, regions.data());
}

void vkCmdBlitImage(VkCommandBuffer commandBuffer, VkImage srcImage, VkImageLayout, VkImage dstImage,
                    VkImageLayout, uint32_t regionCount, const VkImageBlit* pRegions, VkFilter filter) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Image* src = FromHandle<Image>(srcImage);
  const Image* dst = FromHandle<Image>(dstImage);
  if (filter != VK_FILTER_NEAREST && filter != VK_FILTER_LINEAR) {
    Report(cb->device(), MessageKind::kUnsupported, "vkCmdBlitImage: only NEAREST and LINEAR filters");
    return;
  }
  auto kept = CheckedRegions(cb, "vkCmdBlitImage", pRegions, regionCount,
                             [&](const VkImageBlit& r) { return CheckBlit(*src, *dst, r, filter); });
  cb->Record<BlitImageCommand>(src, dst, std::move(kept),
                               filter == VK_FILTER_LINEAR ? graphics::BlitFilter::kLinear
                                                          : graphics::BlitFilter::kNearest);
}

void vkCmdBlitImage2(VkCommandBuffer commandBuffer, const VkBlitImageInfo2* pInfo) {
  std::vector<VkImageBlit> regions;
  for (uint32_t i = 0; i < pInfo->regionCount; ++i) {
    const VkImageBlit2& r = pInfo->pRegions[i];
    regions.push_back({r.srcSubresource, {r.srcOffsets[0], r.srcOffsets[1]}, r.dstSubresource,
                       {r.dstOffsets[0], r.dstOffsets[1]}});
  }
  vkCmdBlitImage(commandBuffer, pInfo->srcImage, pInfo->srcImageLayout, pInfo->dstImage,
                 pInfo->dstImageLayout, pInfo->regionCount, regions.data(), pInfo->filter);
}

namespace {

std::string CheckResolve(const Image& src, const Image& dst, const VkImageResolve& r) {
  if (src.samples() == 1) return "VUID-vkCmdResolveImage-srcImage-00257: the source must be multisampled";
  if (dst.samples() != 1) return "VUID-vkCmdResolveImage-dstImage-00259: the destination must be single-sampled";
  if (&src.format() != &dst.format()) {
    return "VUID-vkCmdResolveImage-srcImage-01386: source and destination must have the same format";
  }
  if (r.srcSubresource.aspectMask != VK_IMAGE_ASPECT_COLOR_BIT ||
      r.dstSubresource.aspectMask != VK_IMAGE_ASPECT_COLOR_BIT) {
    return "VUID-VkImageResolve-aspectMask-00266: resolves are of the color aspect";
  }
  if (r.srcSubresource.layerCount != r.dstSubresource.layerCount) {
    return "VUID-VkImageResolve-layerCount-08803: source and destination layer counts must match";
  }
  if (std::string why = CheckImageRegion(src, r.srcSubresource, r.srcOffset, r.extent); !why.empty()) {
    return "source: " + why;
  }
  if (std::string why = CheckImageRegion(dst, r.dstSubresource, r.dstOffset, r.extent); !why.empty()) {
    return "destination: " + why;
  }
  return {};
}

// The part of `view` from texel (x, y) on (inside the view).
SubresourceView From(const SubresourceView& view, uint32_t x, uint32_t y) {
  SubresourceView part = view;
  part.data = view.BlockAt(x, y, 0);
  part.width = view.width - x;
  part.height = view.height - y;
  return part;
}

}  // namespace

void ResolveImageCommand::Execute(ExecutionContext&) const {
  for (const VkImageResolve& r : regions_) {
    for (uint32_t i = 0; i < r.srcSubresource.layerCount; ++i) {
      const SubresourceView src = From(src_->View(r.srcSubresource.mipLevel, r.srcSubresource.baseArrayLayer + i),
                                       static_cast<uint32_t>(r.srcOffset.x), static_cast<uint32_t>(r.srcOffset.y));
      const SubresourceView dst = From(dst_->View(r.dstSubresource.mipLevel, r.dstSubresource.baseArrayLayer + i),
                                       static_cast<uint32_t>(r.dstOffset.x), static_cast<uint32_t>(r.dstOffset.y));
      graphics::ResolveRegion(src, 0, src_->samples(), dst, 0, 0, 0, r.extent.width, r.extent.height,
                              graphics::kAspectColor, graphics::ResolveMode::kAverage);
    }
  }
}

std::string ResolveImageCommand::Describe() const {
  return std::string("vkCmdResolveImage(") + FormatName(src_->format()) + ", " + std::to_string(src_->samples()) +
         " samples, " + Plural(regions_.size(), "region") + ")";
}

void vkCmdResolveImage(VkCommandBuffer commandBuffer, VkImage srcImage, VkImageLayout, VkImage dstImage,
                       VkImageLayout, uint32_t regionCount, const VkImageResolve* pRegions) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Image* src = FromHandle<Image>(srcImage);
  const Image* dst = FromHandle<Image>(dstImage);
  auto kept = CheckedRegions(cb, "vkCmdResolveImage", pRegions, regionCount,
                             [&](const VkImageResolve& r) { return CheckResolve(*src, *dst, r); });
  cb->Record<ResolveImageCommand>(src, dst, std::move(kept));
}

void vkCmdResolveImage2(VkCommandBuffer commandBuffer, const VkResolveImageInfo2* pInfo) {
  std::vector<VkImageResolve> regions;
  for (uint32_t i = 0; i < pInfo->regionCount; ++i) {
    const VkImageResolve2& r = pInfo->pRegions[i];
    regions.push_back({r.srcSubresource, r.srcOffset, r.dstSubresource, r.dstOffset, r.extent});
  }
  vkCmdResolveImage(commandBuffer, pInfo->srcImage, pInfo->srcImageLayout, pInfo->dstImage,
                    pInfo->dstImageLayout, pInfo->regionCount, regions.data());
}

namespace {

void RecordClear(CommandBuffer* cb, const Image* image, const Texel& value, uint32_t aspects,
                 uint32_t count, const VkImageSubresourceRange* ranges, const char* name) {
  std::vector<VkImageSubresourceRange> kept;
  for (uint32_t i = 0; i < count; ++i) {
    VkImageSubresourceRange range = ranges[i];
    if (std::string why = ResolveRange(*image, &range); !why.empty()) {
      Report(cb->device(), MessageKind::kInvalidUsage,
             std::string(name) + ": range " + std::to_string(i) + " dropped: " + why);
      continue;
    }
    kept.push_back(range);
  }
  cb->Record<ClearImageCommand>(image, value, aspects, std::move(kept), name);
}

}  // namespace

void vkCmdClearColorImage(VkCommandBuffer commandBuffer, VkImage image, VkImageLayout,
                          const VkClearColorValue* pColor, uint32_t rangeCount,
                          const VkImageSubresourceRange* pRanges) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Image* img = FromHandle<Image>(image);
  const FormatInfo& format = img->format();
  if (format.compressed() || format.has_depth() || format.has_stencil()) {
    Report(cb->device(), MessageKind::kInvalidUsage,
           "vkCmdClearColorImage: VUID-vkCmdClearColorImage-image-00007: the image must not have a "
           "compressed or depth/stencil format");
    return;
  }
  Texel value;
  for (size_t c = 0; c < 4; ++c) {
    value.f[c] = pColor->float32[c];
    value.i[c] = format.texel_class(graphics::kAspectColor) == graphics::TexelClass::kSint
                     ? static_cast<uint64_t>(static_cast<int64_t>(pColor->int32[c]))
                     : uint64_t{pColor->uint32[c]};
  }
  RecordClear(cb, img, value, graphics::kAspectColor, rangeCount, pRanges, "vkCmdClearColorImage");
}

void vkCmdClearDepthStencilImage(VkCommandBuffer commandBuffer, VkImage image, VkImageLayout,
                                 const VkClearDepthStencilValue* pDepthStencil, uint32_t rangeCount,
                                 const VkImageSubresourceRange* pRanges) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const Image* img = FromHandle<Image>(image);
  const FormatInfo& format = img->format();
  if (!format.has_depth() && !format.has_stencil()) {
    Report(cb->device(), MessageKind::kInvalidUsage,
           "vkCmdClearDepthStencilImage: VUID-vkCmdClearDepthStencilImage-image-00014: the image "
           "must have a depth/stencil format");
    return;
  }
  if (pDepthStencil->depth < 0.0f || pDepthStencil->depth > 1.0f) {
    Report(cb->device(), MessageKind::kInvalidUsage,
           "vkCmdClearDepthStencilImage: VUID-VkClearDepthStencilValue-depth-00022: depth must be "
           "in [0, 1]");
    return;
  }
  Texel value;
  value.f[0] = pDepthStencil->depth;
  value.i[0] = pDepthStencil->stencil & 0xFFu;  // the stencil aspect keeps the low 8 bits
  RecordClear(cb, img, value, graphics::kAspectDepth | graphics::kAspectStencil, rangeCount, pRanges,
              "vkCmdClearDepthStencilImage");
}

}  // namespace vksim::icd
