// VkQueue: a host thread that executes submissions in order. vkQueueSubmit only appends to the
// queue's list and returns; the thread waits on the batch's semaphores, replays its command
// buffers, then signals its semaphores and the fence (Vulkan spec, "Queue Operations").
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "vulkan/object.h"

namespace vksim::icd {

class CommandBuffer;
class Device;
class Fence;
class Semaphore;

struct SemaphoreOperation {
  Semaphore* semaphore = nullptr;
  uint64_t value = 0;  // timeline value; ignored for binary semaphores
};

struct Batch {
  std::vector<SemaphoreOperation> waits;
  std::vector<CommandBuffer*> command_buffers;
  std::vector<SemaphoreOperation> signals;
};

struct Submission {
  std::vector<Batch> batches;
  Fence* fence = nullptr;
};

class Queue : public Dispatchable {
 public:
  using VkHandle = VkQueue;

  Queue(Device* device, uint32_t family, uint32_t index, VkDeviceQueueCreateFlags flags);
  ~Queue();
  Queue(const Queue&) = delete;
  Queue& operator=(const Queue&) = delete;

  Device* device() const { return device_; }
  uint32_t family() const { return family_; }
  uint32_t index() const { return index_; }
  VkDeviceQueueCreateFlags flags() const { return flags_; }

  VkResult Submit(Submission submission);
  VkResult WaitIdle();

 private:
  void Run();
  void Execute(const Submission& submission);

  Device* device_;
  uint32_t family_;
  uint32_t index_;
  VkDeviceQueueCreateFlags flags_;
  std::mutex mutex_;
  std::condition_variable work_cv_;  // a submission arrived, or stop
  std::condition_variable idle_cv_;  // a submission finished
  std::deque<Submission> pending_;   // front: executing or next; popped when done
  bool stop_ = false;
  std::thread thread_;  // last: starts after everything above is constructed
};

}  // namespace vksim::icd
