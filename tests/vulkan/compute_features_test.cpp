// End-to-end tests through the loader of the Vulkan 1.2/1.3 features that change what a
// dispatch sees: buffer device addresses (GL_EXT_buffer_reference), descriptor indexing
// (partially bound bindings, variable descriptor counts, update after bind), plus pipeline
// creation feedback, the VKSIM_STATS_FILE counters, and the advertised shader features of
// issue 10 (variable pointers, integer dot products, workgroup memory; their behaviour is
// checked by tests/cases). Each feature test first enables the feature in vkCreateDevice, so
// it fails (not skips) when vksim stops advertising it.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

// --- Buffer device address ------------------------------------------------------------------

class BufferDeviceAddress : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures& core, VkPhysicalDeviceVulkan12Features& f12) override {
    core.shaderInt64 = VK_TRUE;  // bda.comp adds 64-bit addresses
    f12.bufferDeviceAddress = VK_TRUE;
  }

  VkDeviceAddress AddressOf(const Buffer& b) {
    VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    info.buffer = b.buffer;
    return vkGetBufferDeviceAddress(device_, &info);
  }

  Buffer MakeAddressableBuffer(VkDeviceSize size) {
    return MakeBuffer(size,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                          VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                      VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT);
  }
};

// (The KHR and EXT names are aliases of the same function: handle_test.cpp.)
TEST_F(BufferDeviceAddress, AddressIsTheMappedPointer) {
  Buffer b = MakeAddressableBuffer(256);
  EXPECT_EQ(AddressOf(b), reinterpret_cast<VkDeviceAddress>(b.mapped));
  VkPhysicalDeviceBufferDeviceAddressFeatures features{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES};
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features2.pNext = &features;
  vkGetPhysicalDeviceFeatures2(physical_, &features2);
  EXPECT_TRUE(features.bufferDeviceAddress);
  EXPECT_FALSE(features.bufferDeviceAddressCaptureReplay);  // addresses cannot be replayed
}

TEST_F(BufferDeviceAddress, ShaderReadsAndWritesThroughBufferReferences) {
  constexpr uint32_t kCount = 200;
  Buffer src = MakeAddressableBuffer(kCount * 4);
  Buffer dst = MakeAddressableBuffer(16 + kCount * 4);
  Buffer node = MakeAddressableBuffer(16);
  Buffer target = MakeAddressableBuffer(64);
  for (uint32_t i = 0; i < kCount; ++i) src.As<int32_t>()[i] = int32_t(i) - 50;
  const VkDeviceAddress target_address = AddressOf(target) + 8;  // into the middle of a buffer
  std::memcpy(node.As<std::byte>(), &target_address, 8);
  node.As<int32_t>()[2] = 4242;
  struct BdaPush {
    VkDeviceAddress src, dst, node;
    uint32_t count, pad;
  } push{AddressOf(src), AddressOf(dst), AddressOf(node), kCount, 0};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  Pipeline p = MakePipeline("bda.comp.spv", set_info, sizeof(push));
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cb, (kCount + 63) / 64, 1, 1);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  for (uint32_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(dst.As<int32_t>()[4 + i], (int32_t(i) - 50) * 2 + 1) << "element " << i;
  }
  EXPECT_EQ(dst.As<int32_t>()[0], 0);  // the 16 bytes before the results stay untouched
  EXPECT_EQ(target.As<int32_t>()[2], 4242);
  EXPECT_EQ(target.As<int32_t>()[0], 0);
  EXPECT_TRUE(DriverMessages().empty()) << Joined(DriverMessages());
}

// --- Descriptor indexing --------------------------------------------------------------------

