// Storage formats through the loader (shaders/storage_roundtrip_*.comp): for every format the
// spec requires for storage images and storage texel buffers, and every one of
// shaderStorageImageExtendedFormats (8-, 16-, 32-, 64- and 128-bit texels, packed ones too),
// texels uploaded to a 4x4 storage image and a 16-element storage texel buffer are read and
// written back by a shader without a declared format, and the bytes downloaded must equal the
// bytes uploaded: the format's decode and encode are each other's inverse on every value the
// test writes. The values are random within what round-trips by the spec's conversions: SNORM
// never holds its most negative code (it decodes to -1, which encodes to the next code), floats
// are neither NaN nor (32-bit) denormal (a driver may flush those). Runs on vksim, under the
// validation layer, and on other drivers (VKSIM_TEST_DRIVER) that read storage images without a
// format (Debian 12's lavapipe does not: skipped there).
#include <array>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "image_fixture.h"

namespace vksim::test {
namespace {

enum class Numeric { kUnorm, kSnorm, kUint, kSint, kSfloat, kUfloat };
enum class TexelClass { kFloat, kUint, kSint };

struct Channel {
  uint8_t offset, bits;  // within the texel's little-endian bit string
  Numeric numeric;
};

struct StorageFormat {
  VkFormat format;
  const char* name;
  TexelClass texel_class;
  uint32_t texel_bytes;
  std::vector<Channel> channels;
};

// n channels of `bits` bits each, from bit 0 up.
std::vector<Channel> Channels(uint32_t n, uint8_t bits, Numeric numeric) {
  std::vector<Channel> c;
  for (uint32_t i = 0; i < n; ++i) c.push_back({static_cast<uint8_t>(i * bits), bits, numeric});
  return c;
}

std::vector<StorageFormat> Formats() {
  using N = Numeric;
  using T = TexelClass;
  std::vector<StorageFormat> f;
  auto add = [&](VkFormat format, const char* name, T t, uint32_t n, uint8_t bits, N numeric) {
    f.push_back({format, name, t, n * bits / 8, Channels(n, bits, numeric)});
  };
  add(VK_FORMAT_R8G8B8A8_UNORM, "R8G8B8A8_UNORM", T::kFloat, 4, 8, N::kUnorm);
  add(VK_FORMAT_R8G8B8A8_SNORM, "R8G8B8A8_SNORM", T::kFloat, 4, 8, N::kSnorm);
  add(VK_FORMAT_R8G8B8A8_UINT, "R8G8B8A8_UINT", T::kUint, 4, 8, N::kUint);
  add(VK_FORMAT_R8G8B8A8_SINT, "R8G8B8A8_SINT", T::kSint, 4, 8, N::kSint);
  add(VK_FORMAT_R8G8_UNORM, "R8G8_UNORM", T::kFloat, 2, 8, N::kUnorm);
  add(VK_FORMAT_R8G8_SNORM, "R8G8_SNORM", T::kFloat, 2, 8, N::kSnorm);
  add(VK_FORMAT_R8G8_UINT, "R8G8_UINT", T::kUint, 2, 8, N::kUint);
  add(VK_FORMAT_R8G8_SINT, "R8G8_SINT", T::kSint, 2, 8, N::kSint);
  add(VK_FORMAT_R8_UNORM, "R8_UNORM", T::kFloat, 1, 8, N::kUnorm);
  add(VK_FORMAT_R8_SNORM, "R8_SNORM", T::kFloat, 1, 8, N::kSnorm);
  add(VK_FORMAT_R8_UINT, "R8_UINT", T::kUint, 1, 8, N::kUint);
  add(VK_FORMAT_R8_SINT, "R8_SINT", T::kSint, 1, 8, N::kSint);
  add(VK_FORMAT_R16G16B16A16_UNORM, "R16G16B16A16_UNORM", T::kFloat, 4, 16, N::kUnorm);
  add(VK_FORMAT_R16G16B16A16_SNORM, "R16G16B16A16_SNORM", T::kFloat, 4, 16, N::kSnorm);
  add(VK_FORMAT_R16G16B16A16_UINT, "R16G16B16A16_UINT", T::kUint, 4, 16, N::kUint);
  add(VK_FORMAT_R16G16B16A16_SINT, "R16G16B16A16_SINT", T::kSint, 4, 16, N::kSint);
  add(VK_FORMAT_R16G16B16A16_SFLOAT, "R16G16B16A16_SFLOAT", T::kFloat, 4, 16, N::kSfloat);
  add(VK_FORMAT_R16G16_UNORM, "R16G16_UNORM", T::kFloat, 2, 16, N::kUnorm);
  add(VK_FORMAT_R16G16_SNORM, "R16G16_SNORM", T::kFloat, 2, 16, N::kSnorm);
  add(VK_FORMAT_R16G16_UINT, "R16G16_UINT", T::kUint, 2, 16, N::kUint);
  add(VK_FORMAT_R16G16_SINT, "R16G16_SINT", T::kSint, 2, 16, N::kSint);
  add(VK_FORMAT_R16G16_SFLOAT, "R16G16_SFLOAT", T::kFloat, 2, 16, N::kSfloat);
  add(VK_FORMAT_R16_UNORM, "R16_UNORM", T::kFloat, 1, 16, N::kUnorm);
  add(VK_FORMAT_R16_SNORM, "R16_SNORM", T::kFloat, 1, 16, N::kSnorm);
  add(VK_FORMAT_R16_UINT, "R16_UINT", T::kUint, 1, 16, N::kUint);
  add(VK_FORMAT_R16_SINT, "R16_SINT", T::kSint, 1, 16, N::kSint);
  add(VK_FORMAT_R16_SFLOAT, "R16_SFLOAT", T::kFloat, 1, 16, N::kSfloat);
  add(VK_FORMAT_R32_UINT, "R32_UINT", T::kUint, 1, 32, N::kUint);
  add(VK_FORMAT_R32_SINT, "R32_SINT", T::kSint, 1, 32, N::kSint);
  add(VK_FORMAT_R32_SFLOAT, "R32_SFLOAT", T::kFloat, 1, 32, N::kSfloat);
  add(VK_FORMAT_R32G32_UINT, "R32G32_UINT", T::kUint, 2, 32, N::kUint);
  add(VK_FORMAT_R32G32_SINT, "R32G32_SINT", T::kSint, 2, 32, N::kSint);
  add(VK_FORMAT_R32G32_SFLOAT, "R32G32_SFLOAT", T::kFloat, 2, 32, N::kSfloat);
  add(VK_FORMAT_R32G32B32A32_UINT, "R32G32B32A32_UINT", T::kUint, 4, 32, N::kUint);
  add(VK_FORMAT_R32G32B32A32_SINT, "R32G32B32A32_SINT", T::kSint, 4, 32, N::kSint);
  add(VK_FORMAT_R32G32B32A32_SFLOAT, "R32G32B32A32_SFLOAT", T::kFloat, 4, 32, N::kSfloat);
  // Packed: R in the low bits.
  f.push_back({VK_FORMAT_A2B10G10R10_UNORM_PACK32, "A2B10G10R10_UNORM_PACK32", T::kFloat, 4,
               {{0, 10, N::kUnorm}, {10, 10, N::kUnorm}, {20, 10, N::kUnorm}, {30, 2, N::kUnorm}}});
  f.push_back({VK_FORMAT_A2B10G10R10_UINT_PACK32, "A2B10G10R10_UINT_PACK32", T::kUint, 4,
               {{0, 10, N::kUint}, {10, 10, N::kUint}, {20, 10, N::kUint}, {30, 2, N::kUint}}});
  f.push_back({VK_FORMAT_B10G11R11_UFLOAT_PACK32, "B10G11R11_UFLOAT_PACK32", T::kFloat, 4,
               {{0, 11, N::kUfloat}, {11, 11, N::kUfloat}, {22, 10, N::kUfloat}}});
  return f;
}

// A random channel value that survives decode and encode unchanged.
uint64_t RoundTrippingValue(const Channel& c, std::mt19937_64& random) {
  const uint64_t mask = c.bits == 64 ? ~0ull : (1ull << c.bits) - 1;
  uint64_t v = random() & mask;
  switch (c.numeric) {
    case Numeric::kUnorm:
    case Numeric::kUint:
    case Numeric::kSint:
      return v;
    case Numeric::kSnorm:
      return v == 1ull << (c.bits - 1) ? 0 : v;  // the most negative code decodes to -1
    case Numeric::kSfloat:
    case Numeric::kUfloat: {
      // Exponent 1 .. max - 1: neither NaN/infinity nor denormal.
      const unsigned exponent_bits = c.bits == 32 ? 8 : 5;
      const unsigned mantissa_bits = c.numeric == Numeric::kUfloat ? c.bits - 5u : c.bits == 32 ? 23u : 10u;
      const uint64_t max_exponent = (1ull << exponent_bits) - 1;
      const uint64_t exponent = 1 + random() % (max_exponent - 1);
      const uint64_t sign = c.numeric == Numeric::kSfloat ? (v >> (c.bits - 1)) & 1 : 0;
      return (sign << (c.bits - 1)) | (exponent << mantissa_bits) | (v & ((1ull << mantissa_bits) - 1));
    }
  }
  return v;
}

void WriteBits(uint8_t* texel, unsigned offset, unsigned bits, uint64_t value) {
  for (unsigned b = 0; b < bits; ++b) {
    const unsigned at = offset + b;
    if ((value >> b) & 1) texel[at / 8] = static_cast<uint8_t>(texel[at / 8] | (1u << (at % 8)));
  }
}

class StorageFormatsTest : public ImageFixture, public ::testing::WithParamInterface<StorageFormat> {
 protected:
  // Requests what the driver has (Debian 12's lavapipe cannot read without a format: the test
  // skips there); vksim must have all three.
  void RequestFeatures(VkPhysicalDeviceFeatures& f, VkPhysicalDeviceVulkan12Features&) override {
    VkPhysicalDeviceFeatures has;
    vkGetPhysicalDeviceFeatures(physical_, &has);
    supported_ = has.shaderStorageImageExtendedFormats && has.shaderStorageImageReadWithoutFormat &&
                 has.shaderStorageImageWriteWithoutFormat;
    f.shaderStorageImageExtendedFormats = has.shaderStorageImageExtendedFormats;
    f.shaderStorageImageReadWithoutFormat = has.shaderStorageImageReadWithoutFormat;
    f.shaderStorageImageWriteWithoutFormat = has.shaderStorageImageWriteWithoutFormat;
  }
  bool supported_ = false;
};

TEST_P(StorageFormatsTest, ImagesAndTexelBuffersRoundTripThroughAShader) {
  const StorageFormat& sf = GetParam();
  if (!supported_) {
    EXPECT_NE(std::getenv("VKSIM_TEST_DRIVER"), nullptr) << "vksim cannot read or write storage without a format";
    GTEST_SKIP() << "the driver cannot read or write storage images without a format";
  }
  VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 props{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3};
  vkGetPhysicalDeviceFormatProperties2(physical_, sf.format, &props);
  const VkFormatFeatureFlags2 image_needed = VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT |
                                             VK_FORMAT_FEATURE_2_STORAGE_READ_WITHOUT_FORMAT_BIT |
                                             VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT;
  const VkFormatFeatureFlags2 buffer_needed = VK_FORMAT_FEATURE_2_STORAGE_TEXEL_BUFFER_BIT |
                                              VK_FORMAT_FEATURE_2_STORAGE_READ_WITHOUT_FORMAT_BIT |
                                              VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT;
  ASSERT_EQ(props3.optimalTilingFeatures & image_needed, image_needed) << sf.name;
  ASSERT_EQ(props3.bufferFeatures & buffer_needed, buffer_needed) << sf.name;

  const char* shader = sf.texel_class == TexelClass::kFloat  ? "storage_roundtrip_float.comp.spv"
                       : sf.texel_class == TexelClass::kUint ? "storage_roundtrip_uint.comp.spv"
                                                             : "storage_roundtrip_sint.comp.spv";
  const Pipeline pipeline = MakePipeline(shader, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                  VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
                                                  VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER});
  const TestImage source = MakeImage(sf.format, 4, 4, 1, VK_IMAGE_USAGE_STORAGE_BIT);
  const TestImage destination = MakeImage(sf.format, 4, 4, 1, VK_IMAGE_USAGE_STORAGE_BIT);
  const uint32_t bytes = 16 * sf.texel_bytes;
  // One buffer: the image texels at 0, the texel-buffer source at 256, its destination at 512,
  // the downloaded image at 768.
  const Buffer data = MakeBuffer(1024, VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                           VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  auto* at = static_cast<uint8_t*>(data.mapped);
  std::memset(at, 0, data.size);
  std::mt19937_64 random(static_cast<uint64_t>(sf.format));
  for (uint32_t region : {0u, 256u}) {
    for (uint32_t t = 0; t < 16; ++t) {
      for (const Channel& c : sf.channels) {
        WriteBits(at + region + t * sf.texel_bytes, c.offset, c.bits, RoundTrippingValue(c, random));
      }
    }
  }
  const auto texel_view = [&](VkDeviceSize offset) {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = data.buffer;
    info.format = sf.format;
    info.offset = offset;
    info.range = bytes;
    VkBufferView view = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateBufferView(device_, &info, nullptr, &view), VK_SUCCESS);
    buffer_views_.push_back(view);
    return view;
  };
  const VkBufferView source_view = texel_view(256), destination_texels = texel_view(512);

