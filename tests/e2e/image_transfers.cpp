// Image transfers through the loader, on any driver: every format the device advertises as a
// transfer source and destination (optimal tiling) round-trips through upload (buffer with
// padded rows, padded layers and an offset), image-to-image copy and download, for every aspect,
// two mip levels and two array layers; blits (scaled, flipped, format-converting, nearest and
// linear; where the queue has graphics, which they need) match a CPU reference written from the
// spec's formulas; clears write the spec's
// conversions of their values; a linear image's vkGetImageSubresourceLayout is honest. Block
// sizes come from Khronos' vulkan_format_traits.hpp, not from the driver under test. Buffers
// belong to the Context (destroyed with it); images are destroyed here.
//
//   image_transfers [--validate]
#include <vulkan/vulkan.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>
#include <vulkan/vulkan_format_traits.hpp>

#include "common/sample_app.h"

namespace {

using samples::Context;
using samples::HostBuffer;

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};

uint32_t MemoryType(const Context& ctx, uint32_t allowed, VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  }
  throw samples::SampleError("no memory type for an image");
}

Image CreateImage(Context& ctx, VkFormat format, VkExtent3D extent, uint32_t mips, uint32_t layers,
                  VkImageUsageFlags usage, VkImageTiling tiling = VK_IMAGE_TILING_OPTIMAL,
                  VkImageLayout initial = VK_IMAGE_LAYOUT_UNDEFINED) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = extent;
  info.mipLevels = mips;
  info.arrayLayers = layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = tiling;
  info.usage = usage;
  info.initialLayout = initial;
  Image image;
  SAMPLE_CHECK(vkCreateImage(ctx.device(), &info, nullptr, &image.image));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), image.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = MemoryType(ctx, req.memoryTypeBits,
                                     tiling == VK_IMAGE_TILING_LINEAR
                                         ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                         : 0);
  SAMPLE_CHECK(vkAllocateMemory(ctx.device(), &alloc, nullptr, &image.memory));
  SAMPLE_CHECK(vkBindImageMemory(ctx.device(), image.image, image.memory, 0));
  return image;
}

void Destroy(Context& ctx, Image& image) {
  vkDestroyImage(ctx.device(), image.image, nullptr);
  vkFreeMemory(ctx.device(), image.memory, nullptr);
}

VkImageAspectFlags AspectsOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
      return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_S8_UINT:
      return VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
      return VK_IMAGE_ASPECT_COLOR_BIT;
  }
}

// Bytes of one texel (block) of `aspect` in a buffer copy (spec, "Copying Data Between Buffers
// and Images"), and the bits of it that carry data.
struct CopyTexel {
  uint32_t bytes;
  uint32_t data_mask;  // for 4-byte texels: X8_D24's top byte is undefined
};

CopyTexel CopyTexelOf(VkFormat format, VkImageAspectFlags aspect) {
  if (aspect == VK_IMAGE_ASPECT_STENCIL_BIT) return {1, 0xFF};
  if (aspect == VK_IMAGE_ASPECT_DEPTH_BIT) {
    if (format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D16_UNORM_S8_UINT) return {2, 0xFFFF};
    if (format == VK_FORMAT_X8_D24_UNORM_PACK32 || format == VK_FORMAT_D24_UNORM_S8_UINT) {
      return {4, 0x00FFFFFF};
    }
    return {4, 0xFFFFFFFF};
  }
  return {vk::blockSize(static_cast<vk::Format>(format)), 0xFFFFFFFF};
}

void Barrier(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspects, VkImageLayout from,
             VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspects, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
}

void ToHost(VkCommandBuffer cb) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &b, 0,
                       nullptr, 0, nullptr);
}

uint32_t Ceil(uint32_t a, uint32_t b) { return (a + b - 1) / b; }
VkDeviceSize AlignUp(VkDeviceSize a, VkDeviceSize b) { return (a + b - 1) / b * b; }

struct Failures {
  int count = 0;
  void Fail(const std::string& what) {
    if (++count <= 10) std::printf("image_transfers: %s\n", what.c_str());
  }
};

