// Depth-compare sampling through the loader (shaders/image_depth_compare.comp): a two-level 8x8
// depth image (D32_SFLOAT and D16_UNORM) filled with vkCmdCopyBufferToImage, read through sixteen
// samplers with compareEnable (every VkCompareOp, nearest and linear filtering), by explicit-LOD,
// projective and gather instructions. The reference is the spec's "Depth Compare Operation":
// each texel of the footprint is compared with Dref (clamped to [0, 1] for the UNORM format; the
// texel on the right of the operator, "Dref op D"), then the 0/1 results are filtered with the
// bilinear weights (percentage-closer filtering), with clamp-to-edge addressing; projective
// sampling divides s, t and Dref by q first; gathers return the four compares in the spec's
// order (i0 j1, i1 j1, i1 j0, i0 j0).
//
// Tolerances: vksim filters in double (1e-6); another driver checked with VKSIM_TEST_DRIVER
// (lavapipe) has 8-bit filtering weights, so 4/255 there. A driver without linear filtering of
// the depth format (lavapipe) is checked with nearest samplers only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "image_fixture.h"

namespace vksim::test {
namespace {

constexpr uint32_t kSize = 8, kSamplers = 16, kPoints = 64;
constexpr std::array<double, 5> kDepths{0.0, 0.25, 0.5, 0.75, 1.0};

bool OnVksim() {
  const char* other = std::getenv("VKSIM_TEST_DRIVER");
  return other == nullptr || *other == '\0';
}

double StoredDepth(uint32_t level, int i, int j) { return kDepths[(i * 3 + j * 5 + level * 2) % 5]; }

bool SpecCompare(VkCompareOp op, double dref, double d) {
  switch (op) {
    case VK_COMPARE_OP_NEVER: return false;
    case VK_COMPARE_OP_LESS: return dref < d;
    case VK_COMPARE_OP_EQUAL: return dref == d;
    case VK_COMPARE_OP_LESS_OR_EQUAL: return dref <= d;
    case VK_COMPARE_OP_GREATER: return dref > d;
    case VK_COMPARE_OP_NOT_EQUAL: return dref != d;
    case VK_COMPARE_OP_GREATER_OR_EQUAL: return dref >= d;
    case VK_COMPARE_OP_ALWAYS: return true;
    default: ADD_FAILURE() << op; return false;
  }
}

struct DepthFormat {
  VkFormat format;
  const char* name;
  bool unorm;
};

class ImageDepthCompareTest : public ImageFixture, public ::testing::WithParamInterface<DepthFormat> {};

TEST_P(ImageDepthCompareTest, EveryCompareOpFiltersTheComparedTexels) {
  const DepthFormat& depth = GetParam();
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(physical_, depth.format, &props);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  ASSERT_EQ(props.optimalTilingFeatures & needed, needed) << depth.name;
  // Linear filtering of depth is optional (lavapipe has none); vksim offers it.
  const bool linear_filtering = props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if (OnVksim()) {
    ASSERT_TRUE(linear_filtering) << depth.name;
  }

  const VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSamplers, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 3;
  set_info.pBindings = bindings;
  const Pipeline pipeline = MakePipeline("image_depth_compare.comp.spv", set_info);

  const TestImage image = MakeImage(depth.format, kSize, kSize, 2, VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  std::array<VkSampler, kSamplers> samplers{};
  for (uint32_t s = 0; s < kSamplers; ++s) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = s % 2 && linear_filtering ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.compareEnable = VK_TRUE;
    info.compareOp = static_cast<VkCompareOp>(s / 2);
    info.maxLod = VK_LOD_CLAMP_NONE;
    samplers[s] = MakeSampler(info);
  }

  // Staging: level 0 at 0, level 1 at 512, in the buffer layout of the depth aspect.
  const Buffer staging = MakeBuffer(1024);
  auto* bytes = static_cast<uint8_t*>(staging.mapped);
  const uint32_t texel_bytes = depth.unorm ? 2 : 4;
  for (uint32_t l = 0; l < 2; ++l) {
    const uint32_t n = kSize >> l;
    for (uint32_t j = 0; j < n; ++j) {
      for (uint32_t i = 0; i < n; ++i) {
        uint8_t* at = bytes + l * 512 + (j * n + i) * texel_bytes;
        const double d = StoredDepth(l, static_cast<int>(i), static_cast<int>(j));
        if (depth.unorm) {
          const auto unorm = static_cast<uint16_t>(std::lround(d * 65535));
          std::memcpy(at, &unorm, 2);
        } else {
          const auto f = static_cast<float>(d);
          std::memcpy(at, &f, 4);
        }
      }
    }
  }
  // Points: texel (p % 8, p / 8) plus fractions that put footprints on every side; references
  // equal to stored depths (EQUAL holds exactly for D32, at 0 and 1 for D16) and, for the UNORM
  // format, outside [0, 1] (clamped).
  const Buffer points = MakeBuffer(kPoints * 16);
  auto* at = static_cast<std::array<float, 4>*>(points.mapped);
  // For D16 the references stay clear of the stored 16-bit values in between (an implementation
  // may compare at the format's precision), except 0 and 1, which are exact.
  const std::array<float, 11> d32_drefs{0.0f, 0.1f, 0.25f, 0.4f, 0.5f, 0.6f, 0.75f, 0.9f, 1.0f, 0.3f, 0.7f};
  const std::array<float, 11> d16_drefs{0.0f, 0.1f, 0.26f, 0.4f, 0.49f, 0.6f, 0.76f, 0.9f, 1.0f, -0.2f, 1.3f};
  const std::array<float, 11>& drefs = depth.unorm ? d16_drefs : d32_drefs;
  for (uint32_t p = 0; p < kPoints; ++p) {
    at[p] = {(static_cast<float>(p % 8) + 0.3f + 0.1f * static_cast<float>(p % 4)) / kSize,
             (static_cast<float>(p / 8) + 0.2f + 0.15f * static_cast<float>(p % 3)) / kSize, drefs[p % 11], 0.0f};
  }
  const Buffer results = MakeBuffer(kSamplers * kPoints * 2 * 16);
  std::memset(results.mapped, 0xff, results.size);

  const VkDescriptorSet set = AllocateImageSet(pipeline.set_layout);
  std::array<VkDescriptorImageInfo, kSamplers> image_infos{};
  for (uint32_t s = 0; s < kSamplers; ++s) {
    image_infos[s] = {samplers[s], image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  }
  const VkDescriptorBufferInfo buffer_infos[] = {{points.buffer, 0, VK_WHOLE_SIZE}, {results.buffer, 0, VK_WHOLE_SIZE}};
  std::vector<VkWriteDescriptorSet> writes(3, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t b = 0; b < 3; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = b == 0 ? kSamplers : 1;
    writes[b].descriptorType = bindings[b].descriptorType;
    if (b == 0) writes[b].pImageInfo = image_infos.data();
    else writes[b].pBufferInfo = &buffer_infos[b - 1];
  }
  vkUpdateDescriptorSets(device_, 3, writes.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  Barrier(cb, image.image, 2, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
          VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_IMAGE_ASPECT_DEPTH_BIT);
  for (uint32_t l = 0; l < 2; ++l) {
    VkBufferImageCopy region{};
    region.bufferOffset = l * 512;
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, l, 0, 1};
    region.imageExtent = {kSize >> l, kSize >> l, 1};
    vkCmdCopyBufferToImage(cb, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  }
  Barrier(cb, image.image, 2, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
          VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  DispatchOnceAndWait(cb, pipeline, set);

  const auto decoded = [&](uint32_t level, int i, int j) {
    const int n = static_cast<int>(kSize >> level);
    const double d = StoredDepth(level, std::clamp(i, 0, n - 1), std::clamp(j, 0, n - 1));
    return depth.unorm ? std::lround(d * 65535) / 65535.0 : static_cast<double>(static_cast<float>(d));
  };
  const auto* out = static_cast<const std::array<float, 4>*>(results.mapped);
  const double tolerance = OnVksim() ? 1e-6 : 4.0 / 255;
  uint32_t ones = 0, zeros = 0, fractions = 0;
  for (uint32_t s = 0; s < kSamplers; ++s) {
    const auto op = static_cast<VkCompareOp>(s / 2);
    const bool linear = s % 2 == 1 && linear_filtering;
    for (uint32_t p = 0; p < kPoints; ++p) {
      const double dref = depth.unorm ? std::clamp<double>(at[p][2], 0.0, 1.0) : at[p][2];
      const auto compared = [&](uint32_t level, int i, int j) {
        return SpecCompare(op, dref, decoded(level, i, j)) ? 1.0 : 0.0;
      };
      const auto sample = [&](uint32_t level) {
        const double n = kSize >> level;
        const double u = at[p][0] * n, v = at[p][1] * n;
        if (!linear) return compared(level, static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)));
        const double a = u - 0.5, b = v - 0.5;
        const int i0 = static_cast<int>(std::floor(a)), j0 = static_cast<int>(std::floor(b));
        const double wa = a - i0, wb = b - j0;
        return (1 - wa) * (1 - wb) * compared(level, i0, j0) + wa * (1 - wb) * compared(level, i0 + 1, j0) +
               (1 - wa) * wb * compared(level, i0, j0 + 1) + wa * wb * compared(level, i0 + 1, j0 + 1);
      };
      const std::array<float, 4>& got = out[(s * kPoints + p) * 2];
      const std::array<float, 4>& gathered = out[(s * kPoints + p) * 2 + 1];
      const std::string where = std::string(depth.name) + " op " + std::to_string(op) + (linear ? " linear" : " nearest") +
                                " point " + std::to_string(p) + " dref " + std::to_string(at[p][2]);
      const double level0 = sample(0);
      EXPECT_NEAR(got[0], level0, tolerance) << where << " lod 0";
      EXPECT_NEAR(got[1], sample(1), tolerance) << where << " lod 1";
      EXPECT_NEAR(got[2], level0, tolerance) << where << " projective";
      ones += level0 == 1.0, zeros += level0 == 0.0, fractions += level0 != 0.0 && level0 != 1.0;
      const int i0 = static_cast<int>(std::floor(at[p][0] * kSize - 0.5));
      const int j0 = static_cast<int>(std::floor(at[p][1] * kSize - 0.5));
      const std::array<double, 4> footprint{compared(0, i0, j0 + 1), compared(0, i0 + 1, j0 + 1),
                                            compared(0, i0 + 1, j0), compared(0, i0, j0)};
      for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(gathered[c], footprint[c]) << where << " gather " << c;
    }
  }
  // The points reach both outcomes and, with linear filtering, mixes of them.
  EXPECT_GT(ones, 100u);
  EXPECT_GT(zeros, 100u);
  if (linear_filtering) {
    EXPECT_GT(fractions, 50u);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ImageDepthCompareTest,
                         ::testing::Values(DepthFormat{VK_FORMAT_D32_SFLOAT, "D32_SFLOAT", false},
                                           DepthFormat{VK_FORMAT_D16_UNORM, "D16_UNORM", true}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace vksim::test
