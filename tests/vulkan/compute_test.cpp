// End-to-end compute tests through the loader: dispatch with push constants over 1-D and 2-D
// grids, dispatch base, indirect dispatch, dynamic offsets, push descriptors, specialization
// constants, pipeline statistics, and device loss from a runaway shader. These need the SPIR-V
// interpreter (spirv_exec); they fail, not skip, while it is missing.
#include <cstring>
#include <numeric>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

TEST_F(Compute, VecAdd16384WithPushConstants) {
  constexpr uint32_t kCount = 16384;
  Buffer a = MakeBuffer(kCount * 4), b = MakeBuffer(kCount * 4);
  for (uint32_t i = 0; i < kCount; ++i) {
    a.As<int32_t>()[i] = int32_t(i);
    b.As<int32_t>()[i] = 3 * int32_t(i);
  }
  Pipeline p = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, sizeof(Push));
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {a.buffer, 0, VK_WHOLE_SIZE}},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {b.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
  Push push{kCount, kCount, 5};
  vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cb, kCount / 64, 1, 1);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  for (uint32_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(a.As<int32_t>()[i], 4 * int32_t(i) + 5) << "at " << i;
  }
}

TEST_F(Compute, TwoDimensionalGridAndDispatchBase) {
  constexpr uint32_t kWidth = 100, kHeight = 7, kCount = kWidth * kHeight;
  Buffer a = MakeBuffer(kCount * 4), b = MakeBuffer(kCount * 4);
  for (uint32_t i = 0; i < kCount; ++i) b.As<int32_t>()[i] = 1;
  Pipeline p = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, sizeof(Push),
                            nullptr, 0, VK_PIPELINE_CREATE_DISPATCH_BASE_BIT);
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {a.buffer, 0, VK_WHOLE_SIZE}},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {b.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
  Push push{kWidth, kCount, 0};
  vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatch(cb, 2, kHeight, 1);  // every cell once
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
  vkCmdDispatchBase(cb, 0, 3, 0, 2, 1, 1);  // row 3 once more
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      ASSERT_EQ(a.As<int32_t>()[y * kWidth + x], y == 3 ? 2 : 1) << x << "," << y;
    }
  }
}

TEST_F(Compute, IndirectDispatchAndDynamicOffsets) {
  constexpr uint32_t kHalf = 256;
  Buffer a = MakeBuffer(2 * kHalf * 4), b = MakeBuffer(2 * kHalf * 4);
  Buffer indirect = MakeBuffer(64, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  for (uint32_t i = 0; i < 2 * kHalf; ++i) b.As<int32_t>()[i] = int32_t(i);
  auto* groups = indirect.As<VkDispatchIndirectCommand>();
  groups[1] = {kHalf / 64, 1, 1};
  Pipeline p = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC}, sizeof(Push));
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, {a.buffer, 0, kHalf * 4}},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, {b.buffer, 0, kHalf * 4}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  const uint32_t offsets[2] = {kHalf * 4, 0};  // a's second half += b's first half
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 2, offsets);
  Push push{kHalf, kHalf, 0};
  vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdDispatchIndirect(cb, indirect.buffer, sizeof(VkDispatchIndirectCommand));
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  for (uint32_t i = 0; i < kHalf; ++i) {
    ASSERT_EQ(a.As<int32_t>()[i], 0) << i;
    ASSERT_EQ(a.As<int32_t>()[kHalf + i], int32_t(i)) << i;
  }
}

