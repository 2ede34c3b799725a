// No data lost, and the limits hold (issue 7, items 2-4 and 8), through the real loader:
//  - a shader writing far outside its bindings changes nothing outside the descriptor ranges,
//    not in the rest of its buffer, not in the rest of the allocation, not in other buffers;
//  - after a runaway shader loses the device, every wait returns (none hangs on work that will
//    never run), mapped memory stays readable and keeps what earlier submissions wrote, and
//    the application can free everything and make a new device;
//  - dispatching the maximum grid is stopped by the watchdog instead of running for years;
//  - allocations past maxMemoryAllocationCount or past the heap fail cleanly.
#include <cstring>

#include "robustness_fixture.h"

namespace vksim::test {
namespace {

constexpr uint8_t kGuard = 0x5a;

class Guard : public RobustnessTest {
 protected:
  // One host-visible allocation holding `buffers` buffers of `size` bytes, back to back.
  struct SharedAllocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::vector<VkBuffer> buffers;
    uint8_t* mapped = nullptr;
    VkDeviceSize size = 0;
  };
  SharedAllocation MakeSharedAllocation(uint32_t buffers, VkDeviceSize size) {
    SharedAllocation a;
    a.size = buffers * size;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = a.size;
    alloc.memoryTypeIndex = MemoryType(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &a.memory), VK_SUCCESS);
    for (uint32_t i = 0; i < buffers; ++i) {
      VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
      info.size = size;
      info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
      VkBuffer b;
      EXPECT_EQ(vkCreateBuffer(device_, &info, nullptr, &b), VK_SUCCESS);
      EXPECT_EQ(vkBindBufferMemory(device_, b, a.memory, i * size), VK_SUCCESS);
      a.buffers.push_back(b);
    }
    void* p = nullptr;
    EXPECT_EQ(vkMapMemory(device_, a.memory, 0, VK_WHOLE_SIZE, 0, &p), VK_SUCCESS);
    a.mapped = static_cast<uint8_t*>(p);
    return a;
  }
  void Free(const SharedAllocation& a) {
    for (VkBuffer b : a.buffers) vkDestroyBuffer(device_, b, nullptr);
    vkFreeMemory(device_, a.memory, nullptr);
  }
};

TEST_F(Guard, OutOfBoundsShaderChangesNothingOutsideItsDescriptorRanges) {
  // Buffers 0..3 of 4 KiB in one allocation; the shader sees 1 KiB windows of buffers 1 and 2.
  constexpr VkDeviceSize kSize = 4096, kWindow = 1024, kWindowOffset = 512;
  SharedAllocation a = MakeSharedAllocation(4, kSize);
  ComputePipeline p = MakeTrackedPipeline("oob_write.comp.spv", 2, 8);
  VkDescriptorSet set = MakeSet(p, {{a.buffers[1], kWindowOffset, kWindow}, {a.buffers[2], kWindowOffset, kWindow}});
  struct Push {
    int32_t offset, stride;
  };
  // Strides and offsets that land before, inside and far past the window.
  const Push pushes[] = {{-300, 1}, {200, 1}, {0, 97}, {-2000000, 4001}, {1 << 28, 1}, {-7, -13}};
  for (const Push& push : pushes) {
    std::memset(a.mapped, kGuard, a.size);
    VkCommandBuffer cb = BeginCommands();
    RecordDispatch(cb, p, set, &push, sizeof(push), 4);
    vkEndCommandBuffer(cb);
    SubmitAndWait(cb);
    const uint8_t* in_window[2] = {a.mapped + kSize + kWindowOffset, a.mapped + 2 * kSize + kWindowOffset};
    size_t changed_outside = 0, first = 0;
    for (size_t i = 0; i < a.size; ++i) {
      const uint8_t* q = a.mapped + i;
      const bool inside = (q >= in_window[0] && q < in_window[0] + kWindow) ||
                          (q >= in_window[1] && q < in_window[1] + kWindow);
      if (!inside && *q != kGuard && changed_outside++ == 0) first = i;
    }
    EXPECT_EQ(changed_outside, 0u) << "push {" << push.offset << ", " << push.stride
                                   << "}: first changed byte at allocation offset " << first;
    // Binding 1 (the window of buffer 2) got one word per invocation: 256 invocations, all
    // inside its 256 words. Out-of-bounds loads read zero, so each is 1 + what was loaded.
    uint32_t word;
    std::memcpy(&word, in_window[1], 4);
    EXPECT_NE(word, 0x5a5a5a5au) << "the in-bounds store of binding 1 was lost";
  }
  Free(a);
}

class DeviceLoss : public RobustnessTest {
 protected:
  // With `destroy_right_after_the_wait` the fence is destroyed as soon as vkWaitForFences has
  // returned VK_ERROR_DEVICE_LOST, which the application may do.
  void RunMaximumGrid(bool destroy_right_after_the_wait);
};

