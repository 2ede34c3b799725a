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
  void RequestExtensions(std::vector<const char*>& extensions, VkPhysicalDeviceVulkan13Features&,
                         void** next) override {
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


// --- Inline uniform blocks (Vulkan 1.3 inlineUniformBlock) -----------------------------------

struct ParamsBlock {  // std140 layout of Params in inline_uniform.comp
  uint32_t scale, offset, pad[2];
  uint32_t table[4];
};

class InlineUniformBlocks : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    f12.descriptorBindingStorageBufferUpdateAfterBind = VK_TRUE;
  }
  void RequestExtensions(std::vector<const char*>&, VkPhysicalDeviceVulkan13Features& f13,
                         void**) override {
    f13.inlineUniformBlock = VK_TRUE;
    f13.descriptorBindingInlineUniformBlockUpdateAfterBind = VK_TRUE;
  }
  void TearDown() override {
    if (template_ != VK_NULL_HANDLE) vkDestroyDescriptorUpdateTemplate(device_, template_, nullptr);
    if (inline_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, inline_pool_, nullptr);
    Compute::TearDown();
  }

  // Binding 0: Params (32 bytes), 1: the output buffer, 2: Bias (16 bytes), all update-after-bind.
  Pipeline MakeInlinePipeline() {
    VkDescriptorSetLayoutBinding bindings[3] = {
        {0, VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK, sizeof(ParamsBlock), VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK, 16, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorBindingFlags flags[3] = {VK_DESCRIPTOR_BINDING_UPDATE_AFTER_BIND_BIT,
                                         VK_DESCRIPTOR_BINDING_UPDATE_AFTER_BIND_BIT,
                                         VK_DESCRIPTOR_BINDING_UPDATE_AFTER_BIND_BIT};
    VkDescriptorSetLayoutBindingFlagsCreateInfo binding_flags{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO};
    binding_flags.bindingCount = 3;
    binding_flags.pBindingFlags = flags;
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.pNext = &binding_flags;
    set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_UPDATE_AFTER_BIND_POOL_BIT;
    set_info.bindingCount = 3;
    set_info.pBindings = bindings;
    return MakePipeline("inline_uniform.comp.spv", set_info);
  }

  VkDescriptorSet AllocateSet(const Pipeline& p) {
    if (inline_pool_ == VK_NULL_HANDLE) {
      VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK, 4 * 48},
                                       {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4}};
      VkDescriptorPoolInlineUniformBlockCreateInfo inline_info{
          VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_INLINE_UNIFORM_BLOCK_CREATE_INFO};
      inline_info.maxInlineUniformBlockBindings = 8;
      VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, &inline_info};
      info.flags = VK_DESCRIPTOR_POOL_CREATE_UPDATE_AFTER_BIND_BIT;
      info.maxSets = 4;
      info.poolSizeCount = 2;
      info.pPoolSizes = sizes;
      EXPECT_EQ(vkCreateDescriptorPool(device_, &info, nullptr, &inline_pool_), VK_SUCCESS);
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = inline_pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &p.set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
    return set;
  }

  // Writes `size` bytes at byte `offset` of inline binding `binding`.
  void WriteInline(VkDescriptorSet set, uint32_t binding, uint32_t offset, uint32_t size,
                   const void* data) {
    VkWriteDescriptorSetInlineUniformBlock block{
        VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_INLINE_UNIFORM_BLOCK};
    block.dataSize = size;
    block.pData = data;
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, &block};
    write.dstSet = set;
    write.dstBinding = binding;
    write.dstArrayElement = offset;
    write.descriptorCount = size;
    write.descriptorType = VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  }

  void WriteOutput(VkDescriptorSet set, const Buffer& out) {
    VkDescriptorBufferInfo info{out.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = 1;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  }

  // Records a dispatch of kCount invocations with `set`; `before_submit` runs between recording
  // and submission (updates after bind).
  template <typename F>
  void Run(const Pipeline& p, VkDescriptorSet set, F&& before_submit) {
    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cb, kCount / 64, 1, 1);
    vkEndCommandBuffer(cb);
    before_submit();
    SubmitAndWait(cb);
  }

  static void Expect(const Buffer& out, const ParamsBlock& params, uint32_t bias) {
    for (uint32_t i = 0; i < kCount; ++i) {
      const uint32_t expected = i * params.scale + params.offset + params.table[i % 4] + bias;
      ASSERT_EQ(out.As<uint32_t>()[i], expected) << "invocation " << i;
    }
  }

  static constexpr uint32_t kCount = 128;
  VkDescriptorPool inline_pool_ = VK_NULL_HANDLE;
  VkDescriptorUpdateTemplate template_ = VK_NULL_HANDLE;
};

TEST_F(InlineUniformBlocks, AreAdvertisedWithTheirLimits) {
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(f13.inlineUniformBlock);
  EXPECT_TRUE(f13.descriptorBindingInlineUniformBlockUpdateAfterBind);
  VkPhysicalDeviceInlineUniformBlockProperties limits{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_INLINE_UNIFORM_BLOCK_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &limits};
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  EXPECT_GE(limits.maxInlineUniformBlockSize, 256u);  // the spec's minimums
  EXPECT_GE(limits.maxPerStageDescriptorInlineUniformBlocks, 4u);
  EXPECT_GE(limits.maxDescriptorSetUpdateAfterBindInlineUniformBlocks, 4u);
}