class DescriptorIndexing : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    f12.descriptorBindingPartiallyBound = VK_TRUE;
    f12.descriptorBindingVariableDescriptorCount = VK_TRUE;
    f12.descriptorBindingStorageBufferUpdateAfterBind = VK_TRUE;
    f12.descriptorBindingUniformBufferUpdateAfterBind = VK_TRUE;
  }

  void TearDown() override {
    if (indexing_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, indexing_pool_, nullptr);
    Compute::TearDown();
  }

  // indexed.comp over a set whose binding 0 (a uniform buffer) and binding 1 (4 storage
  // buffers; the highest binding, so it may have a variable count) carry these flags.
  Pipeline MakeIndexedPipeline(VkDescriptorBindingFlags uniform_flags,
                               VkDescriptorBindingFlags array_flags,
                               VkDescriptorSetLayoutCreateFlags set_flags = 0) {
    VkDescriptorSetLayoutBinding bindings[2] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorBindingFlags binding_flags[2] = {uniform_flags, array_flags};
    VkDescriptorSetLayoutBindingFlagsCreateInfo flags_info{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO};
    flags_info.bindingCount = 2;
    flags_info.pBindingFlags = binding_flags;
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.pNext = &flags_info;
    set_info.flags = set_flags;
    set_info.bindingCount = 2;
    set_info.pBindings = bindings;
    return MakePipeline("indexed.comp.spv", set_info, sizeof(IndexPush));
  }

  // A set of `p`'s layout from a pool with `pool_flags`; `variable_count` > 0 adds a
  // VkDescriptorSetVariableDescriptorCountAllocateInfo.
  VkDescriptorSet AllocateSet(const Pipeline& p, VkDescriptorPoolCreateFlags pool_flags,
                              uint32_t variable_count = 0) {
    VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 8},
                                     {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2}};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = pool_flags;
    info.maxSets = 2;
    info.poolSizeCount = 2;
    info.pPoolSizes = sizes;
    EXPECT_EQ(vkCreateDescriptorPool(device_, &info, nullptr, &indexing_pool_), VK_SUCCESS);
    VkDescriptorSetVariableDescriptorCountAllocateInfo counts{
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_ALLOCATE_INFO};
    counts.descriptorSetCount = 1;
    counts.pDescriptorCounts = &variable_count;
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.pNext = variable_count > 0 ? &counts : nullptr;
    alloc.descriptorPool = indexing_pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &p.set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &set), VK_SUCCESS);
    return set;
  }

  // Writes storage buffer `b` as element `element` of the array, or `u` as the uniform.
  void WriteStorage(VkDescriptorSet set, uint32_t element, const Buffer& b) {
    Write(set, 1, element, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, b);
  }
  void WriteUniform(VkDescriptorSet set, const Buffer& u) {
    Write(set, 0, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, u);
  }

  // Records indexed.comp on bufs[index] over kCount elements.
  VkCommandBuffer Record(const Pipeline& p, VkDescriptorSet set, uint32_t index) {
    IndexPush push{index, kCount};
    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cb, (kCount + 63) / 64, 1, 1);
    vkEndCommandBuffer(cb);
    return cb;
  }

  Buffer Uniform(int32_t value) {
    Buffer u = MakeBuffer(16, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    u.As<int32_t>()[0] = value;
    return u;
  }

  static void ExpectAll(const Buffer& b, int32_t value, const char* what) {
    for (uint32_t i = 0; i < kCount; ++i) ASSERT_EQ(b.As<int32_t>()[i], value) << what << " " << i;
  }

  struct IndexPush {
    uint32_t index, count;
  };
  static constexpr uint32_t kCount = 100;
  VkDescriptorPool indexing_pool_ = VK_NULL_HANDLE;

 private:
  void Write(VkDescriptorSet set, uint32_t binding, uint32_t element, VkDescriptorType type,
             const Buffer& b) {
    VkDescriptorBufferInfo info{b.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding;
    write.dstArrayElement = element;
    write.descriptorCount = 1;
    write.descriptorType = type;
    write.pBufferInfo = &info;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  }
};

TEST_F(DescriptorIndexing, FeaturesAreAdvertised) {
  VkPhysicalDeviceDescriptorIndexingFeatures indexing{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DESCRIPTOR_INDEXING_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &indexing;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(indexing.descriptorBindingPartiallyBound);
  EXPECT_TRUE(indexing.descriptorBindingVariableDescriptorCount);
  EXPECT_TRUE(indexing.descriptorBindingStorageBufferUpdateAfterBind);
  EXPECT_TRUE(indexing.descriptorBindingUniformBufferUpdateAfterBind);
  EXPECT_TRUE(indexing.runtimeDescriptorArray);  // bindless_test.cpp
  EXPECT_TRUE(indexing.shaderStorageBufferArrayNonUniformIndexing);
  EXPECT_FALSE(indexing.descriptorBindingUpdateUnusedWhilePending);
  EXPECT_TRUE(indexing.descriptorBindingSampledImageUpdateAfterBind);  // bindless_images_test.cpp
  EXPECT_TRUE(indexing.shaderSampledImageArrayNonUniformIndexing);
  EXPECT_FALSE(indexing.shaderInputAttachmentArrayNonUniformIndexing);  // no SubpassData images
}

// --- Shader features of issue 10 (items 4 and 15): advertised with their extensions ---------

TEST_F(Compute, ShaderFeaturesAreAdvertisedWithTheirExtensions) {
  VkPhysicalDeviceWorkgroupMemoryExplicitLayoutFeaturesKHR explicit_layout{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_FEATURES_KHR};
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, &explicit_layout};
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &f13};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f11};
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(f11.variablePointersStorageBuffer);
  EXPECT_TRUE(f11.variablePointers);
  EXPECT_TRUE(f13.shaderIntegerDotProduct);
  EXPECT_TRUE(f13.shaderZeroInitializeWorkgroupMemory);
  EXPECT_TRUE(explicit_layout.workgroupMemoryExplicitLayout);
  EXPECT_TRUE(explicit_layout.workgroupMemoryExplicitLayoutScalarBlockLayout);
  EXPECT_TRUE(explicit_layout.workgroupMemoryExplicitLayout8BitAccess);
  EXPECT_TRUE(explicit_layout.workgroupMemoryExplicitLayout16BitAccess);
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, extensions.data());
  for (const char* name : {VK_KHR_VARIABLE_POINTERS_EXTENSION_NAME, VK_KHR_SHADER_INTEGER_DOT_PRODUCT_EXTENSION_NAME,
                           VK_KHR_ZERO_INITIALIZE_WORKGROUP_MEMORY_EXTENSION_NAME,
                           VK_KHR_WORKGROUP_MEMORY_EXPLICIT_LAYOUT_EXTENSION_NAME}) {
    bool found = false;
    for (const VkExtensionProperties& e : extensions) found = found || std::strcmp(e.extensionName, name) == 0;
    EXPECT_TRUE(found) << name;
  }
}

