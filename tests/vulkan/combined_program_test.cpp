// Issue 4's "done when" program, as one test through the loader (and, in the _validation
// variant, under VK_LAYER_KHRONOS_validation, which must stay silent): a pipeline cache round
// trip through vkGetPipelineCacheData; a secondary command buffer holding a dispatch and an
// indirect dispatch, executed from a primary that brackets it with timestamps; that primary on
// queue A (family 0) signalling timeline value 1, and a second pass on queue B (family 1) that
// waits for value 1 and signals 2; the host waits for 2 and checks against a CPU computation.
// The buffer crosses families, so it is released on A and acquired on B (sync2 barriers).
#include <cstring>
#include <string>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

class CombinedProgram : public Compute {
 protected:
  // A compute pipeline over `shader` in `layout`, created through `cache`.
  VkPipeline CachedPipeline(const char* shader, VkPipelineLayout layout, VkPipelineCache cache) {
    std::vector<uint32_t> words = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/" + shader);
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words.size() * 4;
    module_info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateShaderModule(device_, &module_info, nullptr, &module), VK_SUCCESS);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateComputePipelines(device_, cache, 1, &info, nullptr, &pipeline), VK_SUCCESS);
    vkDestroyShaderModule(device_, module, nullptr);
    return pipeline;
  }

  static std::vector<uint8_t> CacheData(VkDevice device, VkPipelineCache cache) {
    size_t size = 0;
    EXPECT_EQ(vkGetPipelineCacheData(device, cache, &size, nullptr), VK_SUCCESS);
    std::vector<uint8_t> data(size);
    EXPECT_EQ(vkGetPipelineCacheData(device, cache, &size, data.data()), VK_SUCCESS);
    data.resize(size);
    return data;
  }
};

