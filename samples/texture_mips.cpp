// texture_mips: a texture with a full mip chain is uploaded through a staging buffer (one copy
// region per level), sampled with trilinear filtering (linear within and between levels) in a
// compute shader at a level of detail that varies across the output (shaders/texture_mips.comp),
// written into a storage image, downloaded and checked against a CPU reference written here
// from the spec's formulas ("Texel Filtering", "Image Level(s) Selection"). --size is the
// texture's side (a power of two: every level halves it down to 1x1).
//
// Tolerance: 0.02 per channel. The texels are hashed noise, so a wrong level, weight or
// address mode is off by far more; a driver may quantize its filter weights and level fraction
// to 8 bits (subTexelPrecisionBits / mipmapPrecisionBits, at least 4 by the spec), which over
// three interpolations of values in [0, 1] stays under 3/256.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kResultWidth = 37;   // not a multiple of the 8x8 workgroup
constexpr uint32_t kResultHeight = 29;
constexpr float kTolerance = 0.02f;

struct PushConstants {  // layout(push_constant) in texture_mips.comp
  uint32_t width, height;
  float lod_scale, lod_bias;
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

uint32_t AnyMemoryType(VkPhysicalDevice physical, uint32_t allowed) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(physical, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) return i;
  }
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if (allowed & (1u << i)) return i;
  }
  throw samples::SampleError("no memory type for an image");
}

Image CreateImage(VkDevice device, VkPhysicalDevice physical, VkFormat format, uint32_t width,
                  uint32_t height, uint32_t levels, VkImageUsageFlags usage) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = levels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  Image image;
  SAMPLE_CHECK(vkCreateImage(device, &info, nullptr, &image.image));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, image.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = AnyMemoryType(physical, req.memoryTypeBits);
  SAMPLE_CHECK(vkAllocateMemory(device, &alloc, nullptr, &image.memory));
  SAMPLE_CHECK(vkBindImageMemory(device, image.image, image.memory, 0));
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  SAMPLE_CHECK(vkCreateImageView(device, &view, nullptr, &image.view));
  return image;
}

void DestroyImage(VkDevice device, const Image& image) {
  vkDestroyImageView(device, image.view, nullptr);
  vkDestroyImage(device, image.image, nullptr);
  vkFreeMemory(device, image.memory, nullptr);
}

