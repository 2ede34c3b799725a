// The fixture of the image tests that dispatch shaders (image_shader_test.cpp, image_bc_test.cpp,
// image_depth_compare_test.cpp): Compute plus 2-D images with one view each, samplers, texel
// buffer views, image barriers, and one descriptor pool for image descriptors; everything made
// through it is destroyed in TearDown.
#pragma once

#include <iterator>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {

struct TestImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0, levels = 1;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class ImageFixture : public Compute {
 protected:
  void TearDown() override {
    for (const TestImage& i : images_) {
      vkDestroyImageView(device_, i.view, nullptr);
      vkDestroyImage(device_, i.image, nullptr);
      vkFreeMemory(device_, i.memory, nullptr);
    }
    for (VkBufferView v : buffer_views_) vkDestroyBufferView(device_, v, nullptr);
    for (VkSampler s : samplers_) vkDestroySampler(device_, s, nullptr);
    if (pool_for_images_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_for_images_, nullptr);
    Compute::TearDown();
  }

  // A 2-D optimal-tiling image (usable as a transfer source and destination too) with a view of
  // every level of `aspect`.
  TestImage MakeImage(VkFormat format, uint32_t width, uint32_t height, uint32_t levels, VkImageUsageFlags usage,
                      VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    TestImage t{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_NULL_HANDLE, format, width, height, levels, aspect};
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = levels;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &t.image), VK_SUCCESS);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, t.image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = MemoryType(0);
    EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &t.memory), VK_SUCCESS);
    EXPECT_EQ(vkBindImageMemory(device_, t.image, t.memory, 0), VK_SUCCESS);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = t.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, levels, 0, 1};
    EXPECT_EQ(vkCreateImageView(device_, &view, nullptr, &t.view), VK_SUCCESS);
    images_.push_back(t);
    return t;
  }

  VkSampler MakeSampler(const VkSamplerCreateInfo& info) {
    VkSampler sampler = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateSampler(device_, &info, nullptr, &sampler), VK_SUCCESS);
    samplers_.push_back(sampler);
    return sampler;
  }

  VkBufferView MakeBufferView(const Buffer& buffer, VkFormat format, VkDeviceSize range) {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer.buffer;
    info.format = format;
    info.range = range;
    VkBufferView view = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateBufferView(device_, &info, nullptr, &view), VK_SUCCESS);
    buffer_views_.push_back(view);
    return view;
  }

  // One set of `layout` from a pool with room for a few of every image and buffer descriptor.
  VkDescriptorSet AllocateImageSet(VkDescriptorSetLayout layout) {
    if (pool_for_images_ == VK_NULL_HANDLE) {
      const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 16},
                                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16},
                                            {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 16},
                                            {VK_DESCRIPTOR_TYPE_SAMPLER, 16},
                                            {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 4},
                                            {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, 4},
                                            {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16}};
      VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      pool_info.maxSets = 16;
      pool_info.poolSizeCount = static_cast<uint32_t>(std::size(sizes));
      pool_info.pPoolSizes = sizes;
      EXPECT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_for_images_), VK_SUCCESS);
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool_for_images_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
    return set;
  }

  static void Barrier(VkCommandBuffer cb, VkImage image, uint32_t levels, VkImageLayout from, VkImageLayout to,
                      VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags src_stage,
                      VkPipelineStageFlags dst_stage, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = src;
    b.dstAccessMask = dst;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, levels, 0, 1};
    vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
  }

  // Records the upload of level 0 of `image` from `staging` at `offset` (tightly packed), leaving
  // the image in SHADER_READ_ONLY_OPTIMAL for compute shaders.
  static void UploadLevel0(VkCommandBuffer cb, const Buffer& staging, VkDeviceSize offset, const TestImage& image) {
    Barrier(cb, image.image, image.levels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            image.aspect);
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {image.aspect, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyBufferToImage(cb, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    Barrier(cb, image.image, image.levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, image.aspect);
  }

  // Records a dispatch of one workgroup and makes its writes visible to the host.
  static void RecordDispatchOnce(VkCommandBuffer cb, const Pipeline& pipeline, VkDescriptorSet set) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cb, 1, 1, 1);
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                         nullptr, 0, nullptr);
  }

  // RecordDispatchOnce, then ends and submits `cb` and waits.
  void DispatchOnceAndWait(VkCommandBuffer cb, const Pipeline& pipeline, VkDescriptorSet set) {
    RecordDispatchOnce(cb, pipeline, set);
    ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
    SubmitAndWait(cb);
  }

  std::vector<TestImage> images_;
  std::vector<VkBufferView> buffer_views_;
  std::vector<VkSampler> samplers_;
  VkDescriptorPool pool_for_images_ = VK_NULL_HANDLE;
};

}  // namespace vksim::test
