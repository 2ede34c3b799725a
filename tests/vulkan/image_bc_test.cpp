// BC1-BC7 textures through the loader (shaders/image_bc.comp): random blocks uploaded with
// vkCmdCopyBufferToImage into an 8x8 image of each format, every texel fetched, sampled nearest
// and sampled linearly, each against the specification's tables (tests/support/bc_reference.h,
// tests/support/bptc_reference.h) and, for linear filtering, the spec's bilinear weights with
// clamp-to-edge. The formats must advertise what the test uses (SAMPLED_IMAGE,
// SAMPLED_IMAGE_FILTER_LINEAR, TRANSFER_DST), and textureCompressionBC must be on. BC6H and BC7
// also decode a 128x64 image of 512 blocks, every mode with every partition
// (shaders/image_bptc.comp): on lavapipe (VKSIM_TEST_DRIVER) that checks the reference's
// transcription of the spec's tables against Mesa's decoder (it agrees to 1e-6 on every texel).
//
// Tolerances: vksim decodes in double (float rounding only, 1e-6; BC6H relative to the value's
// size). Another driver checked with VKSIM_TEST_DRIVER (lavapipe) decodes to 8 bits with its own
// rounding and filters with 8-bit weights, so 5/255 there (BC6H: of the largest texel mixed).
#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "image_fixture.h"
#include "tests/support/bc_reference.h"

