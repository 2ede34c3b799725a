// Bindless storage buffers through the loader (issue 10, item 10): a runtime-sized descriptor
// array of 1000 buffers with a variable descriptor count, indexed per lane with nonuniformEXT
// (shaders/bindless.comp). Each element is its own 4..11-word range of one VkBuffer, so a lane
// that reached the wrong element, or read past its element's range, would see another's tag or
// length. Runs under the validation layer too, and the first test also on other drivers
// (VKSIM_TEST_DRIVER=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json); the second checks vksim's
// robustness answer for elements never written or past the count (null descriptors).
#include <algorithm>
#include <cstdlib>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

class Bindless : public Compute {
 protected:
  static constexpr uint32_t kLayoutCount = 1024;  // the binding's upper bound
  static constexpr uint32_t kElements = 1000;     // allocated (variable count)
  static constexpr uint32_t kStride = 64;         // bytes between elements in the one buffer
  static constexpr uint32_t kInvocations = 4096;

  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    f12.runtimeDescriptorArray = VK_TRUE;
    f12.shaderStorageBufferArrayNonUniformIndexing = VK_TRUE;
    f12.descriptorBindingVariableDescriptorCount = VK_TRUE;
    f12.descriptorBindingPartiallyBound = VK_TRUE;
  }

  void TearDown() override {
    if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
    Compute::TearDown();
  }

  static uint32_t Tag(uint32_t k) { return 100000u + 7u * k; }
  static uint32_t Words(uint32_t k) { return 4u + k % 8u; }  // the element's runtime array

  // Binds which[] (binding 0), seen[] (1) and elements 0..written-1 of the array (2), runs the
  // shader over kInvocations, and leaves the results in seen_ and elements_.
  void Run(const std::vector<uint32_t>& which, uint32_t written) {
    VkDescriptorSetLayoutBinding bindings[3] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kLayoutCount, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorBindingFlags flags[3] = {
        0, 0, VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT | VK_DESCRIPTOR_BINDING_PARTIALLY_BOUND_BIT};
    VkDescriptorSetLayoutBindingFlagsCreateInfo flags_info{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO};
    flags_info.bindingCount = 3;
    flags_info.pBindingFlags = flags;
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.pNext = &flags_info;
    set_info.bindingCount = 3;
    set_info.pBindings = bindings;
    Pipeline p = MakePipeline("bindless.comp.spv", set_info, sizeof(uint32_t));

    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 + kLayoutCount};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    ASSERT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_), VK_SUCCESS);
    const uint32_t variable_count = kElements;
    VkDescriptorSetVariableDescriptorCountAllocateInfo counts{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_ALLOCATE_INFO};
    counts.descriptorSetCount = 1;
    counts.pDescriptorCounts = &variable_count;
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.pNext = &counts;
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &p.set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);

    Buffer which_buffer = MakeBuffer(4 * kInvocations), seen = MakeBuffer(8 * kInvocations),
           elements = MakeBuffer(kStride * kElements);
    std::copy(which.begin(), which.end(), which_buffer.As<uint32_t>());
    std::fill_n(seen.As<uint32_t>(), 2 * kInvocations, 0xdeadbeefu);
    std::fill_n(elements.As<uint32_t>(), kStride / 4 * kElements, 0u);
    for (uint32_t k = 0; k < kElements; ++k) elements.As<uint32_t>()[k * kStride / 4] = Tag(k);
    std::vector<VkDescriptorBufferInfo> infos = {{which_buffer.buffer, 0, VK_WHOLE_SIZE},
                                                 {seen.buffer, 0, VK_WHOLE_SIZE}};
    for (uint32_t k = 0; k < written; ++k) infos.push_back({elements.buffer, VkDeviceSize{k} * kStride, 4u * (1 + Words(k))});
    VkWriteDescriptorSet writes[3] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                      {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                      {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    for (uint32_t b = 0; b < 3; ++b) {
      writes[b].dstSet = set;
      writes[b].dstBinding = b;
      writes[b].descriptorCount = b < 2 ? 1 : written;
      writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[b].pBufferInfo = &infos[b];
    }
    vkUpdateDescriptorSets(device_, 3, writes, 0, nullptr);

    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    const uint32_t count = kInvocations;
    vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(count), &count);
    vkCmdDispatch(cb, kInvocations / 64, 1, 1);
    vkEndCommandBuffer(cb);
    SubmitAndWait(cb);
    seen_.assign(seen.As<uint32_t>(), seen.As<uint32_t>() + 2 * kInvocations);
    elements_.assign(elements.As<uint32_t>(), elements.As<uint32_t>() + kStride / 4 * kElements);
  }

  // What the shader must have left, given which elements are bound (others: null descriptors).
  void Expect(const std::vector<uint32_t>& which, uint32_t written) {
    std::vector<uint32_t> adds(kStride / 4 * kElements, 0u);
    for (uint32_t i = 0; i < kInvocations; ++i) {
      const uint32_t k = which[i];
      const bool bound = k < written;
      ASSERT_EQ(seen_[2 * i], bound ? Tag(k) : 0u) << "invocation " << i << ", element " << k << ": tag";
      ASSERT_EQ(seen_[2 * i + 1], bound ? Words(k) : 0u) << "invocation " << i << ", element " << k << ": length";
      if (bound) ++adds[k * kStride / 4 + 1 + i % 4];
    }
    for (uint32_t k = 0; k < kElements; ++k) {
      ASSERT_EQ(elements_[k * kStride / 4], Tag(k)) << "element " << k << "'s tag was overwritten";
      for (uint32_t w = 1; w < kStride / 4; ++w) {
        ASSERT_EQ(elements_[k * kStride / 4 + w], adds[k * kStride / 4 + w]) << "element " << k << " word " << w;
      }
    }
  }

  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<uint32_t> seen_, elements_;
};

TEST_F(Bindless, FeaturesAreAdvertised) {
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f12;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(f12.runtimeDescriptorArray);
  EXPECT_TRUE(f12.shaderStorageBufferArrayNonUniformIndexing);
  EXPECT_TRUE(f12.shaderUniformBufferArrayNonUniformIndexing);
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  EXPECT_GE(properties.limits.maxPerStageDescriptorStorageBuffers, kLayoutCount + 2);
}

// Every lane its own element, all of them bound: 1000 buffers through one binding.
TEST_F(Bindless, NonUniformIndicesReachTheirOwnElements) {
  std::vector<uint32_t> which(kInvocations);
  for (uint32_t i = 0; i < kInvocations; ++i) which[i] = (i * 7919u + i / 64u) % kElements;
  Run(which, kElements);
  Expect(which, kElements);
}

// Robustness (vksim's answer; undefined on other drivers): elements never written, and indices
// past the variable count, are null descriptors: their reads are zero, their writes dropped.
TEST_F(Bindless, UnwrittenAndOutOfCountElementsAreNullDescriptors) {
  if (std::getenv("VKSIM_TEST_DRIVER") != nullptr) GTEST_SKIP() << "vksim's robustness answer";
  constexpr uint32_t kWritten = 600;
  std::vector<uint32_t> which(kInvocations);
  for (uint32_t i = 0; i < kInvocations; ++i) which[i] = i % 3 == 2 ? kElements + i : (i * 7919u) % kElements;
  Run(which, kWritten);
  for (uint32_t& k : which) {
    if (k >= kElements) k = kWritten;  // past the count: expected like an unwritten element
  }
  Expect(which, kWritten);
}

}  // namespace
}  // namespace vksim::test