// No integer dot product is faster than the multiply-adds a shader would write: every
// "Accelerated" member is written VK_FALSE, whatever the application's struct held before.
TEST_F(Compute, IntegerDotProductPropertiesAreAllWrittenFalse) {
  VkPhysicalDeviceShaderIntegerDotProductProperties dot;
  std::memset(&dot, 0xff, sizeof dot);
  dot.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_INTEGER_DOT_PRODUCT_PROPERTIES;
  dot.pNext = nullptr;
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &dot};
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  const auto* first = &dot.integerDotProduct8BitUnsignedAccelerated;
  const auto* last = &dot.integerDotProductAccumulatingSaturating64BitMixedSignednessAccelerated;
  ASSERT_EQ(last - first + 1, 30);
  for (const VkBool32* b = first; b <= last; ++b) EXPECT_EQ(*b, VK_FALSE) << "member " << (b - first);
}

TEST_F(DescriptorIndexing, PartiallyBoundArrayUsesOnlyTheWrittenElement) {
  Pipeline p = MakeIndexedPipeline(0, VK_DESCRIPTOR_BINDING_PARTIALLY_BOUND_BIT);
  VkDescriptorSet set = AllocateSet(p, 0);
  Buffer b = MakeBuffer(kCount * 4);
  Buffer u = Uniform(7);
  WriteStorage(set, 2, b);  // elements 0, 1 and 3 are never written
  WriteUniform(set, u);
  SubmitAndWait(Record(p, set, 2));
  ExpectAll(b, 7, "bufs[2]");
}