namespace vksim::test {
namespace {

struct BcFormat {
  VkFormat format;
  const char* name;
  bc::Layout layout;
};

const BcFormat kBcFormats[] = {
    {VK_FORMAT_BC1_RGB_UNORM_BLOCK, "BC1_RGB_UNORM", {bc::Kind::kBc1Rgb, false, false}},
    {VK_FORMAT_BC1_RGB_SRGB_BLOCK, "BC1_RGB_SRGB", {bc::Kind::kBc1Rgb, false, true}},
    {VK_FORMAT_BC1_RGBA_UNORM_BLOCK, "BC1_RGBA_UNORM", {bc::Kind::kBc1Rgba, false, false}},
    {VK_FORMAT_BC1_RGBA_SRGB_BLOCK, "BC1_RGBA_SRGB", {bc::Kind::kBc1Rgba, false, true}},
    {VK_FORMAT_BC2_UNORM_BLOCK, "BC2_UNORM", {bc::Kind::kBc2, false, false}},
    {VK_FORMAT_BC2_SRGB_BLOCK, "BC2_SRGB", {bc::Kind::kBc2, false, true}},
    {VK_FORMAT_BC3_UNORM_BLOCK, "BC3_UNORM", {bc::Kind::kBc3, false, false}},
    {VK_FORMAT_BC3_SRGB_BLOCK, "BC3_SRGB", {bc::Kind::kBc3, false, true}},
    {VK_FORMAT_BC4_UNORM_BLOCK, "BC4_UNORM", {bc::Kind::kBc4, false, false}},
    {VK_FORMAT_BC4_SNORM_BLOCK, "BC4_SNORM", {bc::Kind::kBc4, true, false}},
    {VK_FORMAT_BC5_UNORM_BLOCK, "BC5_UNORM", {bc::Kind::kBc5, false, false}},
    {VK_FORMAT_BC5_SNORM_BLOCK, "BC5_SNORM", {bc::Kind::kBc5, true, false}},
    {VK_FORMAT_BC6H_UFLOAT_BLOCK, "BC6H_UFLOAT", {bc::Kind::kBc6h, false, false}},
    {VK_FORMAT_BC6H_SFLOAT_BLOCK, "BC6H_SFLOAT", {bc::Kind::kBc6h, true, false}},
    {VK_FORMAT_BC7_UNORM_BLOCK, "BC7_UNORM", {bc::Kind::kBc7, false, false}},
    {VK_FORMAT_BC7_SRGB_BLOCK, "BC7_SRGB", {bc::Kind::kBc7, false, true}},
};

bool IsBptc(const BcFormat& bc) { return bc.layout.kind == bc::Kind::kBc6h || bc.layout.kind == bc::Kind::kBc7; }

// The largest magnitude among `values`' RGB, at least 1: BC6H's tolerances scale with it.
double Scale(std::initializer_list<bc::Rgba> values) {
  double scale = 1;
  for (const bc::Rgba& v : values) {
    for (unsigned c = 0; c < 3; ++c) scale = std::max(scale, std::fabs(v[c]));
  }
  return scale;
}

bool OnVksim() {
  const char* other = std::getenv("VKSIM_TEST_DRIVER");
  return other == nullptr || *other == '\0';
}

class ImageBcTest : public ImageFixture, public ::testing::WithParamInterface<BcFormat> {};

struct Results {
  std::array<float, 4> fetched[64], nearest[64], linear[64];
};

TEST_P(ImageBcTest, FetchNearestAndLinearMatchTheSpecTables) {
  const BcFormat& bc = GetParam();
  VkPhysicalDeviceFeatures features;
  vkGetPhysicalDeviceFeatures(physical_, &features);
  EXPECT_TRUE(features.textureCompressionBC);
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(physical_, bc.format, &props);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                      VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  ASSERT_EQ(props.optimalTilingFeatures & needed, needed) << bc.name;

  const Pipeline pipeline = MakePipeline("image_bc.comp.spv", {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                              VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                              VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  const TestImage image = MakeImage(bc.format, 8, 8, 1, VK_IMAGE_USAGE_SAMPLED_BIT);
  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  const VkSampler nearest = MakeSampler(sampler_info);
  sampler_info.magFilter = sampler_info.minFilter = VK_FILTER_LINEAR;
  const VkSampler linear = MakeSampler(sampler_info);

  // Four blocks, row by row; every fourth block of BC1 has equal endpoints (three-color mode).
  const unsigned block_bytes = bc::BlockBytes(bc.layout.kind);
  const Buffer staging = MakeBuffer(4 * 16);
  auto* blocks = static_cast<uint8_t*>(staging.mapped);
  std::mt19937 random(static_cast<uint32_t>(bc.format));
  for (unsigned k = 0; k < 4 * block_bytes; ++k) blocks[k] = static_cast<uint8_t>(random());
  if (!IsBptc(bc)) blocks[2] = blocks[0], blocks[3] = blocks[1];
  // BPTC blocks of four different modes, with partitions where the mode has them.
  for (int k = 0; k < 4 && bc.layout.kind == bc::Kind::kBc7; ++k) bptc::SetBc7Mode(blocks + 16 * k, 2 * k + 1, 5 * k + 3);
  for (int k = 0; k < 4 && bc.layout.kind == bc::Kind::kBc6h; ++k) bptc::SetBc6hMode(blocks + 16 * k, 3 * k + 1, 7 * k + 2);
  const Buffer results = MakeBuffer(sizeof(Results));
  std::memset(results.mapped, 0xff, results.size);

  const VkDescriptorSet set = AllocateImageSet(pipeline.set_layout);
  const VkDescriptorImageInfo image_infos[] = {{nearest, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                               {linear, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
  const VkDescriptorBufferInfo results_info{results.buffer, 0, VK_WHOLE_SIZE};
  std::vector<VkWriteDescriptorSet> writes(3, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t b = 0; b < 3; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = b < 2 ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    if (b < 2) writes[b].pImageInfo = &image_infos[b];
    else writes[b].pBufferInfo = &results_info;
  }
  vkUpdateDescriptorSets(device_, 3, writes.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  UploadLevel0(cb, staging, 0, image);
  DispatchOnceAndWait(cb, pipeline, set);

  // Texel (x, y) of the image by the spec: block (x / 4, y / 4), texel 4 (y % 4) + x % 4.
  const auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, 7), y = std::clamp(y, 0, 7);  // CLAMP_TO_EDGE
    const uint8_t* block = blocks + ((y / 4) * 2 + x / 4) * block_bytes;
    return bc::SpecTexel(bc.layout, block, static_cast<unsigned>(4 * (y % 4) + x % 4));
  };
  const auto& out = *static_cast<const Results*>(results.mapped);
  const double base_tolerance = OnVksim() ? 1e-6 : 5.0 / 255;
  for (int i = 0; i < 64; ++i) {
    const int x = i % 8, y = i / 8;
    const bc::Rgba want = texel(x, y);
    const double tolerance =
        base_tolerance * (bc.layout.kind != bc::Kind::kBc6h
                              ? 1.0
                              : Scale({texel(x - 1, y), texel(x, y), texel(x - 1, y + 1), texel(x, y + 1)}));
    // Linear at (x + 0.25, y + 0.875): footprint (x - 1, y), (x, y + 1), weights 0.75 and 0.375.
    bc::Rgba filtered{};
    for (unsigned c = 0; c < 4; ++c) {
      const double top = texel(x - 1, y)[c] * 0.25 + texel(x, y)[c] * 0.75;
      const double bottom = texel(x - 1, y + 1)[c] * 0.25 + texel(x, y + 1)[c] * 0.75;
      filtered[c] = top * 0.625 + bottom * 0.375;
    }
    for (unsigned c = 0; c < 4; ++c) {
      EXPECT_NEAR(out.fetched[i][c], want[c], tolerance) << bc.name << " fetch (" << x << ", " << y << ") c" << c;
      EXPECT_NEAR(out.nearest[i][c], want[c], tolerance) << bc.name << " nearest (" << x << ", " << y << ") c" << c;
      EXPECT_NEAR(out.linear[i][c], filtered[c], tolerance) << bc.name << " linear (" << x << ", " << y << ") c" << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ImageBcTest, ::testing::ValuesIn(kBcFormats),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

class ImageBptcTest : public ImageFixture, public ::testing::WithParamInterface<BcFormat> {};

TEST_P(ImageBptcTest, EveryModeAndPartitionFetchesAsTheReference) {
  const BcFormat& bc = GetParam();
  constexpr uint32_t kWidth = 128, kHeight = 64, kBlocks = kWidth / 4 * kHeight / 4;
  const Pipeline pipeline =
      MakePipeline("image_bptc.comp.spv", {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  const TestImage image = MakeImage(bc.format, kWidth, kHeight, 1, VK_IMAGE_USAGE_SAMPLED_BIT);
  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  const VkSampler sampler = MakeSampler(sampler_info);
  // Block b: BC7 mode b % 8 with partition b / 8 (64 blocks a mode: every partition); BC6H mode
  // b % 14 with partition b / 14 (36 blocks a mode: every partition of the two-subset ones).
  const Buffer staging = MakeBuffer(kBlocks * 16);
  auto* blocks = static_cast<uint8_t*>(staging.mapped);
  std::mt19937 random(static_cast<uint32_t>(bc.format) * 7u);
  for (uint32_t k = 0; k < kBlocks * 16; ++k) blocks[k] = static_cast<uint8_t>(random());
  for (int b = 0; b < static_cast<int>(kBlocks); ++b) {
    if (bc.layout.kind == bc::Kind::kBc7) bptc::SetBc7Mode(blocks + 16 * b, b % 8, b / 8);
    else bptc::SetBc6hMode(blocks + 16 * b, b % 14, b / 14);
  }
  const Buffer results = MakeBuffer(kWidth * kHeight * 16);
  std::memset(results.mapped, 0xff, results.size);

  const VkDescriptorSet set = AllocateImageSet(pipeline.set_layout);
  const VkDescriptorImageInfo image_info{sampler, image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorBufferInfo results_info{results.buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  for (uint32_t b = 0; b < 2; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
  }
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &image_info;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[1].pBufferInfo = &results_info;
  vkUpdateDescriptorSets(device_, 2, writes, 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  UploadLevel0(cb, staging, 0, image);
  DispatchOnceAndWait(cb, pipeline, set);

  const auto* out = static_cast<const std::array<float, 4>*>(results.mapped);
  // Fetches are exact integer arithmetic by the spec (then a float conversion): lavapipe agrees
  // to 1e-6 too (BC6H: relative), so a misplaced partition, anchor or field cannot hide here.
  const double base_tolerance = 1e-6;
  int failures = 0;
  for (uint32_t i = 0; i < kWidth * kHeight && failures < 20; ++i) {
    const uint32_t x = i % kWidth, y = i / kWidth, block = (y / 4) * (kWidth / 4) + x / 4;
    const bc::Rgba want = bc::SpecTexel(bc.layout, blocks + 16 * block, 4 * (y % 4) + x % 4);
    const double tolerance = base_tolerance * (bc.layout.kind == bc::Kind::kBc6h ? Scale({want}) : 1.0);
    for (unsigned c = 0; c < 4; ++c) {
      if (std::fabs(out[i][c] - want[c]) > tolerance) {
        ++failures;
        ADD_FAILURE() << bc.name << " texel (" << x << ", " << y << ") channel " << c << ": " << out[i][c]
                      << ", the reference says " << want[c] << "; block " << block << " of mode "
                      << (bc.layout.kind == bc::Kind::kBc7 ? block % 8 : bptc::kBc6hModeTexts[block % 14].mode);
        break;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ImageBptcTest, ::testing::ValuesIn(std::begin(kBcFormats) + 12, std::end(kBcFormats)),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace vksim::test