TEST_F(DeviceLoss, EveryWaitReturnsAndMappedMemoryKeepsEarlierResults) {
  if (ValidationRequested()) GTEST_SKIP() << "the validation layer does not model device loss";
  Buffer before = MakeBuffer(4096);
  Buffer spin_data = MakeBuffer(64);
  Buffer after = MakeBuffer(4096);
  std::memset(after.mapped, kGuard, 4096);
  ComputePipeline spin = MakeTrackedPipeline("spin.comp.spv", 1, 0);
  VkDescriptorSet set = MakeSet(spin, {{spin_data.buffer, 0, VK_WHOLE_SIZE}});

  // An ordinary submission first: its results must survive the loss.
  VkCommandBuffer fill = BeginCommands();
  vkCmdFillBuffer(fill, before.buffer, 0, VK_WHOLE_SIZE, 0x11223344u);
  vkEndCommandBuffer(fill);
  SubmitAndWait(fill);

  VkCommandBuffer runaway = BeginCommands();
  RecordDispatch(runaway, spin, set, nullptr, 0, 1);
  vkEndCommandBuffer(runaway);
  VkCommandBuffer later = BeginCommands();
  vkCmdFillBuffer(later, after.buffer, 0, VK_WHOLE_SIZE, 7u);
  vkEndCommandBuffer(later);

  VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore;
  ASSERT_EQ(vkCreateSemaphore(device_, &semaphore_info, nullptr, &semaphore), VK_SUCCESS);
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence runaway_fence, queued_fence, other_queue_fence;
  ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &runaway_fence), VK_SUCCESS);
  ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &queued_fence), VK_SUCCESS);
  ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &other_queue_fence), VK_SUCCESS);

  testing::internal::CaptureStderr();
  // The runaway dispatch signals a semaphore that another queue waits on; behind it on the same
  // queue, more work. Neither the queued work nor the waiting queue can ever run normally.
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &runaway;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &semaphore;
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &submit, runaway_fence), VK_SUCCESS);
  VkSubmitInfo queued{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  queued.commandBufferCount = 1;
  queued.pCommandBuffers = &later;
  const VkResult queued_submit = vkQueueSubmit(queue_, 1, &queued, queued_fence);
  EXPECT_TRUE(queued_submit == VK_SUCCESS || queued_submit == VK_ERROR_DEVICE_LOST) << queued_submit;
  VkQueue other_queue;
  vkGetDeviceQueue(device_, 0, 1, &other_queue);
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo waiting{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  waiting.waitSemaphoreCount = 1;
  waiting.pWaitSemaphores = &semaphore;
  waiting.pWaitDstStageMask = &stage;
  const VkResult waiting_submit = vkQueueSubmit(other_queue, 1, &waiting, other_queue_fence);
  EXPECT_TRUE(waiting_submit == VK_SUCCESS || waiting_submit == VK_ERROR_DEVICE_LOST) << waiting_submit;

  // Every wait returns, without a timeout: the runaway stops after a bounded number of
  // instructions (the watchdog's budgets), so a hang here is the bug, whatever the machine's speed.
  constexpr uint64_t kTimeout = UINT64_MAX;
  EXPECT_EQ(vkWaitForFences(device_, 1, &runaway_fence, VK_TRUE, kTimeout), VK_ERROR_DEVICE_LOST);
  if (queued_submit == VK_SUCCESS) {
    EXPECT_EQ(vkWaitForFences(device_, 1, &queued_fence, VK_TRUE, kTimeout), VK_ERROR_DEVICE_LOST);
  }
  if (waiting_submit == VK_SUCCESS) {
    EXPECT_EQ(vkWaitForFences(device_, 1, &other_queue_fence, VK_TRUE, kTimeout), VK_ERROR_DEVICE_LOST);
  }
  EXPECT_EQ(vkQueueWaitIdle(other_queue), VK_ERROR_DEVICE_LOST);
  EXPECT_EQ(vkDeviceWaitIdle(device_), VK_ERROR_DEVICE_LOST);
  const std::string report = testing::internal::GetCapturedStderr();
  EXPECT_NE(report.find("vksim: device lost: "), std::string::npos) << report;
  EXPECT_NE(report.find("instruction budget"), std::string::npos) << report;

  // Mapped memory is still there: what completed before the loss is intact, and the rest reads.
  for (uint32_t i = 0; i < 1024; ++i) ASSERT_EQ(before.As<uint32_t>()[i], 0x11223344u) << i;
  uint32_t sum = 0;
  for (uint32_t i = 0; i < 1024; ++i) sum += after.As<uint32_t>()[i];
  EXPECT_TRUE(sum == 1024u * 0x5a5a5a5au || sum == 1024u * 7u) << "half-filled buffer: " << sum;
  // Mapping again still works, and gives the same bytes.
  void* again = nullptr;
  EXPECT_EQ(vkMapMemory(device_, before.memory, 0, VK_WHOLE_SIZE, 0, &again), VK_SUCCESS);
  if (again != nullptr) {
    EXPECT_EQ(static_cast<uint32_t*>(again)[5], 0x11223344u);
  }

  vkDestroyFence(device_, runaway_fence, nullptr);
  vkDestroyFence(device_, queued_fence, nullptr);
  vkDestroyFence(device_, other_queue_fence, nullptr);
  vkDestroySemaphore(device_, semaphore, nullptr);
  DestroyDevice();
  CreateDevice();
  Buffer fresh = MakeBuffer(64);
  VkCommandBuffer cb = BeginCommands();
  vkCmdFillBuffer(cb, fresh.buffer, 0, VK_WHOLE_SIZE, 9u);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  EXPECT_EQ(fresh.As<uint32_t>()[15], 9u);
}

TEST_F(DeviceLoss, MaximumGridIsStoppedByTheWatchdog) {
  if (ValidationRequested()) GTEST_SKIP() << "device loss by design";
  RunMaximumGrid(false);
}

// FINDINGS.md F9: after a wait returns VK_ERROR_DEVICE_LOST the queue thread still signals the
// submission's fence (queue.cpp Queue::Execute), so destroying the fence then is a
// heap-use-after-free in the driver (ASan). Enable once fixed.
TEST_F(DeviceLoss, FenceDestroyedRightAfterALostWaitIsNotTouched) {
  RunMaximumGrid(true);
}

void DeviceLoss::RunMaximumGrid(bool destroy_right_after_the_wait) {
  // 65535^3 workgroups of a few instructions: ~10^15 instructions, stopped by the budget
  // (VKSIM_INSTRUCTION_BUDGET in this test's environment) after a bounded number of instructions.
  Buffer d = MakeBuffer(64);
  ComputePipeline p = MakeTrackedPipeline("add_constant.comp.spv", 1, 4);
  VkDescriptorSet set = MakeSet(p, {{d.buffer, 0, VK_WHOLE_SIZE}});
  VkCommandBuffer cb = BeginCommands();
  const uint32_t slot = 0;
  RecordDispatch(cb, p, set, &slot, 4, 1);
  vkCmdDispatch(cb, 65535, 65535, 65535);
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
  const std::string report = testing::internal::GetCapturedStderr();
  EXPECT_NE(report.find("instruction budget"), std::string::npos) << report;
  // The wait returned; the fence may be destroyed now. Waiting for the queue first keeps this
  // test clear of FINDINGS.md F9 (see the DISABLED_ test below).
  if (!destroy_right_after_the_wait) vkQueueWaitIdle(queue_);
  vkDestroyFence(device_, fence, nullptr);
}

class Limits : public RobustnessTest {};

TEST_F(Limits, AllocationCountLimitFailsCleanlyAndRecovers) {
  if (ValidationRequested()) GTEST_SKIP() << "exceeding maxMemoryAllocationCount is invalid usage";
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  const uint32_t limit = properties.limits.maxMemoryAllocationCount;
  ASSERT_LE(limit, 1u << 16) << "too many to try";
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = 64;
  alloc.memoryTypeIndex = 0;
  std::vector<VkDeviceMemory> memories;
  VkResult last = VK_SUCCESS;
  for (uint32_t i = 0; i <= limit && last == VK_SUCCESS; ++i) {
    VkDeviceMemory m = VK_NULL_HANDLE;
    last = vkAllocateMemory(device_, &alloc, nullptr, &m);
    if (last == VK_SUCCESS) memories.push_back(m);
  }
  EXPECT_EQ(memories.size(), limit) << "allocations that succeeded";
  EXPECT_TRUE(last == VK_ERROR_OUT_OF_DEVICE_MEMORY || last == VK_ERROR_TOO_MANY_OBJECTS) << last;
  vkFreeMemory(device_, memories.back(), nullptr);
  memories.pop_back();
  VkDeviceMemory m = VK_NULL_HANDLE;
  EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &m), VK_SUCCESS) << "freeing one makes room";
  memories.push_back(m);
  for (VkDeviceMemory memory : memories) vkFreeMemory(device_, memory, nullptr);
}

TEST_F(Limits, AllocationsAddingUpPastTheHeapFail) {
  if (ValidationRequested()) GTEST_SKIP() << "allocating past the heap warns in the layer";
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  const VkDeviceSize heap = memory.memoryHeaps[0].size;
  // Each allocation fits on its own; together they do not. (Pages are never touched.)
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = heap / 2 + 4096;
  alloc.memoryTypeIndex = 0;
  VkDeviceMemory first = VK_NULL_HANDLE, second = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &first), VK_SUCCESS);
  EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &second), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  vkFreeMemory(device_, first, nullptr);
  EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &second), VK_SUCCESS) << "the heap came back";
  vkFreeMemory(device_, second, nullptr);
}

}  // namespace
}  // namespace vksim::test