TEST_F(DescriptorIndexing, VariableCountBindingHasTheAllocatedCount) {
  VkDescriptorSetLayoutBinding binding{1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4,
                                       VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorBindingFlags flag = VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT;
  VkDescriptorSetLayoutBindingFlagsCreateInfo flags_info{
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO};
  flags_info.bindingCount = 1;
  flags_info.pBindingFlags = &flag;
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.pNext = &flags_info;
  info.bindingCount = 1;
  info.pBindings = &binding;
  VkDescriptorSetVariableDescriptorCountLayoutSupport variable{
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_LAYOUT_SUPPORT};
  VkDescriptorSetLayoutSupport support{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_SUPPORT};
  support.pNext = &variable;
  vkGetDescriptorSetLayoutSupport(device_, &info, &support);
  EXPECT_TRUE(support.supported);
  EXPECT_GE(variable.maxVariableDescriptorCount, 4u);

  Pipeline p = MakeIndexedPipeline(0, VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT);
  VkDescriptorSet set = AllocateSet(p, 0, 3);  // three of the four
  Buffer b[3] = {MakeBuffer(kCount * 4), MakeBuffer(kCount * 4), MakeBuffer(kCount * 4)};
  Buffer u = Uniform(-3);
  for (uint32_t i = 0; i < 3; ++i) WriteStorage(set, i, b[i]);
  WriteUniform(set, u);
  SubmitAndWait(Record(p, set, 2));
  ExpectAll(b[2], -3, "bufs[2]");
  ExpectAll(b[0], 0, "bufs[0]");
}

TEST_F(DescriptorIndexing, UpdatesAfterBindingAreSeenBySubmission) {
  constexpr VkDescriptorBindingFlags kAfterBind = VK_DESCRIPTOR_BINDING_UPDATE_AFTER_BIND_BIT;
  Pipeline p = MakeIndexedPipeline(kAfterBind, kAfterBind | VK_DESCRIPTOR_BINDING_PARTIALLY_BOUND_BIT,
                                   VK_DESCRIPTOR_SET_LAYOUT_CREATE_UPDATE_AFTER_BIND_POOL_BIT);
  VkDescriptorSet set = AllocateSet(p, VK_DESCRIPTOR_POOL_CREATE_UPDATE_AFTER_BIND_BIT);
  Buffer first = MakeBuffer(kCount * 4), second = MakeBuffer(kCount * 4);
  Buffer u1 = Uniform(1), u2 = Uniform(20);
  WriteStorage(set, 0, first);
  WriteUniform(set, u1);
  VkCommandBuffer cb = Record(p, set, 0);
  // After recording, before submitting: both the storage and the uniform binding change.
  WriteStorage(set, 0, second);
  WriteUniform(set, u2);
  SubmitAndWait(cb);
  ExpectAll(second, 20, "second");
  ExpectAll(first, 0, "first");
  // The same command buffer again, after another update: it sees that one too.
  WriteStorage(set, 0, first);
  SubmitAndWait(cb);
  ExpectAll(first, 20, "first, resubmitted");
}

// --- Pipeline creation feedback -------------------------------------------------------------

TEST_F(Compute, PipelineCreationFeedbackIsFilledWhenChained) {
  VkPipelineCreationFeedback pipeline{}, stage{};
  VkPipelineCreationFeedbackCreateInfo feedback{
      VK_STRUCTURE_TYPE_PIPELINE_CREATION_FEEDBACK_CREATE_INFO};
  feedback.pPipelineCreationFeedback = &pipeline;
  feedback.pipelineStageCreationFeedbackCount = 1;
  feedback.pPipelineStageCreationFeedbacks = &stage;
  VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 2;
  set_info.pBindings = bindings;
  Pipeline p = MakePipeline("add.comp.spv", set_info, sizeof(Push), nullptr, 0, &feedback);
  ASSERT_NE(p.pipeline, VK_NULL_HANDLE);
  EXPECT_TRUE(pipeline.flags & VK_PIPELINE_CREATION_FEEDBACK_VALID_BIT);
  EXPECT_GT(pipeline.duration, 0u);
  EXPECT_TRUE(stage.flags & VK_PIPELINE_CREATION_FEEDBACK_VALID_BIT);
  EXPECT_LE(stage.duration, pipeline.duration);
  // Programs are always rebuilt: never a cache hit.
  EXPECT_FALSE(pipeline.flags & VK_PIPELINE_CREATION_FEEDBACK_APPLICATION_PIPELINE_CACHE_HIT_BIT);
}

// --- VKSIM_STATS_FILE -------------------------------------------------------------------------

// The last value of each key, as bench/side_by_side reads the file.
std::map<std::string, double> ReadStats(const std::string& path) {
  std::map<std::string, double> stats;
  std::ifstream file(path);
  for (std::string key; file >> key;) {
    double value = 0;
    if (!(file >> value)) break;
    stats[key] = value;
  }
  return stats;
}

TEST_F(Compute, StatsFileGetsProcessTotalsAtDeviceDestruction) {
  const std::string path = ::testing::TempDir() + "vksim_stats_" + std::to_string(getpid()) + ".txt";
  std::remove(path.c_str());
  setenv("VKSIM_STATS_FILE", path.c_str(), 1);
  auto dispatch = [&] {
    constexpr uint32_t kCount = 1000;
    Buffer a = MakeBuffer(kCount * 4), b = MakeBuffer(kCount * 4);
    Pipeline p = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, sizeof(Push));
    VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {a.buffer, 0, VK_WHOLE_SIZE}},
                                      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {b.buffer, 0, VK_WHOLE_SIZE}}});
    Push push{kCount, kCount, 1};
    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cb, (kCount + 63) / 64, 1, 1);
    vkEndCommandBuffer(cb);
    SubmitAndWait(cb);
    ASSERT_EQ(a.As<int32_t>()[kCount - 1], 1);
  };
  dispatch();
  std::ifstream before(path);
  EXPECT_FALSE(before.good()) << "written before any device was destroyed";
  RecreateDevice();
  std::map<std::string, double> first = ReadStats(path);
  ASSERT_EQ(first.count("warp_instructions"), 1u);
  ASSERT_EQ(first.count("lane_operations"), 1u);
  EXPECT_GT(first["warp_instructions"], 0);
  // 1000 invocations run every instruction of add.comp at least once on some lane.
  EXPECT_GE(first["lane_operations"], first["warp_instructions"]);
  EXPECT_GE(first["lane_operations"], 1000);
  dispatch();
  RecreateDevice();
  std::map<std::string, double> second = ReadStats(path);
  EXPECT_GT(second["warp_instructions"], first["warp_instructions"]);  // totals, not per device
  EXPECT_GT(second["lane_operations"], first["lane_operations"]);
  unsetenv("VKSIM_STATS_FILE");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace vksim::test