  const VkDescriptorSet set = AllocateImageSet(pipeline.set_layout);
  const VkDescriptorImageInfo image_infos[] = {{VK_NULL_HANDLE, source.view, VK_IMAGE_LAYOUT_GENERAL},
                                               {VK_NULL_HANDLE, destination.view, VK_IMAGE_LAYOUT_GENERAL}};
  const VkBufferView texel_views[] = {source_view, destination_texels};
  std::vector<VkWriteDescriptorSet> writes(4, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t b = 0; b < 4; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = b < 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    if (b < 2) writes[b].pImageInfo = &image_infos[b];
    else writes[b].pTexelBufferView = &texel_views[b - 2];
  }
  vkUpdateDescriptorSets(device_, 4, writes.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {4, 4, 1};
  for (const TestImage* t : {&source, &destination}) {
    Barrier(cb, t->image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  }
  vkCmdCopyBufferToImage(cb, data.buffer, source.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  region.bufferOffset = 768;  // zeros: the destination starts cleared
  vkCmdCopyBufferToImage(cb, data.buffer, destination.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  for (const TestImage* t : {&source, &destination}) {
    Barrier(cb, t->image, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  }
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, 1, 1, 1);
  Barrier(cb, destination.image, 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
          VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_PIPELINE_STAGE_TRANSFER_BIT);
  vkCmdCopyImageToBuffer(cb, destination.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, data.buffer, 1, &region);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr, 0, nullptr);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
  SubmitAndWait(cb);

  for (uint32_t b = 0; b < bytes; ++b) {
    EXPECT_EQ(at[768 + b], at[b]) << sf.name << " image texel " << b / sf.texel_bytes << " byte " << b % sf.texel_bytes;
    EXPECT_EQ(at[512 + b], at[256 + b]) << sf.name << " texel buffer element " << b / sf.texel_bytes << " byte "
                                        << b % sf.texel_bytes;
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, StorageFormatsTest, ::testing::ValuesIn(Formats()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace vksim::test