// vkCmdBlitImage and vkCmdClearDepthStencilImage need a graphics queue; the Context's queue
// family is the first with compute.
bool HasGraphicsQueue(const Context& ctx) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &count, families.data());
  for (const VkQueueFamilyProperties& f : families) {
    if (f.queueFlags & VK_QUEUE_COMPUTE_BIT) return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
  }
  return false;
}

// Upload, copy, download of one format; returns whether it was tested.
bool RoundTrip(Context& ctx, VkFormat format, bool graphics, Failures& failures) {
  // Depth and stencil aspects are copied to and from buffers only on graphics queues.
  if (!graphics && AspectsOf(format) != VK_IMAGE_ASPECT_COLOR_BIT) return false;
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &props);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if ((props.optimalTilingFeatures & needed) != needed) return false;
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  VkImageFormatProperties limits;
  if (vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device(), format, VK_IMAGE_TYPE_2D,
                                               VK_IMAGE_TILING_OPTIMAL, usage, 0, &limits) != VK_SUCCESS) {
    return false;
  }
  const auto vf = static_cast<vk::Format>(format);
  const uint32_t bw = vk::blockExtent(vf)[0], bh = vk::blockExtent(vf)[1];
  const VkExtent3D extent{bw > 1 ? 3 * bw : 5, bh > 1 ? 2 * bh : 3, 1};
  const uint32_t mips = std::min(2u, limits.maxMipLevels), layers = std::min(2u, limits.maxArrayLayers);
  Image a = CreateImage(ctx, format, extent, mips, layers, usage);
  Image b = CreateImage(ctx, format, extent, mips, layers, usage);
  const VkImageAspectFlags all_aspects = AspectsOf(format);
  for (VkImageAspectFlags aspect : {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT,
                                    VK_IMAGE_ASPECT_STENCIL_BIT}) {
    if (!(all_aspects & aspect)) continue;
    const CopyTexel texel = CopyTexelOf(format, aspect);
    // Padded upload regions: rows 2 blocks longer, layers 1 block row taller, at an offset.
    std::vector<VkBufferImageCopy> up, down;
    VkDeviceSize up_size = 0, down_size = 0;
    for (uint32_t level = 0; level < mips; ++level) {
      const uint32_t w = std::max(1u, extent.width >> level), h = std::max(1u, extent.height >> level);
      const uint32_t row = Ceil(w, bw) + 2, rows = Ceil(h, bh) + 1;
      VkBufferImageCopy r{};
      // Offsets are multiples of the texel size and of 4 (depth/stencil copies need that).
      r.bufferOffset = AlignUp(up_size, 4 * texel.bytes) + 4 * texel.bytes;
      r.bufferRowLength = row * bw;
      r.bufferImageHeight = rows * bh;
      r.imageSubresource = {aspect, level, 0, layers};
      r.imageExtent = {w, h, 1};
      up.push_back(r);
      up_size = r.bufferOffset + VkDeviceSize{row} * rows * layers * texel.bytes;
      VkBufferImageCopy d = r;
      d.bufferOffset = AlignUp(down_size, 4 * texel.bytes);
      d.bufferRowLength = d.bufferImageHeight = 0;
      down.push_back(d);
      down_size = d.bufferOffset + VkDeviceSize{Ceil(w, bw)} * Ceil(h, bh) * layers * texel.bytes;
    }
    HostBuffer upload = ctx.CreateHostBuffer(up_size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    HostBuffer download = ctx.CreateHostBuffer(down_size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    auto* src = static_cast<uint8_t*>(upload.mapped);
    for (VkDeviceSize i = 0; i < up_size; ++i) src[i] = static_cast<uint8_t>(samples::Hash32(static_cast<uint32_t>(i) ^ format));
    if (format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D32_SFLOAT_S8_UINT) {
      if (aspect == VK_IMAGE_ASPECT_DEPTH_BIT) {  // depth data must lie in [0, 1]
        for (VkDeviceSize i = 0; i + 4 <= up_size; i += 4) {
          const float f = static_cast<float>(samples::Hash32(static_cast<uint32_t>(i)) % 1000001) / 1e6f;
          std::memcpy(src + i, &f, 4);
        }
      }
    }
    ctx.FlushToDevice(upload);
    std::memset(download.mapped, 0, down_size);
    ctx.SubmitAndWait([&](VkCommandBuffer cb) {
      Barrier(cb, a.image, all_aspects, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      Barrier(cb, b.image, all_aspects, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      vkCmdCopyBufferToImage(cb, upload.buffer, a.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             static_cast<uint32_t>(up.size()), up.data());
      Barrier(cb, a.image, all_aspects, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      std::vector<VkImageCopy> copies;
      for (const VkBufferImageCopy& r : up) {
        copies.push_back({r.imageSubresource, {0, 0, 0}, r.imageSubresource, {0, 0, 0}, r.imageExtent});
      }
      vkCmdCopyImage(cb, a.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, b.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, static_cast<uint32_t>(copies.size()), copies.data());
      Barrier(cb, b.image, all_aspects, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      vkCmdCopyImageToBuffer(cb, b.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, download.buffer,
                             static_cast<uint32_t>(down.size()), down.data());
      ToHost(cb);
    });
    ctx.InvalidateFromDevice(download);
    const auto* got = static_cast<const uint8_t*>(download.mapped);
    bool ok = true;
    for (size_t m = 0; m < up.size() && ok; ++m) {
      const uint32_t blocks_x = Ceil(up[m].imageExtent.width, bw), blocks_y = Ceil(up[m].imageExtent.height, bh);
      const uint32_t row = up[m].bufferRowLength / bw, rows = up[m].bufferImageHeight / bh;
      for (uint32_t layer = 0; layer < layers && ok; ++layer) {
        for (uint32_t y = 0; y < blocks_y && ok; ++y) {
          for (uint32_t x = 0; x < blocks_x && ok; ++x) {
            const uint8_t* want = src + up[m].bufferOffset + ((VkDeviceSize{layer} * rows + y) * row + x) * texel.bytes;
            const uint8_t* have = got + down[m].bufferOffset + ((VkDeviceSize{layer} * blocks_y + y) * blocks_x + x) * texel.bytes;
            for (uint32_t byte = 0; byte < texel.bytes; ++byte) {
              const uint32_t mask = byte < 4 ? (texel.data_mask >> (8 * byte)) & 0xFF : 0xFF;
              if ((want[byte] & mask) != (have[byte] & mask)) {
                failures.Fail(vk::to_string(vf) + " aspect " + std::to_string(aspect) + " level " +
                              std::to_string(m) + " layer " + std::to_string(layer) + " block " +
                              std::to_string(x) + "," + std::to_string(y) + " differs");
                ok = false;
                break;
              }
            }
          }
        }
      }
    }
  }
  Destroy(ctx, a);
  Destroy(ctx, b);
  return true;
}

// The spec's blit: destination texel centers mapped into the source region, sampled there.
std::array<float, 4> ReferenceBlit(const std::vector<uint8_t>& src, int sw, int sh, int x, int y,
                                   const VkImageBlit& r, bool linear) {
  auto map = [](int d, int d0, int d1, int s0, int s1) {
    return s0 + (d + 0.5) * 1.0 * (s1 - s0) / (d1 - d0) - (d0 * 1.0 * (s1 - s0) / (d1 - d0));
  };
  const double u = map(x, r.dstOffsets[0].x, r.dstOffsets[1].x, r.srcOffsets[0].x, r.srcOffsets[1].x);
  const double v = map(y, r.dstOffsets[0].y, r.dstOffsets[1].y, r.srcOffsets[0].y, r.srcOffsets[1].y);
  auto texel = [&](int i, int j, int c) {
    i = std::clamp(i, 0, sw - 1);
    j = std::clamp(j, 0, sh - 1);
    return src[(static_cast<size_t>(j) * sw + i) * 4 + c] / 255.0;
  };
  std::array<float, 4> out{};
  for (int c = 0; c < 4; ++c) {
    if (!linear) {
      out[c] = static_cast<float>(texel(static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)), c));
      continue;
    }
    const double fu = u - 0.5, fv = v - 0.5;
    const int i = static_cast<int>(std::floor(fu)), j = static_cast<int>(std::floor(fv));
    const double a = fu - i, b = fv - j;
    out[c] = static_cast<float>((1 - a) * (1 - b) * texel(i, j, c) + a * (1 - b) * texel(i + 1, j, c) +
                                (1 - a) * b * texel(i, j + 1, c) + a * b * texel(i + 1, j + 1, c));
  }
  return out;
}

void Blits(Context& ctx, Failures& failures) {
  const VkFormat src_format = VK_FORMAT_R8G8B8A8_UNORM, dst_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  VkFormatProperties sp, dp;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), src_format, &sp);
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), dst_format, &dp);
  if (!(sp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT) ||
      !(sp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) ||
      !(dp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT)) {
    failures.Fail("R8G8B8A8_UNORM -> R32G32B32A32_SFLOAT blits are not supported");
    return;
  }
  const int sw = 16, sh = 12, dw = 7, dh = 5;
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image src = CreateImage(ctx, src_format, {sw, sh, 1}, 1, 1, usage);
  Image dst = CreateImage(ctx, dst_format, {dw, dh, 1}, 1, 1, usage);
  HostBuffer upload = ctx.CreateHostBuffer(sw * sh * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  HostBuffer download = ctx.CreateHostBuffer(dw * dh * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  std::vector<uint8_t> pixels(sw * sh * 4);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>(samples::Hash32(static_cast<uint32_t>(i) + 99));
  std::memcpy(upload.mapped, pixels.data(), pixels.size());
  ctx.FlushToDevice(upload);
  // Scaled down, flipped in x, from a sub-rectangle of the source.
  VkImageBlit region{};
  region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[0] = {1, 0, 0};
  region.srcOffsets[1] = {15, 11, 1};
  region.dstOffsets[0] = {dw, 0, 0};
  region.dstOffsets[1] = {0, dh, 1};
  for (bool linear : {false, true}) {
    ctx.SubmitAndWait([&](VkCommandBuffer cb) {
      Barrier(cb, src.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      Barrier(cb, dst.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      VkBufferImageCopy up{};
      up.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      up.imageExtent = {sw, sh, 1};
      vkCmdCopyBufferToImage(cb, upload.buffer, src.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &up);
      Barrier(cb, src.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      vkCmdBlitImage(cb, src.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.image,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
      Barrier(cb, dst.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
      VkBufferImageCopy down{};
      down.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      down.imageExtent = {dw, dh, 1};
      vkCmdCopyImageToBuffer(cb, dst.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, download.buffer, 1, &down);
      ToHost(cb);
    });
    ctx.InvalidateFromDevice(download);
    const auto* got = static_cast<const float*>(download.mapped);
    // Nearest is exact; linear within 2/255 (drivers filter with 8-bit weights or better).
    const double tolerance = linear ? 2.0 / 255 : 1e-6;
    for (int y = 0; y < dh; ++y) {
      for (int x = 0; x < dw; ++x) {
        const auto want = ReferenceBlit(pixels, sw, sh, x, y, region, linear);
        for (int c = 0; c < 4; ++c) {
          const float have = got[(y * dw + x) * 4 + c];
          if (std::abs(have - want[c]) > tolerance) {
            failures.Fail(std::string(linear ? "linear" : "nearest") + " blit texel " + std::to_string(x) +
                          "," + std::to_string(y) + " channel " + std::to_string(c) + ": got " +
                          std::to_string(have) + ", expected " + std::to_string(want[c]));
          }
        }
      }
    }
  }
  Destroy(ctx, src);
  Destroy(ctx, dst);
}

// Clears a 3x2 image of `format` (one aspect) and returns the first texel's bytes of `aspect`.
std::vector<uint8_t> ClearAndRead(Context& ctx, VkFormat format, VkImageAspectFlags aspect,
                                  const std::function<void(VkCommandBuffer, VkImage)>& clear) {
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image image = CreateImage(ctx, format, {3, 2, 1}, 1, 1, usage);
  const CopyTexel texel = CopyTexelOf(format, aspect);
  HostBuffer download = ctx.CreateHostBuffer(6 * texel.bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  ctx.SubmitAndWait([&](VkCommandBuffer cb) {
    Barrier(cb, image.image, AspectsOf(format), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    clear(cb, image.image);
    Barrier(cb, image.image, AspectsOf(format), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy down{};
    down.imageSubresource = {aspect, 0, 0, 1};
    down.imageExtent = {3, 2, 1};
    vkCmdCopyImageToBuffer(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, download.buffer, 1, &down);
    ToHost(cb);
  });
  ctx.InvalidateFromDevice(download);
  const auto* bytes = static_cast<const uint8_t*>(download.mapped);
  std::vector<uint8_t> last(bytes + 5 * texel.bytes, bytes + 6 * texel.bytes);
  Destroy(ctx, image);
  return last;
}

void Clears(Context& ctx, Failures& failures, bool graphics) {
  auto expect = [&](const char* what, const std::vector<uint8_t>& got, const std::vector<uint8_t>& want,
                    int slack) {
    for (size_t i = 0; i < want.size(); ++i) {
      if (std::abs(int{got[i]} - int{want[i]}) > slack) {
        failures.Fail(std::string(what) + ": byte " + std::to_string(i) + " is " + std::to_string(got[i]) +
                      ", expected " + std::to_string(want[i]));
      }
    }
  };
  const VkImageSubresourceRange color{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  // sRGB: the linear value encoded with the sRGB transfer function (alpha stays linear).
  expect("R8G8B8A8_SRGB clear", ClearAndRead(ctx, VK_FORMAT_R8G8B8A8_SRGB, VK_IMAGE_ASPECT_COLOR_BIT,
                                             [&](VkCommandBuffer cb, VkImage image) {
    VkClearColorValue value{};
    value.float32[0] = 0.5f; value.float32[1] = 0.25f; value.float32[2] = 1.0f; value.float32[3] = 0.5f;
    vkCmdClearColorImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &color);
  }), {188, 137, 255, 128}, 1);
  // float16: 1.5, -2, 65504 and 0.1 rounded to nearest.
  expect("R16G16B16A16_SFLOAT clear", ClearAndRead(ctx, VK_FORMAT_R16G16B16A16_SFLOAT, VK_IMAGE_ASPECT_COLOR_BIT,
                                                   [&](VkCommandBuffer cb, VkImage image) {
    VkClearColorValue value{};
    value.float32[0] = 1.5f; value.float32[1] = -2.0f; value.float32[2] = 65504.0f; value.float32[3] = 0.1f;
    vkCmdClearColorImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &color);
  }), {0x00, 0x3E, 0x00, 0xC0, 0xFF, 0x7B, 0x66, 0x2E}, 0);
  expect("R32_SINT clear", ClearAndRead(ctx, VK_FORMAT_R32_SINT, VK_IMAGE_ASPECT_COLOR_BIT,
                                        [&](VkCommandBuffer cb, VkImage image) {
    VkClearColorValue value{};
    value.int32[0] = -7;
    vkCmdClearColorImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &color);
  }), {0xF9, 0xFF, 0xFF, 0xFF}, 0);
  // Depth and stencil cleared one aspect at a time; each keeps its own value.
  auto clear_ds = [&](VkCommandBuffer cb, VkImage image) {
    VkClearDepthStencilValue both{0.5f, 0x5A};
    VkImageSubresourceRange depth{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    VkImageSubresourceRange stencil{VK_IMAGE_ASPECT_STENCIL_BIT, 0, 1, 0, 1};
    vkCmdClearDepthStencilImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &both, 1, &depth);
    VkClearDepthStencilValue other{0.0f, 0x5A};
    vkCmdClearDepthStencilImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &other, 1, &stencil);
  };
  if (!graphics) return;
  VkFormatProperties ds;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), VK_FORMAT_D24_UNORM_S8_UINT, &ds);
  if (ds.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_DST_BIT) {
    std::vector<uint8_t> depth = ClearAndRead(ctx, VK_FORMAT_D24_UNORM_S8_UINT, VK_IMAGE_ASPECT_DEPTH_BIT, clear_ds);
    depth[3] = 0;  // X8: undefined
    expect("D24_UNORM_S8_UINT depth clear", depth, {0x00, 0x00, 0x80, 0x00}, 1);
    expect("D24_UNORM_S8_UINT stencil clear",
           ClearAndRead(ctx, VK_FORMAT_D24_UNORM_S8_UINT, VK_IMAGE_ASPECT_STENCIL_BIT, clear_ds), {0x5A}, 0);
  }
  std::vector<uint8_t> d32 = ClearAndRead(ctx, VK_FORMAT_D32_SFLOAT, VK_IMAGE_ASPECT_DEPTH_BIT,
                                          [&](VkCommandBuffer cb, VkImage image) {
    VkClearDepthStencilValue value{0.25f, 0};
    VkImageSubresourceRange depth{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    vkCmdClearDepthStencilImage(cb, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &depth);
  });
  expect("D32_SFLOAT clear", d32, {0x00, 0x00, 0x80, 0x3E}, 0);
}

// A linear image written through the layout vkGetImageSubresourceLayout reports reads back the
// same through a copy.
void LinearLayout(Context& ctx, Failures& failures) {
  const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageFormatProperties limits;
  if (vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device(), format, VK_IMAGE_TYPE_2D,
                                               VK_IMAGE_TILING_LINEAR, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 0,
                                               &limits) != VK_SUCCESS) {
    failures.Fail("linear R8G8B8A8_UNORM images are not supported");
    return;
  }
  const uint32_t w = 9, h = 4;
  Image image = CreateImage(ctx, format, {w, h, 1}, 1, 1, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                            VK_IMAGE_TILING_LINEAR, VK_IMAGE_LAYOUT_PREINITIALIZED);
  VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0};
  VkSubresourceLayout layout;
  vkGetImageSubresourceLayout(ctx.device(), image.image, &sub, &layout);
  if (layout.rowPitch < w * 4) failures.Fail("rowPitch is smaller than a row");
  void* mapped = nullptr;
  SAMPLE_CHECK(vkMapMemory(ctx.device(), image.memory, 0, VK_WHOLE_SIZE, 0, &mapped));
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w * 4; ++x) {
      static_cast<uint8_t*>(mapped)[layout.offset + y * layout.rowPitch + x] = static_cast<uint8_t>(y * 40 + x);
    }
  }
  vkUnmapMemory(ctx.device(), image.memory);
  HostBuffer download = ctx.CreateHostBuffer(w * h * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  ctx.SubmitAndWait([&](VkCommandBuffer cb) {
    Barrier(cb, image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PREINITIALIZED, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy down{};
    down.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    down.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, download.buffer, 1, &down);
    ToHost(cb);
  });
  ctx.InvalidateFromDevice(download);
  const auto* got = static_cast<const uint8_t*>(download.mapped);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w * 4; ++x) {
      if (got[y * w * 4 + x] != static_cast<uint8_t>(y * 40 + x)) {
        failures.Fail("linear image byte " + std::to_string(x) + " of row " + std::to_string(y) + " differs");
        y = h;
        break;
      }
    }
  }
  Destroy(ctx, image);
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "image_transfers", [](Context& ctx, const samples::Options&) {
    Failures failures;
    int tested = 0;
    const bool graphics = HasGraphicsQueue(ctx);
    for (int f = VK_FORMAT_R4G4_UNORM_PACK8; f <= VK_FORMAT_ASTC_12x12_SRGB_BLOCK; ++f) {
      if (RoundTrip(ctx, static_cast<VkFormat>(f), graphics, failures)) ++tested;
    }
    std::printf("image_transfers: %d formats round-tripped through upload, copy and download\n", tested);
    if (tested == 0) failures.Fail("no format supports transfers");
    if (graphics) {
      Blits(ctx, failures);
    } else {
      std::printf("image_transfers: no graphics queue: blits, depth/stencil copies and clears not run\n");
    }
    Clears(ctx, failures, graphics);
    LinearLayout(ctx, failures);
    samples::Outcome outcome;
    outcome.correct = failures.count == 0;
    std::printf("image_transfers: %s (%d failures)\n", outcome.correct ? "correct" : "WRONG", failures.count);
    return outcome;
  });
}