TEST_F(InlineUniformBlocks, WritesAtByteOffsetsReachTheShader) {
  Pipeline p = MakeInlinePipeline();
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  Buffer out = MakeBuffer(kCount * 4);
  VkDescriptorSet set = AllocateSet(p);
  WriteOutput(set, out);
  const ParamsBlock params{7, 1000, {0, 0}, {1, 20, 300, 4000}};
  // Two writes: scale and offset (bytes 0..7), then the table (bytes 16..31).
  WriteInline(set, 0, 0, 8, &params);
  WriteInline(set, 0, 16, 16, params.table);
  const uint32_t bias[4] = {50000, 0, 0, 0};
  WriteInline(set, 2, 0, 16, bias);
  Run(p, set, [] {});
  Expect(out, params, 50000);
}

TEST_F(InlineUniformBlocks, CopiesAndTemplatesMoveBytes) {
  Pipeline p = MakeInlinePipeline();
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  Buffer out = MakeBuffer(kCount * 4);
  VkDescriptorSet source = AllocateSet(p), set = AllocateSet(p);
  const ParamsBlock params{3, 5, {0, 0}, {10, 11, 12, 13}};
  WriteInline(source, 0, 0, sizeof(params), &params);
  WriteOutput(set, out);
  // A copy of the whole Params block, and a template that writes Bias from the middle of a
  // larger application structure.
  VkCopyDescriptorSet copy{VK_STRUCTURE_TYPE_COPY_DESCRIPTOR_SET};
  copy.srcSet = source;
  copy.srcBinding = 0;
  copy.dstSet = set;
  copy.dstBinding = 0;
  copy.descriptorCount = sizeof(ParamsBlock);
  vkUpdateDescriptorSets(device_, 0, nullptr, 1, &copy);
  struct AppData {
    uint32_t unrelated[3];
    uint32_t bias[4];
  } data{{9, 9, 9}, {777, 0, 0, 0}};
  VkDescriptorUpdateTemplateEntry entry{2, 0, 16, VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK,
                                        offsetof(AppData, bias), 0};
  VkDescriptorUpdateTemplateCreateInfo template_info{
      VK_STRUCTURE_TYPE_DESCRIPTOR_UPDATE_TEMPLATE_CREATE_INFO};
  template_info.descriptorUpdateEntryCount = 1;
  template_info.pDescriptorUpdateEntries = &entry;
  template_info.templateType = VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_DESCRIPTOR_SET;
  template_info.descriptorSetLayout = p.set_layout;
  ASSERT_EQ(vkCreateDescriptorUpdateTemplate(device_, &template_info, nullptr, &template_),
            VK_SUCCESS);
  vkUpdateDescriptorSetWithTemplate(device_, set, template_, &data);
  Run(p, set, [] {});
  Expect(out, params, 777);
}

TEST_F(InlineUniformBlocks, UpdatesAfterBindingAreSeenBySubmission) {
  Pipeline p = MakeInlinePipeline();
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  Buffer out = MakeBuffer(kCount * 4);
  VkDescriptorSet set = AllocateSet(p);
  WriteOutput(set, out);
  ParamsBlock params{1, 0, {0, 0}, {0, 0, 0, 0}};
  WriteInline(set, 0, 0, sizeof(params), &params);
  const uint32_t bias[4] = {0, 0, 0, 0};
  WriteInline(set, 2, 0, 16, bias);
  ParamsBlock later{9, 2, {0, 0}, {4, 3, 2, 1}};
  Run(p, set, [&] { WriteInline(set, 0, 0, sizeof(later), &later); });
  Expect(out, later, 0);
}

// --- subgroupBroadcastDynamicId (Vulkan 1.2, mandatory) ---------------------------------------

class BroadcastDynamicId : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    f12.subgroupBroadcastDynamicId = VK_TRUE;
  }
};

TEST_F(BroadcastDynamicId, BroadcastFromALaneChosenAtRunTime) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  const uint32_t size = subgroup.subgroupSize;
  constexpr uint32_t kCount = 256;
  Buffer out = MakeBuffer(kCount * 4);
  Pipeline p = MakePipeline("broadcast_dynamic.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, 4);
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {out.buffer, 0, VK_WHOLE_SIZE}}});
  for (const uint32_t lane : {0u, 3u, size - 1}) {
    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &lane);
    vkCmdDispatch(cb, kCount / 64, 1, 1);
    vkEndCommandBuffer(cb);
    SubmitAndWait(cb);
    for (uint32_t i = 0; i < kCount; ++i) {
      const uint32_t source = i / size * size + lane % size;
      ASSERT_EQ(out.As<uint32_t>()[i], 3 * source) << "invocation " << i << ", lane " << lane;
    }
  }
}

}  // namespace
}  // namespace vksim::test
