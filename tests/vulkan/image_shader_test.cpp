// Shader image instructions through the loader (shaders/image_ops.comp): each result against a
// reference computed here from the texels the test uploaded and the spec's rules (nearest texel
// selection, gather order, mip level rounding, UNORM encode), exactly (float storage formats,
// UNORM bytes / 255 within 1e-6) except where the spec leaves a choice (robust reads outside
// may give alpha 0 or 1). Runs on vksim, under the validation layer, and on lavapipe
// (VKSIM_TEST_DRIVER=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json) to check the test itself.
#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "image_fixture.h"

namespace vksim::test {
namespace {

class ImageShaderTest : public ImageFixture {};

// Texel c of RGBA8 texel (i, j) of level l of texture_in.
uint8_t TextureByte(uint32_t l, uint32_t i, uint32_t j, uint32_t c) {
  return static_cast<uint8_t>(((l * 64 + j * 16 + i * 4 + c) * 37 + 11) % 256);
}
float TextureValue(uint32_t l, uint32_t i, uint32_t j, uint32_t c) { return TextureByte(l, i, j, c) / 255.0f; }

TEST_F(ImageShaderTest, ImageInstructionsMatchTheReference) {
  const std::vector<VkDescriptorType> types{
      VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,        VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
      VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,        VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  const Pipeline pipeline = MakePipeline("image_ops.comp.spv", types);

  const TestImage storage_in = MakeImage(VK_FORMAT_R32G32B32A32_SFLOAT, 4, 3, 1, VK_IMAGE_USAGE_STORAGE_BIT);
  const TestImage texture_in = MakeImage(VK_FORMAT_R8G8B8A8_UNORM, 4, 4, 3, VK_IMAGE_USAGE_SAMPLED_BIT);
  const TestImage counters = MakeImage(VK_FORMAT_R32_UINT, 2, 1, 1, VK_IMAGE_USAGE_STORAGE_BIT);
  const TestImage storage_out = MakeImage(VK_FORMAT_R8G8B8A8_UNORM, 2, 2, 1, VK_IMAGE_USAGE_STORAGE_BIT);
  const Buffer uniform_texels = MakeBuffer(8 * 4, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  const Buffer storage_texels = MakeBuffer(80 * 4, VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT);
  const Buffer results = MakeBuffer(16 * 16 + 64 * 4);
  const Buffer staging = MakeBuffer(4096);
  const Buffer readback = MakeBuffer(64);
  auto* ut = static_cast<float*>(uniform_texels.mapped);
  for (uint32_t k = 0; k < 8; ++k) ut[k] = static_cast<float>(k) * 1.5f - 2.0f;
  auto* st = static_cast<uint32_t*>(storage_texels.mapped);
  for (uint32_t k = 0; k < 80; ++k) st[k] = 0xdeadbeefu;
  std::memset(results.mapped, 0xff, results.size);

  // Staging: storage_in at 0 (4x3 x 16 bytes), texture_in levels at 256, 320, 336, zeros at 512.
  auto* bytes = static_cast<uint8_t*>(staging.mapped);
  std::memset(bytes, 0, staging.size);
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 4; ++x) {
      const float texel[4] = {static_cast<float>(x + 10 * y), x * 0.5f, y * 0.25f, 1.0f + x + y};
      std::memcpy(bytes + (y * 4 + x) * 16, texel, 16);
    }
  }
  const VkDeviceSize level_offset[3] = {256, 320, 336};
  for (uint32_t l = 0; l < 3; ++l) {
    const uint32_t n = 4 >> l;
    for (uint32_t j = 0; j < n; ++j) {
      for (uint32_t i = 0; i < n; ++i) {
        for (uint32_t c = 0; c < 4; ++c) bytes[level_offset[l] + (j * n + i) * 4 + c] = TextureByte(l, i, j, c);
      }
    }
  }

  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.maxLod = VK_LOD_CLAMP_NONE;  // nearest filtering, nearest mip level
  VkSampler sampler;
  ASSERT_EQ(vkCreateSampler(device_, &sampler_info, nullptr, &sampler), VK_SUCCESS);
  samplers_.push_back(sampler);

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 3},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                                        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 5;
  pool_info.pPoolSizes = sizes;
  ASSERT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_for_images_), VK_SUCCESS);
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_for_images_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &pipeline.set_layout;
  VkDescriptorSet set;
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
  const VkDescriptorImageInfo image_infos[] = {
      {VK_NULL_HANDLE, storage_in.view, VK_IMAGE_LAYOUT_GENERAL},
      {sampler, texture_in.view, VK_IMAGE_LAYOUT_GENERAL},
      {VK_NULL_HANDLE, counters.view, VK_IMAGE_LAYOUT_GENERAL},
      {VK_NULL_HANDLE, storage_out.view, VK_IMAGE_LAYOUT_GENERAL}};
  const VkBufferView texel_views[] = {MakeBufferView(uniform_texels, VK_FORMAT_R32_SFLOAT, 8 * 4),
                                      MakeBufferView(storage_texels, VK_FORMAT_R32_UINT, 64 * 4)};
  const VkDescriptorBufferInfo results_info{results.buffer, 0, VK_WHOLE_SIZE};
  std::vector<VkWriteDescriptorSet> writes(7, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  const int image_of_binding[] = {0, 1, -1, -1, 2, 3, -1};
  for (uint32_t b = 0; b < 7; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = types[b];
    if (image_of_binding[b] >= 0) writes[b].pImageInfo = &image_infos[image_of_binding[b]];
    if (b == 2 || b == 3) writes[b].pTexelBufferView = &texel_views[b - 2];
    if (b == 6) writes[b].pBufferInfo = &results_info;
  }
  vkUpdateDescriptorSets(device_, 7, writes.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  for (const TestImage* t : {&storage_in, &texture_in, &counters, &storage_out}) {
    Barrier(cb, t->image, t->levels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  }
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {4, 3, 1};
  vkCmdCopyBufferToImage(cb, staging.buffer, storage_in.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  for (uint32_t l = 0; l < 3; ++l) {
    region.bufferOffset = level_offset[l];
    region.imageSubresource.mipLevel = l;
    region.imageExtent = {4u >> l, 4u >> l, 1};
    vkCmdCopyBufferToImage(cb, staging.buffer, texture_in.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  }
  region.bufferOffset = 512;  // zeros
  region.imageSubresource.mipLevel = 0;
  region.imageExtent = {2, 1, 1};
  vkCmdCopyBufferToImage(cb, staging.buffer, counters.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  region.imageExtent = {2, 2, 1};
  vkCmdCopyBufferToImage(cb, staging.buffer, storage_out.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  for (const TestImage* t : {&storage_in, &texture_in, &counters, &storage_out}) {
    Barrier(cb, t->image, t->levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  }
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, 1, 1, 1);
  for (const TestImage* t : {&counters, &storage_out}) {
    Barrier(cb, t->image, 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT);
  }
  region.bufferOffset = 0;
  region.imageExtent = {2, 1, 1};
  vkCmdCopyImageToBuffer(cb, counters.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
  region.bufferOffset = 16;
  region.imageExtent = {2, 2, 1};
  vkCmdCopyImageToBuffer(cb, storage_out.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr, 0, nullptr);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
  SubmitAndWait(cb);

  const auto* v = static_cast<const std::array<float, 4>*>(results.mapped);
  auto expect_vec = [&](uint32_t slot, std::array<float, 4> expected, float tolerance) {
    for (uint32_t c = 0; c < 4; ++c) {
      EXPECT_NEAR(v[slot][c], expected[c], tolerance) << "results.v[" << slot << "][" << c << "]";
    }
  };
  expect_vec(0, {21.0f, 0.5f, 0.5f, 4.0f}, 0.0f);  // imageLoad(1, 2)
  // Three reads outside: zero, alpha 0 or 1 each (robustImageAccess allows either).
  for (uint32_t c = 0; c < 3; ++c) EXPECT_EQ(v[1][c], 0.0f) << c;
  EXPECT_TRUE(v[1][3] == 0.0f || v[1][3] == 1.0f || v[1][3] == 2.0f || v[1][3] == 3.0f) << v[1][3];
  constexpr float kUnorm = 1e-6f;
  expect_vec(2, {TextureValue(1, 1, 0, 0), TextureValue(1, 1, 0, 1), TextureValue(1, 1, 0, 2), TextureValue(1, 1, 0, 3)},
             kUnorm);
  // textureLodOffset((0.3, 0.6), 0, (1, -1)): texel (floor(1.2) + 1, floor(2.4) - 1) = (2, 1).
  expect_vec(3, {TextureValue(0, 2, 1, 0), TextureValue(0, 2, 1, 1), TextureValue(0, 2, 1, 2), TextureValue(0, 2, 1, 3)},
             kUnorm);
  // Gathers at footprint (1, 1): (i0, j1), (i1, j1), (i1, j0), (i0, j0).
  expect_vec(4, {TextureValue(0, 1, 2, 1), TextureValue(0, 2, 2, 1), TextureValue(0, 2, 1, 1), TextureValue(0, 1, 1, 1)},
             kUnorm);
  expect_vec(5, {TextureValue(0, 1, 2, 2), TextureValue(0, 2, 2, 2), TextureValue(0, 2, 1, 2), TextureValue(0, 1, 1, 2)},
             kUnorm);
  // LOD 1.4 with nearest mipmapping reads level 1 (ceil(1.4 + 0.5) - 1); texel (1, 0).
  expect_vec(6, {TextureValue(1, 1, 0, 0), TextureValue(1, 1, 0, 1), TextureValue(1, 1, 0, 2), TextureValue(1, 1, 0, 3)},
             kUnorm);
  // Gradients of half the texture: rho = 2, LOD 1; texel (floor(0.2), floor(1.8)) = (0, 1).
  expect_vec(7, {TextureValue(1, 0, 1, 0), TextureValue(1, 0, 1, 1), TextureValue(1, 0, 1, 2), TextureValue(1, 0, 1, 3)},
             kUnorm);
  expect_vec(8, {3.0f, 2.0f, 2.0f, 8.0f}, 0.0f);   // levels, size of level 1, texel-buffer size
  expect_vec(9, {4.0f, 3.0f, 64.0f, 2.0f}, 0.0f);  // image sizes
  expect_vec(10, {2.5f, 0.0f, 0.0f, 0.0f}, 0.0f);  // texel 3; reads outside give zero
  // Atomics: 64 adds returned every old value 0..63 once; the max is 63 * 3.
  const auto* old = reinterpret_cast<const uint32_t*>(static_cast<const std::byte*>(results.mapped) + 256);
  std::vector<uint32_t> sorted(old, old + 64);
  std::sort(sorted.begin(), sorted.end());
  for (uint32_t k = 0; k < 64; ++k) EXPECT_EQ(sorted[k], k);
  const auto* back = static_cast<const uint32_t*>(readback.mapped);
  EXPECT_EQ(back[0], 64u);
  EXPECT_EQ(back[1], 189u);
  // storage_out: (1, 1) = (0.25, 1, 0, 0.6) as UNORM bytes; the rest still zero.
  const auto* out = reinterpret_cast<const uint8_t*>(back + 4);
  for (uint32_t t = 0; t < 4; ++t) {
    const std::array<uint8_t, 4> expected = t == 3 ? std::array<uint8_t, 4>{64, 255, 0, 153} : std::array<uint8_t, 4>{};
    for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(out[t * 4 + c], expected[c]) << "texel " << t << " channel " << c;
  }
  // Storage texel buffer: 64 stores landed, the 64 past the view's end did not.
  for (uint32_t k = 0; k < 64; ++k) EXPECT_EQ(st[k], k * 7 + 1) << k;
  for (uint32_t k = 64; k < 80; ++k) EXPECT_EQ(st[k], 0xdeadbeefu) << k;
}

}  // namespace
}  // namespace vksim::test
