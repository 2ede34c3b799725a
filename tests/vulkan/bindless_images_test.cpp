// Descriptor indexing for images through the loader (shaders/bindless_images.comp): a
// runtime-sized array of combined image samplers with a variable descriptor count, partially
// bound (24 of 32 elements written), and arrays of storage images, uniform texel buffers and
// storage texel buffers, all indexed per lane with nonuniformEXT and all written after the set
// was bound (UPDATE_AFTER_BIND bindings in an UPDATE_AFTER_BIND pool), before the submission.
// Each element has its own contents, so a lane that reached the wrong element, or a dispatch
// that read the descriptors when they were bound, shows. Runs under the validation layer, and on
// other drivers (VKSIM_TEST_DRIVER) that have the features (Debian 12's lavapipe does not).
#include <array>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "image_fixture.h"

namespace vksim::test {
namespace {

constexpr uint32_t kTextures = 24, kTextureSlots = 32, kOthers = 8, kLanes = 64;

uint8_t TextureByte(uint32_t k, uint32_t texel, uint32_t c) {
  return static_cast<uint8_t>((k * 16 + texel * 4 + c) * 29 % 251);
}

class BindlessImages : public ImageFixture {
 protected:
  // Requests what the driver has; `missing_` names the first feature it lacks (vksim lacks none;
  // Debian 12's lavapipe has no non-uniform image indexing, so the test skips there).
  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    VkPhysicalDeviceVulkan12Features has{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &has};
    vkGetPhysicalDeviceFeatures2(physical_, &features);
    if (!has.shaderSampledImageArrayNonUniformIndexing) missing_ = "shaderSampledImageArrayNonUniformIndexing";
    if (!has.shaderStorageImageArrayNonUniformIndexing) missing_ = "shaderStorageImageArrayNonUniformIndexing";
    if (!has.descriptorBindingSampledImageUpdateAfterBind) missing_ = "descriptorBindingSampledImageUpdateAfterBind";
    if (!has.descriptorBindingStorageImageUpdateAfterBind) missing_ = "descriptorBindingStorageImageUpdateAfterBind";
    if (!has.descriptorBindingUniformTexelBufferUpdateAfterBind) {
      missing_ = "descriptorBindingUniformTexelBufferUpdateAfterBind";
    }
    if (!has.descriptorBindingStorageTexelBufferUpdateAfterBind) {
      missing_ = "descriptorBindingStorageTexelBufferUpdateAfterBind";
    }
    if (!has.shaderUniformTexelBufferArrayNonUniformIndexing) missing_ = "shaderUniformTexelBufferArrayNonUniformIndexing";
    if (!has.shaderStorageTexelBufferArrayNonUniformIndexing) missing_ = "shaderStorageTexelBufferArrayNonUniformIndexing";
    if (!missing_.empty()) return;
    f12.runtimeDescriptorArray = VK_TRUE;
    f12.shaderSampledImageArrayNonUniformIndexing = VK_TRUE;
    f12.shaderStorageImageArrayNonUniformIndexing = VK_TRUE;
    f12.shaderUniformTexelBufferArrayNonUniformIndexing = VK_TRUE;
    f12.shaderStorageTexelBufferArrayNonUniformIndexing = VK_TRUE;
    f12.descriptorBindingSampledImageUpdateAfterBind = VK_TRUE;
    f12.descriptorBindingStorageImageUpdateAfterBind = VK_TRUE;
    f12.descriptorBindingUniformTexelBufferUpdateAfterBind = VK_TRUE;
    f12.descriptorBindingStorageTexelBufferUpdateAfterBind = VK_TRUE;
    f12.descriptorBindingPartiallyBound = VK_TRUE;
    f12.descriptorBindingVariableDescriptorCount = VK_TRUE;
  }
  void TearDown() override {
    if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
    ImageFixture::TearDown();
  }
  // On vksim every feature must be there; another driver without one skips.
  bool Unsupported() {
    if (missing_.empty()) return false;
    EXPECT_NE(std::getenv("VKSIM_TEST_DRIVER"), nullptr) << "vksim lacks " << missing_;
    return true;
  }
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::string missing_;
};

TEST_F(BindlessImages, FeaturesAreAdvertised) {
  if (Unsupported()) GTEST_SKIP() << "the driver lacks " << missing_;
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f12;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(f12.shaderSampledImageArrayNonUniformIndexing);
  EXPECT_TRUE(f12.shaderStorageImageArrayNonUniformIndexing);
  EXPECT_TRUE(f12.shaderUniformTexelBufferArrayNonUniformIndexing);
  EXPECT_TRUE(f12.shaderStorageTexelBufferArrayNonUniformIndexing);
  EXPECT_TRUE(f12.descriptorBindingSampledImageUpdateAfterBind);
  EXPECT_TRUE(f12.descriptorBindingStorageImageUpdateAfterBind);
  EXPECT_TRUE(f12.descriptorBindingUniformTexelBufferUpdateAfterBind);
  EXPECT_TRUE(f12.descriptorBindingStorageTexelBufferUpdateAfterBind);
}

TEST_F(BindlessImages, NonUniformIndicesReachTheirOwnImagesUpdatedAfterBinding) {
  if (Unsupported()) GTEST_SKIP() << "the driver lacks " << missing_;
  const VkDescriptorType types[] = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,       VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                    VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,        VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                    VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
  const uint32_t counts[] = {1, 1, kOthers, kOthers, kOthers, kTextureSlots};
  std::array<VkDescriptorSetLayoutBinding, 6> bindings{};
  std::array<VkDescriptorBindingFlags, 6> flags{};
  for (uint32_t b = 0; b < 6; ++b) {
    bindings[b] = {b, types[b], counts[b], VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    if (b >= 2) flags[b] = VK_DESCRIPTOR_BINDING_UPDATE_AFTER_BIND_BIT;
  }
  flags[5] |= VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT | VK_DESCRIPTOR_BINDING_PARTIALLY_BOUND_BIT;
  VkDescriptorSetLayoutBindingFlagsCreateInfo flags_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO};
  flags_info.bindingCount = 6;
  flags_info.pBindingFlags = flags.data();
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.pNext = &flags_info;
  set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_UPDATE_AFTER_BIND_POOL_BIT;
  set_info.bindingCount = 6;
  set_info.pBindings = bindings.data();
  const Pipeline pipeline = MakePipeline("bindless_images.comp.spv", set_info);

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kOthers},
                                        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kOthers},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kOthers},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kTextureSlots}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_UPDATE_AFTER_BIND_BIT;
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 5;
  pool_info.pPoolSizes = sizes;
  ASSERT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_), VK_SUCCESS);
  const uint32_t variable_count = kTextureSlots;
  VkDescriptorSetVariableDescriptorCountAllocateInfo variable{
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_ALLOCATE_INFO};
  variable.descriptorSetCount = 1;
  variable.pDescriptorCounts = &variable_count;
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.pNext = &variable;
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &pipeline.set_layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);

  // Contents: textures (2x2 RGBA8) and counter images (2x1 R32_UINT: 0, then tag 1000 + j)
  // uploaded from one staging buffer; tag buffer j holds 10 j + 0..3; slot buffers start at 0.
  std::vector<TestImage> textures, counters;
  const Buffer staging = MakeBuffer(kTextures * 16 + kOthers * 8);
  auto* bytes = static_cast<uint8_t*>(staging.mapped);
  for (uint32_t k = 0; k < kTextures; ++k) {
    textures.push_back(MakeImage(VK_FORMAT_R8G8B8A8_UNORM, 2, 2, 1, VK_IMAGE_USAGE_SAMPLED_BIT));
    for (uint32_t t = 0; t < 4; ++t) {
      for (uint32_t c = 0; c < 4; ++c) bytes[k * 16 + t * 4 + c] = TextureByte(k, t, c);
    }
  }
  for (uint32_t j = 0; j < kOthers; ++j) {
    counters.push_back(MakeImage(VK_FORMAT_R32_UINT, 2, 1, 1, VK_IMAGE_USAGE_STORAGE_BIT));
    const uint32_t words[2] = {0, 1000 + j};
    std::memcpy(bytes + kTextures * 16 + j * 8, words, 8);
  }
  const Buffer tag_buffer = MakeBuffer(kOthers * 256, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  const Buffer slot_buffer = MakeBuffer(kOthers * kLanes * 4, VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT);
  std::vector<VkBufferView> tag_views, slot_views;
  for (uint32_t j = 0; j < kOthers; ++j) {
    for (uint32_t e = 0; e < 4; ++e) tag_buffer.As<uint32_t>()[j * 64 + e] = 10 * j + e;
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = tag_buffer.buffer;
    info.format = VK_FORMAT_R32_UINT;
    info.offset = j * 256;
    info.range = 16;
    VkBufferView view;
    ASSERT_EQ(vkCreateBufferView(device_, &info, nullptr, &view), VK_SUCCESS);
    buffer_views_.push_back(view);
    tag_views.push_back(view);
    info.buffer = slot_buffer.buffer;
    info.offset = j * kLanes * 4;
    info.range = kLanes * 4;
    ASSERT_EQ(vkCreateBufferView(device_, &info, nullptr, &view), VK_SUCCESS);
    buffer_views_.push_back(view);
    slot_views.push_back(view);
  }
  std::memset(slot_buffer.mapped, 0, slot_buffer.size);
  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  const VkSampler sampler = MakeSampler(sampler_info);

  const Buffer which = MakeBuffer(kLanes * 4), seen = MakeBuffer(kLanes * 48);
  for (uint32_t i = 0; i < kLanes; ++i) which.As<uint32_t>()[i] = (i * 7 + i / 8) % kTextures;
  std::memset(seen.mapped, 0xff, seen.size);

  // The two storage buffers are written before binding; everything else after.
  const VkDescriptorBufferInfo buffer_infos[] = {{which.buffer, 0, VK_WHOLE_SIZE}, {seen.buffer, 0, VK_WHOLE_SIZE}};
  std::vector<VkWriteDescriptorSet> early(2, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t b = 0; b < 2; ++b) {
    early[b].dstSet = set;
    early[b].dstBinding = b;
    early[b].descriptorCount = 1;
    early[b].descriptorType = types[b];
    early[b].pBufferInfo = &buffer_infos[b];
  }
  vkUpdateDescriptorSets(device_, 2, early.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  for (uint32_t k = 0; k < kTextures; ++k) UploadLevel0(cb, staging, k * 16, textures[k]);
  for (uint32_t j = 0; j < kOthers; ++j) {
    const TestImage& c = counters[j];
    Barrier(cb, c.image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.bufferOffset = kTextures * 16 + j * 8;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {2, 1, 1};
    vkCmdCopyBufferToImage(cb, staging.buffer, c.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    Barrier(cb, c.image, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  }
  RecordDispatchOnce(cb, pipeline, set);
  // Counters are read back after the dispatch.
  const Buffer readback = MakeBuffer(kOthers * 8);
  for (uint32_t j = 0; j < kOthers; ++j) {
    Barrier(cb, counters[j].image, 1, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.bufferOffset = j * 8;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {2, 1, 1};
    vkCmdCopyImageToBuffer(cb, counters[j].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
  }
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr,
                       0, nullptr);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);

  // After binding, before submitting: the image descriptors (textures 0..23 of 32: partially
  // bound). The dispatch must see these.
  std::vector<VkDescriptorImageInfo> texture_infos, counter_infos;
  for (const TestImage& t : textures) texture_infos.push_back({sampler, t.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
  for (const TestImage& c : counters) counter_infos.push_back({VK_NULL_HANDLE, c.view, VK_IMAGE_LAYOUT_GENERAL});
  std::vector<VkWriteDescriptorSet> late(4, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t n = 0; n < 4; ++n) {
    late[n].dstSet = set;
    late[n].dstBinding = 2 + n;
    late[n].descriptorType = types[2 + n];
    late[n].descriptorCount = n == 3 ? kTextures : kOthers;
  }
  late[0].pImageInfo = counter_infos.data();
  late[1].pTexelBufferView = tag_views.data();
  late[2].pTexelBufferView = slot_views.data();
  late[3].pImageInfo = texture_infos.data();
  vkUpdateDescriptorSets(device_, 4, late.data(), 0, nullptr);
  SubmitAndWait(cb);

  struct Seen {
    std::array<float, 4> fetched[kLanes], sampled[kLanes];
    std::array<uint32_t, 4> tags[kLanes];
  };
  const auto& out = *static_cast<const Seen*>(seen.mapped);
  std::array<uint32_t, kOthers> lanes_of{};
  for (uint32_t i = 0; i < kLanes; ++i) {
    const uint32_t k = which.As<uint32_t>()[i], j = k % kOthers;
    ++lanes_of[j];
    const uint32_t texel = (i % 2) + 2 * ((i / 2) % 2);
    for (uint32_t c = 0; c < 4; ++c) {
      EXPECT_NEAR(out.fetched[i][c], TextureByte(k, texel, c) / 255.0, 1e-6) << "lane " << i << " texture " << k;
      EXPECT_NEAR(out.sampled[i][c], TextureByte(k, texel, c) / 255.0, 1e-6) << "lane " << i << " texture " << k;
    }
    EXPECT_EQ(out.tags[i], (std::array<uint32_t, 4>{10 * j + 2, 1000 + j, k, j})) << "lane " << i;
    for (uint32_t other = 0; other < kOthers; ++other) {
      EXPECT_EQ(slot_buffer.As<uint32_t>()[other * kLanes + i], other == j ? i + 1 : 0u) << "lane " << i;
    }
  }
  for (uint32_t j = 0; j < kOthers; ++j) {
    EXPECT_EQ(readback.As<uint32_t>()[2 * j], lanes_of[j]) << "counter image " << j;
    EXPECT_EQ(readback.As<uint32_t>()[2 * j + 1], 1000 + j) << "counter image " << j;
  }
}

}  // namespace
}  // namespace vksim::test