void Transition(VkCommandBuffer commands, VkImage image, uint32_t levels, VkImageLayout from,
                VkImageLayout to, VkAccessFlags src_access, VkAccessFlags dst_access,
                VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src_access;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  vkCmdPipelineBarrier(commands, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

// The texture: level l is (side >> l)^2 texels of hashed noise, RGBA8.
struct Texture {
  uint32_t side, levels;
  std::vector<std::vector<uint8_t>> texels;  // per level, row-major RGBA

  explicit Texture(uint32_t s) : side(s), levels(0) {
    for (uint32_t w = side; w >= 1; w /= 2) {
      std::vector<uint8_t> level(size_t{w} * w * 4);
      for (uint32_t i = 0; i < level.size(); ++i) {
        level[i] = static_cast<uint8_t>(samples::Hash32(i * 2654435761u + levels * 40503u + 17u) & 0xffu);
      }
      texels.push_back(std::move(level));
      ++levels;
    }
  }
  uint32_t Size(uint32_t level) const { return side >> level; }
  // Texel (i, j) of `level`, channel c, clamped to the edge, as UNORM: byte / 255.
  double At(uint32_t level, int64_t i, int64_t j, uint32_t c) const {
    const int64_t n = Size(level);
    i = i < 0 ? 0 : (i >= n ? n - 1 : i);
    j = j < 0 ? 0 : (j >= n ? n - 1 : j);
    return texels[level][static_cast<size_t>((j * n + i) * 4 + c)] / 255.0;
  }
  // Bilinear at normalized (u, v) in `level` (spec: i0 = floor(u * size - 0.5), weights the
  // fractions).
  double Bilinear(uint32_t level, double u, double v, uint32_t c) const {
    const double x = u * Size(level) - 0.5, y = v * Size(level) - 0.5;
    const double fx = x - std::floor(x), fy = y - std::floor(y);
    const auto i = static_cast<int64_t>(std::floor(x)), j = static_cast<int64_t>(std::floor(y));
    const double top = At(level, i, j, c) * (1 - fx) + At(level, i + 1, j, c) * fx;
    const double bottom = At(level, i, j + 1, c) * (1 - fx) + At(level, i + 1, j + 1, c) * fx;
    return top * (1 - fy) + bottom * fy;
  }
  // Trilinear at LOD `lambda`: clamped to [0, levels - 1], blended between floor and floor + 1.
  double Trilinear(double u, double v, double lambda, uint32_t c) const {
    const double q = levels - 1;
    const double d = lambda < 0 ? 0 : (lambda > q ? q : lambda);
    const auto lo = static_cast<uint32_t>(std::floor(d));
    const uint32_t hi = lo + 1 > levels - 1 ? levels - 1 : lo + 1;
    const double f = d - std::floor(d);
    return Bilinear(lo, u, v, c) * (1 - f) + Bilinear(hi, u, v, c) * f;
  }
};

samples::Outcome RunTextureMips(samples::Context& context, const samples::Options& options) {
  const uint32_t side = samples::SizeOr(options, 64);
  if (side == 0 || (side & (side - 1)) != 0) throw samples::SampleError("--size must be a power of two");
  const Texture texture(side);
  VkDevice device = context.device();
  VkPhysicalDevice physical = context.physical_device();

  const std::vector<uint32_t> spirv = samples::ReadSpirv(options.shader_dir + "/texture_mips.comp.spv");
  const std::vector<VkDescriptorType> bindings{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                               VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
  const samples::ComputePipeline pipeline = context.CreateComputePipeline(spirv, bindings, sizeof(PushConstants));

  // The staging buffer holds every level, one after the other.
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize staging_bytes = 0;
  for (uint32_t l = 0; l < texture.levels; ++l) {
    VkBufferImageCopy region{};
    region.bufferOffset = staging_bytes;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
    region.imageExtent = {texture.Size(l), texture.Size(l), 1};
    regions.push_back(region);
    staging_bytes += texture.texels[l].size();
  }
  const samples::HostBuffer staging = context.CreateHostBuffer(staging_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  for (uint32_t l = 0; l < texture.levels; ++l) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + regions[l].bufferOffset, texture.texels[l].data(),
                texture.texels[l].size());
  }
  context.FlushToDevice(staging);
  const samples::HostBuffer readback = context.CreateHostBuffer(
      VkDeviceSize{kResultWidth} * kResultHeight * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  const Image tex = CreateImage(device, physical, VK_FORMAT_R8G8B8A8_UNORM, side, side, texture.levels,
                                VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  const Image result = CreateImage(device, physical, VK_FORMAT_R32G32B32A32_SFLOAT, kResultWidth, kResultHeight,
                                   1, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.magFilter = sampler_info.minFilter = VK_FILTER_LINEAR;
  sampler_info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.maxLod = VK_LOD_CLAMP_NONE;
  VkSampler sampler = VK_NULL_HANDLE;
  SAMPLE_CHECK(vkCreateSampler(device, &sampler_info, nullptr, &sampler));

  const VkDescriptorImageInfo texture_info{sampler, tex.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorImageInfo result_info{VK_NULL_HANDLE, result.view, VK_IMAGE_LAYOUT_GENERAL};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  for (uint32_t i = 0; i < 2; ++i) {
    writes[i].dstSet = pipeline.set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = bindings[i];
    writes[i].pImageInfo = i == 0 ? &texture_info : &result_info;
  }
  vkUpdateDescriptorSets(device, 2, writes, 0, nullptr);

  // LOD from -0.5 (magnified) at the left edge to past the last level at the right.
  const PushConstants push{kResultWidth, kResultHeight, (texture.levels + 0.5f) / kResultWidth, -0.5f};
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    Transition(commands, tex.image, texture.levels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               0, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    vkCmdCopyBufferToImage(commands, staging.buffer, tex.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(regions.size()), regions.data());
    Transition(commands, tex.image, texture.levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
               VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    Transition(commands, result.image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0,
               VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    samples::CmdDispatch(commands, pipeline, &push, (kResultWidth + 7) / 8, (kResultHeight + 7) / 8);
    Transition(commands, result.image, 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
               VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy download{};
    download.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    download.imageExtent = {kResultWidth, kResultHeight, 1};
    vkCmdCopyImageToBuffer(commands, result.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &download);
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
  });
  context.InvalidateFromDevice(readback);

  const auto* got = static_cast<const float*>(readback.mapped);
  samples::MismatchReport report("texels");
  double worst = 0;
  for (uint32_t y = 0; y < kResultHeight; ++y) {
    for (uint32_t x = 0; x < kResultWidth; ++x) {
      // The shader's coordinates and LOD, in float as it computes them.
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(kResultWidth) * 1.25f - 0.125f;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(kResultHeight) * 1.25f - 0.125f;
      const float lod = static_cast<float>(x) * push.lod_scale + push.lod_bias;
      for (uint32_t c = 0; c < 4; ++c) {
        const double expected = texture.Trilinear(u, v, lod, c);
        const float value = got[(y * kResultWidth + x) * 4 + c];
        const double error = std::fabs(value - expected);
        worst = error > worst ? error : worst;
        if (!(error <= kTolerance)) {
          char detail[160];
          std::snprintf(detail, sizeof(detail), "(%u, %u) channel %u at LOD %.3f: got %.5f, expected %.5f", x, y, c,
                        static_cast<double>(lod), static_cast<double>(value), expected);
          report.Fail((y * kResultWidth + x) * 4 + c, detail);
        }
      }
    }
  }
  std::printf("computed: %ux%u texels sampled trilinearly from a %ux%u RGBA8 texture of %u levels, LOD %.2f..%.2f\n",
              kResultWidth, kResultHeight, side, side, texture.levels, static_cast<double>(push.lod_bias),
              static_cast<double>(push.lod_bias + push.lod_scale * (kResultWidth - 1)));
  std::printf("  largest difference from the CPU reference: %.5f (tolerance %.3f)\n", worst,
              static_cast<double>(kTolerance));
  outcome.correct = report.Summarize(uint64_t{kResultWidth} * kResultHeight * 4);
  vkDestroySampler(device, sampler, nullptr);
  DestroyImage(device, tex);
  DestroyImage(device, result);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "texture_mips", RunTextureMips);
}