TEST_F(CombinedProgram, TimelineAcrossQueuesSecondaryIndirectTimestampsAndPipelineCache) {
  constexpr uint32_t kCount = 4096, kGroups = kCount / 64;
  constexpr int32_t kFactor = 3;
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  ASSERT_GT(properties.limits.timestampPeriod, 0.0f);

  Buffer a = MakeBuffer(kCount * 4), b = MakeBuffer(kCount * 4);
  Buffer indirect = MakeBuffer(sizeof(VkDispatchIndirectCommand), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  *indirect.As<VkDispatchIndirectCommand>() = {kGroups, 1, 1};
  std::vector<int32_t> expected(kCount);
  for (uint32_t i = 0; i < kCount; ++i) {
    a.As<int32_t>()[i] = int32_t(i) - 1000;
    b.As<int32_t>()[i] = int32_t(i % 97) * 5;
    // Pass 1 (queue A): a += b + 1, then a += b + 10 (indirect). Pass 2 (queue B): a *= 3.
    expected[i] = (a.As<int32_t>()[i] + 2 * b.As<int32_t>()[i] + 11) * kFactor;
  }

  // Pipeline cache round trip: build through an empty cache, read its data back (its header
  // must name this device), make a new cache from that data and build the pipeline used below
  // through it. MakePipeline supplies the layouts (and an uncached pipeline, unused).
  Pipeline add = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                               VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, sizeof(Push));
  VkPipelineCacheCreateInfo cache_info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreatePipelineCache(device_, &cache_info, nullptr, &cache), VK_SUCCESS);
  VkPipeline first = CachedPipeline("add.comp.spv", add.layout, cache);
  std::vector<uint8_t> data = CacheData(device_, cache);
  ASSERT_GE(data.size(), sizeof(VkPipelineCacheHeaderVersionOne));
  VkPipelineCacheHeaderVersionOne header;
  std::memcpy(&header, data.data(), sizeof(header));
  EXPECT_EQ(header.headerSize, 32u);
  EXPECT_EQ(header.headerVersion, VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
  EXPECT_EQ(header.vendorID, properties.vendorID);
  EXPECT_EQ(header.deviceID, properties.deviceID);
  EXPECT_EQ(std::memcmp(header.pipelineCacheUUID, properties.pipelineCacheUUID, VK_UUID_SIZE), 0);
  EXPECT_GT(data.size(), sizeof(header)) << "the cache remembered nothing of the pipeline";
  vkDestroyPipeline(device_, first, nullptr);
  vkDestroyPipelineCache(device_, cache, nullptr);
  cache_info.initialDataSize = data.size();
  cache_info.pInitialData = data.data();
  ASSERT_EQ(vkCreatePipelineCache(device_, &cache_info, nullptr, &cache), VK_SUCCESS);
  EXPECT_EQ(CacheData(device_, cache), data) << "the recreated cache lost or changed entries";
  VkPipeline cached = CachedPipeline("add.comp.spv", add.layout, cache);
  ASSERT_NE(cached, VK_NULL_HANDLE);

  // The second pass: a *= kFactor, 64 wide (specialization constants of scale.comp).
  const int32_t spec_values[2] = {kFactor, 64};
  VkSpecializationMapEntry entries[2] = {{0, 0, 4}, {1, 4, 4}};
  VkSpecializationInfo spec{2, entries, sizeof(spec_values), spec_values};
  Pipeline scale = MakePipeline("scale.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, 0, &spec);
  VkDescriptorSet add_set = MakeSet(add, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {a.buffer, 0, VK_WHOLE_SIZE}},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {b.buffer, 0, VK_WHOLE_SIZE}}});
  VkDescriptorSet scale_set = MakeSet(scale, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {a.buffer, 0, VK_WHOLE_SIZE}}});

  // Secondary: a direct dispatch, a barrier (the second pass reads what the first wrote), and an
  // indirect dispatch with other push constants.
  VkCommandBuffer secondary = BeginCommands(VK_COMMAND_BUFFER_LEVEL_SECONDARY);
  vkCmdBindPipeline(secondary, VK_PIPELINE_BIND_POINT_COMPUTE, cached);
  vkCmdBindDescriptorSets(secondary, VK_PIPELINE_BIND_POINT_COMPUTE, add.layout, 0, 1, &add_set, 0,
                          nullptr);
  Push push{kCount, kCount, 1};
  vkCmdPushConstants(secondary, add.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(secondary, kGroups, 1, 1);
  VkMemoryBarrier2 between{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  between.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  between.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT;
  between.dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  between.dstAccessMask = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT;
  VkDependencyInfo between_dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  between_dep.memoryBarrierCount = 1;
  between_dep.pMemoryBarriers = &between;
  vkCmdPipelineBarrier2(secondary, &between_dep);
  push.bias = 10;
  vkCmdPushConstants(secondary, add.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatchIndirect(secondary, indirect.buffer, 0);
  ASSERT_EQ(vkEndCommandBuffer(secondary), VK_SUCCESS);

  // Primary on queue A: timestamp, the secondary, timestamp, then release `a` to family 1.
  VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  query_info.queryCount = 2;
  VkQueryPool timestamps = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateQueryPool(device_, &query_info, nullptr, &timestamps), VK_SUCCESS);
  vkResetQueryPool(device_, timestamps, 0, 2);  // hostQueryReset: the fixture enables it
  VkCommandBuffer primary = BeginCommands();
  vkCmdWriteTimestamp2(primary, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps, 0);
  vkCmdExecuteCommands(primary, 1, &secondary);
  vkCmdWriteTimestamp2(primary, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps, 1);
  VkBufferMemoryBarrier2 ownership{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  ownership.srcQueueFamilyIndex = 0;
  ownership.dstQueueFamilyIndex = 1;
  ownership.buffer = a.buffer;
  ownership.size = VK_WHOLE_SIZE;
  VkBufferMemoryBarrier2 release = ownership;  // the destination half is ignored on release
  release.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  release.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT;
  VkDependencyInfo release_dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  release_dep.bufferMemoryBarrierCount = 1;
  release_dep.pBufferMemoryBarriers = &release;
  vkCmdPipelineBarrier2(primary, &release_dep);
  ASSERT_EQ(vkEndCommandBuffer(primary), VK_SUCCESS);

  // Queue B (family 1): acquire `a`, a *= kFactor, make it visible to the host.
  VkCommandBuffer second = BeginCommands(VK_COMMAND_BUFFER_LEVEL_PRIMARY, compute_pool_);
  VkBufferMemoryBarrier2 acquire = ownership;  // the source half is ignored on acquire
  acquire.dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  acquire.dstAccessMask = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT;
  VkDependencyInfo acquire_dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  acquire_dep.bufferMemoryBarrierCount = 1;
  acquire_dep.pBufferMemoryBarriers = &acquire;
  vkCmdPipelineBarrier2(second, &acquire_dep);
  vkCmdBindPipeline(second, VK_PIPELINE_BIND_POINT_COMPUTE, scale.pipeline);
  vkCmdBindDescriptorSets(second, VK_PIPELINE_BIND_POINT_COMPUTE, scale.layout, 0, 1, &scale_set, 0,
                          nullptr);
  vkCmdDispatch(second, kGroups, 1, 1);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo to_host_dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  to_host_dep.memoryBarrierCount = 1;
  to_host_dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(second, &to_host_dep);
  ASSERT_EQ(vkEndCommandBuffer(second), VK_SUCCESS);

  VkSemaphoreTypeCreateInfo type_info{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
  type_info.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
  VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  semaphore_info.pNext = &type_info;
  VkSemaphore timeline = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateSemaphore(device_, &semaphore_info, nullptr, &timeline), VK_SUCCESS);
  VkQueue queue_a = queue_, queue_b = VK_NULL_HANDLE;
  vkGetDeviceQueue(device_, 1, 0, &queue_b);

  // Queue A through vkQueueSubmit + VkTimelineSemaphoreSubmitInfo: signal 1.
  const uint64_t one = 1, two = 2;
  VkTimelineSemaphoreSubmitInfo timeline_a{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
  timeline_a.signalSemaphoreValueCount = 1;
  timeline_a.pSignalSemaphoreValues = &one;
  VkSubmitInfo submit_a{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit_a.pNext = &timeline_a;
  submit_a.commandBufferCount = 1;
  submit_a.pCommandBuffers = &primary;
  submit_a.signalSemaphoreCount = 1;
  submit_a.pSignalSemaphores = &timeline;
  ASSERT_EQ(vkQueueSubmit(queue_a, 1, &submit_a, VK_NULL_HANDLE), VK_SUCCESS);
  // Queue B through vkQueueSubmit2: wait for 1 before its compute work, signal 2.
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = timeline;
  wait.value = one;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;  // the acquire barrier waits too
  VkSemaphoreSubmitInfo signal = wait;
  signal.value = two;
  VkCommandBufferSubmitInfo second_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  second_info.commandBuffer = second;
  VkSubmitInfo2 submit_b{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit_b.waitSemaphoreInfoCount = 1;
  submit_b.pWaitSemaphoreInfos = &wait;
  submit_b.commandBufferInfoCount = 1;
  submit_b.pCommandBufferInfos = &second_info;
  submit_b.signalSemaphoreInfoCount = 1;
  submit_b.pSignalSemaphoreInfos = &signal;
  ASSERT_EQ(vkQueueSubmit2(queue_b, 1, &submit_b, VK_NULL_HANDLE), VK_SUCCESS);

  VkSemaphoreWaitInfo host_wait{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
  host_wait.semaphoreCount = 1;
  host_wait.pSemaphores = &timeline;
  host_wait.pValues = &two;
  ASSERT_EQ(vkWaitSemaphores(device_, &host_wait, UINT64_MAX), VK_SUCCESS);
  uint64_t value = 0;
  ASSERT_EQ(vkGetSemaphoreCounterValue(device_, timeline, &value), VK_SUCCESS);
  EXPECT_EQ(value, two);

  for (uint32_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(a.As<int32_t>()[i], expected[i]) << "at " << i;
  }
  uint64_t ticks[2] = {};
  ASSERT_EQ(vkGetQueryPoolResults(device_, timestamps, 0, 2, sizeof(ticks), ticks, 8,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
            VK_SUCCESS);
  EXPECT_GT(ticks[0], 0u);
  EXPECT_GE(ticks[1], ticks[0]);
  // The two dispatches took some time, but not more than the whole wait allowed.
  const double ns = double(ticks[1] - ticks[0]) * properties.limits.timestampPeriod;
  EXPECT_LT(ns, 30e9);

  // Both submissions are complete (value 2 came after A's 1); the wait also tells the
  // validation layer that, before the objects they used go away.
  ASSERT_EQ(vkDeviceWaitIdle(device_), VK_SUCCESS);
  vkDestroySemaphore(device_, timeline, nullptr);
  vkDestroyQueryPool(device_, timestamps, nullptr);
  vkDestroyPipeline(device_, cached, nullptr);
  vkDestroyPipelineCache(device_, cache, nullptr);
}

}  // namespace
}  // namespace vksim::test
