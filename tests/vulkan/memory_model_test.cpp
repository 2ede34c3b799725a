// The memory model between workgroups on different host threads (issue 10, item 12), through
// the loader: message passing (data, then a released flag; an acquire of the flag, then the
// data) and a spin lock around a plain counter, each under the Vulkan memory model and under
// the GLSL.450 one (memoryBarrier() around relaxed atomics). The executable runs with
// VKSIM_THREADS=4 (tests/vulkan/CMakeLists.txt), so workgroups run concurrently even on a
// 2-core machine. No test waits with a timeout: every wait the shaders make ends (see each
// shader's opening comment), and a lock nobody releases is ended by the watchdog.
#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

class MemoryModel : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features& f12) override {
    f12.vulkanMemoryModel = VK_TRUE;
    f12.vulkanMemoryModelDeviceScope = VK_TRUE;
  }

  VkCommandBuffer RecordDispatch(const Pipeline& p, VkDescriptorSet set, uint32_t groups) {
    VkCommandBuffer cb = BeginCommands();
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cb, groups, 1, 1);
    vkEndCommandBuffer(cb);
    return cb;
  }

  // Every workgroup checks the 64 words of the ticket before its own; none may see a wrong one.
  void RunMessagePassing(const char* shader) {
    constexpr uint32_t kGroups = 256;
    const std::vector<VkDescriptorType> types(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    Pipeline p = MakePipeline(shader, types);
    Buffer sync = MakeBuffer(4 * (1 + kGroups)), data = MakeBuffer(4 * 64 * kGroups),
           result = MakeBuffer(4 * kGroups);
    std::fill_n(sync.As<uint32_t>(), 1 + kGroups, 0u);
    std::fill_n(data.As<uint32_t>(), 64 * kGroups, 0u);
    std::fill_n(result.As<uint32_t>(), kGroups, 0u);
    VkDescriptorSet set = MakeSet(p, {{types[0], {sync.buffer, 0, VK_WHOLE_SIZE}},
                                      {types[1], {data.buffer, 0, VK_WHOLE_SIZE}},
                                      {types[2], {result.buffer, 0, VK_WHOLE_SIZE}}});
    SubmitAndWait(RecordDispatch(p, set, kGroups));
    EXPECT_EQ(sync.As<uint32_t>()[0], kGroups);  // every ticket taken once
    uint32_t observed = 0, gave_up = 0;
    for (uint32_t t = 0; t < kGroups; ++t) {
      const uint32_t r = result.As<uint32_t>()[t];
      ASSERT_EQ(r & 2u, 0u) << "ticket " << t << " acquired the flag of ticket " << t - 1
                            << " and then read data written before that flag's release wrong";
      if (r == 1u) ++observed;
      if (r == 4u) ++gave_up;
      EXPECT_TRUE(r == 1u || r == 4u) << "ticket " << t << ": " << r;
    }
    // A workgroup waits only for one that has started and waits for nothing first: on vksim
    // (a started workgroup runs to its end on its host thread) no wait gives up.
    EXPECT_EQ(gave_up, 0u) << observed << " observed";
  }

  // The counter is plain memory: only the lock keeps increments from being lost.
  void RunSpinLock(const char* shader) {
    constexpr uint32_t kGroups = 512;
    const std::vector<VkDescriptorType> types(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    Pipeline p = MakePipeline(shader, types);
    Buffer lock = MakeBuffer(4), counter = MakeBuffer(4 * (1 + kGroups));
    lock.As<uint32_t>()[0] = 0;
    std::fill_n(counter.As<uint32_t>(), 1 + kGroups, 0xffffffffu);
    counter.As<uint32_t>()[0] = 0;
    VkDescriptorSet set = MakeSet(p, {{types[0], {lock.buffer, 0, VK_WHOLE_SIZE}},
                                      {types[1], {counter.buffer, 0, VK_WHOLE_SIZE}}});
    SubmitAndWait(RecordDispatch(p, set, kGroups));
    EXPECT_EQ(lock.As<uint32_t>()[0], 0u);
    ASSERT_EQ(counter.As<uint32_t>()[0], kGroups) << "increments lost: the lock did not exclude";
    std::vector<uint32_t> order(counter.As<uint32_t>() + 1, counter.As<uint32_t>() + 1 + kGroups);
    std::sort(order.begin(), order.end());
    std::vector<uint32_t> all(kGroups);
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(order, all) << "each workgroup appends itself exactly once";
  }
};

TEST_F(MemoryModel, MessagePassingWithReleaseAndAcquireAtomics) { RunMessagePassing("message_passing_vmm.comp.spv"); }

TEST_F(MemoryModel, MessagePassingWithMemoryBarriers) { RunMessagePassing("message_passing_glsl450.comp.spv"); }

TEST_F(MemoryModel, SpinLockWithAcquireAndReleaseAtomics) { RunSpinLock("spin_lock_vmm.comp.spv"); }

TEST_F(MemoryModel, SpinLockWithMemoryBarriers) { RunSpinLock("spin_lock_glsl450.comp.spv"); }

// A lock held from the start is never released: the waiting workgroups spin until the watchdog
// loses the device after a bounded number of instructions (VKSIM_WORKGROUP_BUDGET), not a hang.
TEST_F(MemoryModel, LockNeverReleasedIsEndedByTheWatchdog) {
  if (ValidationRequested()) GTEST_SKIP() << "device loss by design";
  const std::vector<VkDescriptorType> types(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  Pipeline p = MakePipeline("spin_lock_vmm.comp.spv", types);
  Buffer lock = MakeBuffer(4), counter = MakeBuffer(4 * 17);
  lock.As<uint32_t>()[0] = 1;
  counter.As<uint32_t>()[0] = 0;
  VkDescriptorSet set = MakeSet(p, {{types[0], {lock.buffer, 0, VK_WHOLE_SIZE}},
                                    {types[1], {counter.buffer, 0, VK_WHOLE_SIZE}}});
  VkCommandBuffer cb = RecordDispatch(p, set, 16);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &fence), VK_SUCCESS);
  testing::internal::CaptureStderr();
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &submit, fence), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), VK_ERROR_DEVICE_LOST);
  const std::string report = testing::internal::GetCapturedStderr();
  EXPECT_NE(report.find("workgroup ran past its instruction budget"), std::string::npos) << report;
  EXPECT_EQ(counter.As<uint32_t>()[0], 0u);
  vkDestroyFence(device_, fence, nullptr);
}

}  // namespace
}  // namespace vksim::test
