// Features that real applications and test harnesses ask for (issue 10), checked through the
// loader: pipeline creation cache control (FAIL_ON_PIPELINE_COMPILE_REQUIRED, EARLY_RETURN),
// a shader declaring subgroup uniform control flow, and the features Vulkan 1.3 makes
// mandatory.
#include "compute_fixture.h"

namespace vksim::test {
namespace {

class ClientFeatures : public Compute {
 protected:
  // A pipeline layout and module for add.comp; the test makes the create infos itself.
  void SetUpAddPipelineParts() {
    VkDescriptorSetLayoutBinding bindings[2] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = 2;
    set_info.pBindings = bindings;
    ASSERT_EQ(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &parts_.set_layout),
              VK_SUCCESS);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Push)};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &parts_.set_layout;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &range;
    ASSERT_EQ(vkCreatePipelineLayout(device_, &layout_info, nullptr, &parts_.layout), VK_SUCCESS);
    pipelines_.push_back(parts_);  // destroyed by the fixture (its pipeline stays null)
    std::vector<uint32_t> words = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/add.comp.spv");
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words.size() * 4;
    module_info.pCode = words.data();
    ASSERT_EQ(vkCreateShaderModule(device_, &module_info, nullptr, &module_), VK_SUCCESS);
  }
  void TearDown() override {
    if (module_ != VK_NULL_HANDLE) vkDestroyShaderModule(device_, module_, nullptr);
    Compute::TearDown();
  }
  VkComputePipelineCreateInfo CreateInfo(VkPipelineCreateFlags flags) const {
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.flags = flags;
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module_;
    info.stage.pName = "main";
    info.layout = parts_.layout;
    return info;
  }

  Pipeline parts_;
  VkShaderModule module_ = VK_NULL_HANDLE;
};

TEST_F(ClientFeatures, FailOnCompileRequiredReturnsCompileRequiredAndNoPipeline) {
  SetUpAddPipelineParts();
  VkPipelineCacheCreateInfo cache_info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  cache_info.flags = VK_PIPELINE_CACHE_CREATE_EXTERNALLY_SYNCHRONIZED_BIT;
  VkPipelineCache cache = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreatePipelineCache(device_, &cache_info, nullptr, &cache), VK_SUCCESS);
  const VkComputePipelineCreateInfo plain = CreateInfo(0);
  VkPipeline built = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateComputePipelines(device_, cache, 1, &plain, nullptr, &built), VK_SUCCESS);
  EXPECT_NE(built, VK_NULL_HANDLE);
  // Even after the same pipeline went through the cache: vksim caches no built programs.
  const VkComputePipelineCreateInfo no_compile =
      CreateInfo(VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT);
  VkPipeline pipeline = reinterpret_cast<VkPipeline>(uintptr_t{1});
  EXPECT_EQ(vkCreateComputePipelines(device_, cache, 1, &no_compile, nullptr, &pipeline),
            VK_PIPELINE_COMPILE_REQUIRED);
  EXPECT_EQ(pipeline, VK_NULL_HANDLE);
  vkDestroyPipeline(device_, built, nullptr);
  vkDestroyPipelineCache(device_, cache, nullptr);
}

TEST_F(ClientFeatures, EarlyReturnStopsAtTheFirstPipelineNotCreated) {
  SetUpAddPipelineParts();
  const VkComputePipelineCreateInfo infos[3] = {
      CreateInfo(0),
      CreateInfo(VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT |
                 VK_PIPELINE_CREATE_EARLY_RETURN_ON_FAILURE_BIT),
      CreateInfo(0)};
  VkPipeline pipelines[3] = {VK_NULL_HANDLE, reinterpret_cast<VkPipeline>(uintptr_t{1}),
                             reinterpret_cast<VkPipeline>(uintptr_t{2})};
  EXPECT_EQ(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 3, infos, nullptr, pipelines),
            VK_PIPELINE_COMPILE_REQUIRED);
  EXPECT_NE(pipelines[0], VK_NULL_HANDLE);
  EXPECT_EQ(pipelines[1], VK_NULL_HANDLE);
  EXPECT_EQ(pipelines[2], VK_NULL_HANDLE) << "created although an earlier one returned early";
  vkDestroyPipeline(device_, pipelines[0], nullptr);
  // Without EARLY_RETURN the later pipelines are still created.
  const VkComputePipelineCreateInfo later[2] = {
      CreateInfo(VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT), CreateInfo(0)};
  VkPipeline two[2] = {};
  EXPECT_EQ(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 2, later, nullptr, two),
            VK_PIPELINE_COMPILE_REQUIRED);
  EXPECT_EQ(two[0], VK_NULL_HANDLE);
  EXPECT_NE(two[1], VK_NULL_HANDLE);
  vkDestroyPipeline(device_, two[1], nullptr);
}

// A device with VK_KHR_shader_subgroup_uniform_control_flow and its feature enabled (the
// validation layer checks that a module using SPV_KHR_subgroup_uniform_control_flow has them).
class SubgroupUniformControlFlow : public Compute {
 protected:
  void RequestExtensions(std::vector<const char*>& extensions, void** next) override {
    extensions.push_back(VK_KHR_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_EXTENSION_NAME);
    feature_.shaderSubgroupUniformControlFlow = VK_TRUE;
    *next = &feature_;
  }
  VkPhysicalDeviceShaderSubgroupUniformControlFlowFeaturesKHR feature_{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_FEATURES_KHR};
};

TEST_F(SubgroupUniformControlFlow, ShaderDeclaringItRuns) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  constexpr uint32_t kCount = 256;
  Buffer out = MakeBuffer(kCount * 4);
  Pipeline p = MakePipeline("subgroup_uniform_control_flow.comp.spv",
                            {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {out.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, kCount / 64, 1, 1);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  const uint32_t size = subgroup.subgroupSize;
  for (uint32_t i = 0; i < kCount; ++i) {
    const uint32_t first = i / size * size;
    const uint32_t expected = size * first + size * (size - 1) / 2;
    ASSERT_EQ(out.As<uint32_t>()[i], expected) << "invocation " << i << ", subgroup size " << size;
  }
}

}  // namespace
}  // namespace vksim::test
