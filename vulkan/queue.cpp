// Queue submission and the queue thread (Vulkan spec, "Queue Submission", "Semaphore Waiting",
// "Semaphore Signaling"). Batches of one queue run strictly in submission order; batches of
// different queues order themselves only through semaphores, which the thread waits on under
// the device's sync lock. Once the device is lost, submitted work no longer executes and its
// fences and semaphores are no longer touched; every wait returns VK_ERROR_DEVICE_LOST instead.
#include "vulkan/queue.h"

#include "vulkan/command_buffer.h"
#include "vulkan/draw_commands.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/sync.h"

namespace vksim::icd {

Queue::Queue(Device* device, uint32_t family, uint32_t index, VkDeviceQueueCreateFlags flags)
    : device_(device), family_(family), index_(index), flags_(flags), thread_([this] { Run(); }) {}

Queue::~Queue() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_cv_.notify_all();
  thread_.join();
}

VkResult Queue::Submit(Submission submission) {
  if (device_->lost()) return VK_ERROR_DEVICE_LOST;
  // A command buffer that recorded a command vksim does not implement (unimplemented.h) would
  // run without it: the whole submission is refused before any of it runs.
  for (const Batch& batch : submission.batches) {
    for (const CommandBuffer* command_buffer : batch.command_buffers) {
      if (command_buffer->unimplemented_command().empty()) continue;
      Report(device_, MessageKind::kUnsupported,
             "vkQueueSubmit: a command buffer of the submission recorded " +
                 command_buffer->unimplemented_command() +
                 ", which vksim does not implement; nothing of the submission runs",
             ObjectOf(VK_OBJECT_TYPE_COMMAND_BUFFER, ToHandle(const_cast<CommandBuffer*>(command_buffer))));
      return VK_ERROR_FEATURE_NOT_PRESENT;
    }
  }
  {
    std::lock_guard lock(mutex_);
    pending_.push_back(std::move(submission));
  }
  work_cv_.notify_one();
  return VK_SUCCESS;
}

VkResult Queue::WaitIdle() {
  std::unique_lock lock(mutex_);
  idle_cv_.wait(lock, [this] { return pending_.empty(); });
  return device_->lost() ? VK_ERROR_DEVICE_LOST : VK_SUCCESS;
}

void Queue::Run() {
  for (;;) {
    const Submission* submission = nullptr;
    {
      std::unique_lock lock(mutex_);
      work_cv_.wait(lock, [this] { return stop_ || !pending_.empty(); });
      if (pending_.empty()) return;  // stop_ and drained
      submission = &pending_.front();  // deque: stays put while others are appended
    }
    Execute(*submission);
    {
      std::lock_guard lock(mutex_);
      pending_.pop_front();
    }
    idle_cv_.notify_all();
  }
}

void Queue::Execute(const Submission& submission) {
  for (const Batch& batch : submission.batches) {
    for (const SemaphoreOperation& wait : batch.waits) {
      // Returns early when the device is lost or being destroyed.
      device_->WaitFor([&] { return wait.semaphore->Reached(wait.value); }, UINT64_MAX);
      device_->ChangeSyncState([&] { wait.semaphore->ConsumeWait(); });
    }
    ExecutionContext context{device_, this};
    context.graphics_skips = GraphicsSkipsFromEnvironment();
    for (CommandBuffer* command_buffer : batch.command_buffers) {
      if (device_->lost() || device_->stopping()) break;
      command_buffer->Execute(context);
    }
    // After a loss every wait returns VK_ERROR_DEVICE_LOST and the application may already have
    // destroyed these objects: they are signaled only while the device lives (checked under
    // the lock that Device::Lose takes).
    device_->ChangeSyncState([&] {
      if (device_->lost()) return;
      for (const SemaphoreOperation& signal : batch.signals) signal.semaphore->Signal(signal.value);
    });
  }
  if (submission.fence != nullptr) {
    device_->ChangeSyncState([&] {
      if (!device_->lost()) submission.fence->signaled_ = true;
    });
  }
}

// --- Commands -----------------------------------------------------------------------------

namespace {

std::vector<SemaphoreOperation> Operations(uint32_t count, const VkSemaphore* semaphores,
                                           const uint64_t* values, uint32_t value_count) {
  std::vector<SemaphoreOperation> operations;
  operations.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    uint64_t value = values != nullptr && i < value_count ? values[i] : 0;
    operations.push_back({FromHandle<Semaphore>(semaphores[i]), value});
  }
  return operations;
}

}  // namespace

VkResult vkQueueSubmit(VkQueue queue, uint32_t submitCount, const VkSubmitInfo* pSubmits,
                       VkFence fence) {
  Submission submission;
  submission.fence = FromHandle<Fence>(fence);
  for (uint32_t i = 0; i < submitCount; ++i) {
    const VkSubmitInfo& info = pSubmits[i];
    const auto* timeline = FindInChain<VkTimelineSemaphoreSubmitInfo>(
        info.pNext, VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO);
    Batch batch;
    batch.waits = Operations(info.waitSemaphoreCount, info.pWaitSemaphores,
                             timeline ? timeline->pWaitSemaphoreValues : nullptr,
                             timeline ? timeline->waitSemaphoreValueCount : 0);
    batch.signals = Operations(info.signalSemaphoreCount, info.pSignalSemaphores,
                               timeline ? timeline->pSignalSemaphoreValues : nullptr,
                               timeline ? timeline->signalSemaphoreValueCount : 0);
    for (uint32_t c = 0; c < info.commandBufferCount; ++c) {
      batch.command_buffers.push_back(FromHandle<CommandBuffer>(info.pCommandBuffers[c]));
    }
    submission.batches.push_back(std::move(batch));
  }
  return FromHandle<Queue>(queue)->Submit(std::move(submission));
}

VkResult vkQueueSubmit2(VkQueue queue, uint32_t submitCount, const VkSubmitInfo2* pSubmits,
                        VkFence fence) {
  Submission submission;
  submission.fence = FromHandle<Fence>(fence);
  for (uint32_t i = 0; i < submitCount; ++i) {
    const VkSubmitInfo2& info = pSubmits[i];
    Batch batch;
    for (uint32_t w = 0; w < info.waitSemaphoreInfoCount; ++w) {
      const auto& s = info.pWaitSemaphoreInfos[w];
      batch.waits.push_back({FromHandle<Semaphore>(s.semaphore), s.value});
    }
    for (uint32_t c = 0; c < info.commandBufferInfoCount; ++c) {
      batch.command_buffers.push_back(
          FromHandle<CommandBuffer>(info.pCommandBufferInfos[c].commandBuffer));
    }
    for (uint32_t s = 0; s < info.signalSemaphoreInfoCount; ++s) {
      const auto& sig = info.pSignalSemaphoreInfos[s];
      batch.signals.push_back({FromHandle<Semaphore>(sig.semaphore), sig.value});
    }
    submission.batches.push_back(std::move(batch));
  }
  return FromHandle<Queue>(queue)->Submit(std::move(submission));
}

VkResult vkQueueWaitIdle(VkQueue queue) { return FromHandle<Queue>(queue)->WaitIdle(); }

}  // namespace vksim::icd