TEST_F(Compute, PushDescriptorsAndPipelineStatistics) {
  constexpr uint32_t kCount = 1024;
  Buffer a = MakeBuffer(kCount * 4), b = MakeBuffer(kCount * 4);
  for (uint32_t i = 0; i < kCount; ++i) b.As<int32_t>()[i] = 2;
  Pipeline p = MakePipeline("add.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, sizeof(Push),
                            nullptr, VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR);
  VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  query_info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
  query_info.queryCount = 1;
  query_info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
  VkQueryPool queries;
  ASSERT_EQ(vkCreateQueryPool(device_, &query_info, nullptr, &queries), VK_SUCCESS);
  auto push_descriptor = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
  ASSERT_NE(push_descriptor, nullptr);
  VkDescriptorBufferInfo infos[2] = {{a.buffer, 0, VK_WHOLE_SIZE}, {b.buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                    {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  for (uint32_t i = 0; i < 2; ++i) {
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  VkCommandBuffer cb = BeginCommands();
  vkCmdResetQueryPool(cb, queries, 0, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  push_descriptor(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 2, writes);
  Push push{kCount, kCount, 0};
  vkCmdPushConstants(cb, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vkCmdBeginQuery(cb, queries, 0, 0);
  vkCmdDispatch(cb, kCount / 64, 1, 1);
  vkCmdEndQuery(cb, queries, 0);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  EXPECT_EQ(a.As<int32_t>()[kCount - 1], 2);
  uint64_t invocations = 0;
  ASSERT_EQ(vkGetQueryPoolResults(device_, queries, 0, 1, 8, &invocations, 8,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
            VK_SUCCESS);
  EXPECT_EQ(invocations, kCount);
  vkDestroyQueryPool(device_, queries, nullptr);
}

TEST_F(Compute, SpecializationConstantsSetFactorAndWorkgroupSize) {
  constexpr uint32_t kCount = 96;
  Buffer d = MakeBuffer(kCount * 4);
  for (uint32_t i = 0; i < kCount; ++i) d.As<int32_t>()[i] = int32_t(i);
  const int32_t values[2] = {3, 32};
  VkSpecializationMapEntry entries[2] = {{0, 0, 4}, {1, 4, 4}};
  VkSpecializationInfo spec{2, entries, sizeof(values), values};
  Pipeline p = MakePipeline("scale.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, 0, &spec);
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {d.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, kCount / 32, 1, 1);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  for (uint32_t i = 0; i < kCount; ++i) ASSERT_EQ(d.As<int32_t>()[i], 3 * int32_t(i)) << i;
}

TEST_F(Compute, RunawayShaderLosesTheDeviceAndANewDeviceWorks) {
  // After device loss the layer still counts the fence as in use and reports its destruction.
  if (ValidationRequested()) GTEST_SKIP() << "the validation layer does not model device loss";
  Buffer d = MakeBuffer(64);
  Pipeline p = MakePipeline("spin.comp.spv", {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  VkDescriptorSet set = MakeSet(p, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, {d.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = BeginCommands();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, 1, 1, 1);
  vkEndCommandBuffer(cb);
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &fence), VK_SUCCESS);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  testing::internal::CaptureStderr();
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &submit, fence), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), VK_ERROR_DEVICE_LOST);
  EXPECT_EQ(vkQueueWaitIdle(queue_), VK_ERROR_DEVICE_LOST);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("vksim: device lost: "), std::string::npos) << err;
  // The report reaches the application's messengers too, from the queue thread, once.
  EXPECT_TRUE(DriverSaid("vksim-device-lost", "vksim: device lost: vkCmdDispatch 1x1x1"))
      << Joined(DriverMessages());
  EXPECT_TRUE(DriverSaid("vksim-device-lost", "vksim: device lost: ", true));
  EXPECT_EQ(DriverMessages().size(), 1u) << Joined(DriverMessages());
  EXPECT_EQ(vkQueueSubmit(queue_, 0, nullptr, VK_NULL_HANDLE), VK_ERROR_DEVICE_LOST);
  vkDestroyFence(device_, fence, nullptr);
  // Throw the device away (TearDown-style) and make a new one: it works.
  RecreateDevice();
  Buffer a = MakeBuffer(64);
  VkCommandBuffer fill = BeginCommands();
  vkCmdFillBuffer(fill, a.buffer, 0, VK_WHOLE_SIZE, 1);
  vkEndCommandBuffer(fill);
  SubmitAndWait(fill);
  EXPECT_EQ(a.As<uint32_t>()[0], 1u);
}

}  // namespace
}  // namespace vksim::test
