// The ICD-level robustness tests' fixture: the loader fixture of tests/vulkan plus compute
// pipelines over storage buffers (set 0, bindings 0..n-1) from this folder's shaders, descriptor
// sets, and a way to throw every object of the device away (after device loss).
#pragma once

#include <string>
#include <vector>

#include "loader_fixture.h"

namespace vksim::test {

struct ComputePipeline {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

class RobustnessTest : public LoaderTest {
 protected:
  void TearDown() override {
    DestroyPipelines();
    LoaderTest::TearDown();
  }

  static std::vector<uint32_t> Shader(const std::string& name) {
    return ReadSpirv(std::string(VKSIM_ROBUSTNESS_SHADER_DIR) + "/" + name);
  }

  // `spec` (when given) sets specialization constant 0 to that value.
  ComputePipeline MakePipeline(const std::vector<uint32_t>& words, uint32_t buffers,
                               uint32_t push_bytes, const uint32_t* spec = nullptr,
                               VkPipelineCache cache = VK_NULL_HANDLE) {
    ComputePipeline p;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < buffers; ++i) {
      bindings.push_back({i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    }
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = buffers;
    set_info.pBindings = bindings.data();
    EXPECT_EQ(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &p.set_layout), VK_SUCCESS);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &p.set_layout;
    layout_info.pushConstantRangeCount = push_bytes > 0 ? 1 : 0;
    layout_info.pPushConstantRanges = &range;
    EXPECT_EQ(vkCreatePipelineLayout(device_, &layout_info, nullptr, &p.layout), VK_SUCCESS);
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words.size() * 4;
    module_info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateShaderModule(device_, &module_info, nullptr, &module), VK_SUCCESS);
    VkSpecializationMapEntry entry{0, 0, 4};
    VkSpecializationInfo spec_info{1, &entry, 4, spec};
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = spec != nullptr ? &spec_info : nullptr;
    info.layout = p.layout;
    EXPECT_EQ(vkCreateComputePipelines(device_, cache, 1, &info, nullptr, &p.pipeline), VK_SUCCESS);
    vkDestroyShaderModule(device_, module, nullptr);
    return p;
  }

  ComputePipeline MakeTrackedPipeline(const std::string& shader, uint32_t buffers, uint32_t push_bytes) {
    ComputePipeline p = MakePipeline(Shader(shader), buffers, push_bytes);
    pipelines_.push_back(p);
    return p;
  }

  void DestroyPipeline(const ComputePipeline& p) {
    vkDestroyPipeline(device_, p.pipeline, nullptr);
    vkDestroyPipelineLayout(device_, p.layout, nullptr);
    vkDestroyDescriptorSetLayout(device_, p.set_layout, nullptr);
  }

  VkDescriptorSet MakeSet(const ComputePipeline& p, const std::vector<VkDescriptorBufferInfo>& buffers) {
    if (descriptor_pool_ == VK_NULL_HANDLE) {
      VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 64};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.maxSets = 32;
      info.poolSizeCount = 1;
      info.pPoolSizes = &size;
      EXPECT_EQ(vkCreateDescriptorPool(device_, &info, nullptr, &descriptor_pool_), VK_SUCCESS);
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = descriptor_pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &p.set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
    std::vector<VkWriteDescriptorSet> writes(buffers.size(), {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (uint32_t i = 0; i < buffers.size(); ++i) {
      writes[i].dstSet = set;
      writes[i].dstBinding = i;
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &buffers[i];
    }
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
    return set;
  }

  void RecordDispatch(VkCommandBuffer cb, const ComputePipeline& p, VkDescriptorSet set,
                      const void* push, uint32_t push_bytes, uint32_t groups_x) {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    if (push_bytes > 0) vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes, push);
    vkCmdDispatch(cb, groups_x, 1, 1);
  }

  void DestroyPipelines() {
    if (device_ == VK_NULL_HANDLE) return;
    for (const ComputePipeline& p : pipelines_) DestroyPipeline(p);
    pipelines_.clear();
    if (descriptor_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
    descriptor_pool_ = VK_NULL_HANDLE;
  }

  // Everything of the device, then the device (what an application does after device loss).
  void DestroyDevice() {
    DestroyPipelines();
    for (auto& b : buffers_) {
      vkDestroyBuffer(device_, b.buffer, nullptr);
      vkFreeMemory(device_, b.memory, nullptr);
    }
    buffers_.clear();
    vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyCommandPool(device_, compute_pool_, nullptr);
    pool_ = compute_pool_ = VK_NULL_HANDLE;
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }

  std::vector<ComputePipeline> pipelines_;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
};

}  // namespace vksim::test
