// Fences, semaphores (binary and timeline) and events. Their state is guarded by the device's
// sync mutex (Device::ChangeSyncState / Device::WaitFor), so queue threads and host threads see
// one consistent order of signals and waits.
#pragma once

#include <cstdint>

#include "vulkan/object.h"

namespace vksim::icd {

class Device;

class Fence {
 public:
  using VkHandle = VkFence;
  explicit Fence(bool signaled) : signaled_(signaled) {}
  bool signaled_;  // guarded by Device::sync_mutex()
};

class Semaphore {
 public:
  using VkHandle = VkSemaphore;
  Semaphore(bool timeline, uint64_t initial_value) : timeline_(timeline), value_(initial_value) {}

  bool timeline() const { return timeline_; }
  // Under the sync mutex. A binary semaphore's value is 1 while signaled, 0 otherwise; a wait
  // consumes the signal.
  bool Reached(uint64_t value) const { return timeline_ ? value_ >= value : value_ != 0; }
  void ConsumeWait() {
    if (!timeline_) value_ = 0;
  }
  void Signal(uint64_t value) { value_ = timeline_ ? value : 1; }
  uint64_t value() const { return value_; }

 private:
  bool timeline_;
  uint64_t value_;  // guarded by Device::sync_mutex()
};

class Event {
 public:
  using VkHandle = VkEvent;
  bool set_ = false;  // guarded by Device::sync_mutex()
};

}  // namespace vksim::icd
