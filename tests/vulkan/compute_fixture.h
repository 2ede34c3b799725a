// The fixture of the end-to-end compute tests: LoaderTest plus compute pipelines over the test
// shaders (VKSIM_TEST_SHADER_DIR), descriptor sets, and starting over with a new device.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "loader_fixture.h"

namespace vksim::test {

class Compute : public LoaderTest {
 protected:
  struct Pipeline {
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
  };

  void TearDown() override {
    for (auto& p : pipelines_) {
      vkDestroyPipeline(device_, p.pipeline, nullptr);
      vkDestroyPipelineLayout(device_, p.layout, nullptr);
      vkDestroyDescriptorSetLayout(device_, p.set_layout, nullptr);
    }
    if (descriptor_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
    LoaderTest::TearDown();
  }

  // A compute pipeline over `shader` whose set 0 holds `types` at bindings 0..n-1.
  Pipeline MakePipeline(const char* shader, std::vector<VkDescriptorType> types,
                        uint32_t push_bytes = 0, const VkSpecializationInfo* spec = nullptr,
                        VkDescriptorSetLayoutCreateFlags set_flags = 0,
                        VkPipelineCreateFlags pipeline_flags = 0) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < types.size(); ++i) {
      bindings.push_back({i, types[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    }
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.flags = set_flags;
    set_info.bindingCount = static_cast<uint32_t>(bindings.size());
    set_info.pBindings = bindings.data();
    return MakePipeline(shader, set_info, push_bytes, spec, pipeline_flags);
  }

  // A compute pipeline over `shader` with one set of layout `set_info`; `pipeline_next` is
  // chained into VkComputePipelineCreateInfo.
  Pipeline MakePipeline(const char* shader, const VkDescriptorSetLayoutCreateInfo& set_info,
                        uint32_t push_bytes = 0, const VkSpecializationInfo* spec = nullptr,
                        VkPipelineCreateFlags pipeline_flags = 0,
                        const void* pipeline_next = nullptr) {
    Pipeline p;
    EXPECT_EQ(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &p.set_layout), VK_SUCCESS);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &p.set_layout;
    layout_info.pushConstantRangeCount = push_bytes > 0 ? 1 : 0;
    layout_info.pPushConstantRanges = &range;
    EXPECT_EQ(vkCreatePipelineLayout(device_, &layout_info, nullptr, &p.layout), VK_SUCCESS);
    std::vector<uint32_t> words = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/" + shader);
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words.size() * 4;
    module_info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateShaderModule(device_, &module_info, nullptr, &module), VK_SUCCESS);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.pNext = pipeline_next;
    info.flags = pipeline_flags;
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = spec;
    info.layout = p.layout;
    EXPECT_EQ(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &p.pipeline),
              VK_SUCCESS);
    vkDestroyShaderModule(device_, module, nullptr);
    pipelines_.push_back(p);
    return p;
  }

  VkDescriptorSet MakeSet(const Pipeline& p, std::vector<std::pair<VkDescriptorType, VkDescriptorBufferInfo>> writes) {
    if (descriptor_pool_ == VK_NULL_HANDLE) {
      VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16},
                                       {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, 16}};
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      info.maxSets = 8;
      info.poolSizeCount = 2;
      info.pPoolSizes = sizes;
      EXPECT_EQ(vkCreateDescriptorPool(device_, &info, nullptr, &descriptor_pool_), VK_SUCCESS);
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = descriptor_pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &p.set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
    std::vector<VkWriteDescriptorSet> w(writes.size(), {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (uint32_t i = 0; i < writes.size(); ++i) {
      w[i].dstSet = set;
      w[i].dstBinding = i;
      w[i].descriptorCount = 1;
      w[i].descriptorType = writes[i].first;
      w[i].pBufferInfo = &writes[i].second;
    }
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(w.size()), w.data(), 0, nullptr);
    return set;
  }

  struct Push {
    uint32_t width, count;
    int32_t bias;
  };

  // Destroys the device and everything of it the fixture made, and creates a new one.
  void RecreateDevice() {
    for (auto& pipeline : pipelines_) {
      vkDestroyPipeline(device_, pipeline.pipeline, nullptr);
      vkDestroyPipelineLayout(device_, pipeline.layout, nullptr);
      vkDestroyDescriptorSetLayout(device_, pipeline.set_layout, nullptr);
    }
    pipelines_.clear();
    if (descriptor_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
    descriptor_pool_ = VK_NULL_HANDLE;
    for (auto& b : buffers_) {
      vkDestroyBuffer(device_, b.buffer, nullptr);
      vkFreeMemory(device_, b.memory, nullptr);
    }
    buffers_.clear();
    vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyCommandPool(device_, compute_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    CreateDevice();
  }

  std::vector<Pipeline> pipelines_;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
};

}  // namespace vksim::test
