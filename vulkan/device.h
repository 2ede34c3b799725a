// VkDevice: the queues, the device-wide synchronization state that fences, semaphores, events
// and queries wait on, memory accounting, the map of live allocations that buffer device
// addresses resolve through, private data, and the device-lost state.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <utility>
#include <vector>

#include "simt/resources.h"
#include "vulkan/object.h"

namespace vksim::icd {

class PhysicalDevice;
class Queue;

// Buffer device addresses (simt::DeviceAddressMap): a device address is the host address of
// the byte, since device memory is host memory, so the map only has to say which live
// allocation holds an address. Find returns the whole allocation, {first byte, size}: a
// PhysicalStorageBuffer pointer may point anywhere in the memory its buffer is bound to.
// Allocations register themselves for their lifetime (DeviceMemory), whether or not they were
// allocated with VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT. Find runs on the executor's worker
// threads during dispatches; a reader lock and one tree search keep it short.
class AllocationMap final : public simt::DeviceAddressMap {
 public:
  void Add(std::byte* base, uint64_t size);
  void Remove(std::byte* base);
  simt::BufferView Find(uint64_t address) const override;
  // Every live allocation, in address order (VKSIM_EXECUTOR=both snapshots them).
  std::vector<simt::BufferView> All() const;

 private:
  mutable std::shared_mutex mutex_;
  std::map<uint64_t, uint64_t> allocations_;  // host base address -> size
};

class Device : public Dispatchable {
 public:
  using VkHandle = VkDevice;

  Device(PhysicalDevice* physical_device, const VkDeviceCreateInfo& info,
         const VkAllocationCallbacks* allocator);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  PhysicalDevice* physical_device() const { return physical_device_; }
  // The Vulkan 1.0 features the application enabled (pEnabledFeatures or a chained
  // VkPhysicalDeviceFeatures2), for the rules that depend on them (a CUBE_ARRAY view needs
  // imageCubeArray).
  const VkPhysicalDeviceFeatures& enabled_features() const { return enabled_features_; }
  Queue* GetQueue(uint32_t family, uint32_t index) const;
  VkResult WaitIdle();

  // Device loss: the first report is printed as "vksim: device lost: <report>"; afterwards
  // submissions and waits return VK_ERROR_DEVICE_LOST, and nothing more executes.
  void Lose(const std::string& report);
  bool lost() const { return lost_.load(std::memory_order_acquire); }

  // One lock and condition for every host-visible synchronization state change: fences,
  // semaphores, events and query results. State changes are rare next to shader work, so one
  // condition woken for all waiters is simpler than per-object ones and as fast in practice.
  std::mutex& sync_mutex() { return sync_mutex_; }
  // Runs `change` under the lock and wakes every waiter.
  template <typename F>
  void ChangeSyncState(F&& change) {
    {
      std::lock_guard lock(sync_mutex_);
      change();
    }
    sync_cv_.notify_all();
  }
  // Waits until `ready()` (checked under the lock), the timeout passes (VK_TIMEOUT), the device
  // is lost (VK_ERROR_DEVICE_LOST) or destroyed. A zero timeout polls; UINT64_MAX waits forever.
  template <typename F>
  VkResult WaitFor(F&& ready, uint64_t timeout_ns);
  bool stopping() const { return stopping_.load(std::memory_order_acquire); }

  // Memory accounting against maxMemoryAllocationCount and the heap size.
  bool ReserveMemory(VkDeviceSize size);
  void ReleaseMemory(VkDeviceSize size);
  AllocationMap& allocations() { return allocations_; }
  const AllocationMap& allocations() const { return allocations_; }

  // VK_EXT_private_data / Vulkan 1.3 private data slots, keyed by (slot, object handle).
  void SetPrivateData(uint64_t slot, uint64_t object, uint64_t data);
  uint64_t GetPrivateData(uint64_t slot, uint64_t object);
  void ForgetPrivateDataSlot(uint64_t slot);

 private:
  PhysicalDevice* physical_device_;
  VkPhysicalDeviceFeatures enabled_features_{};
  std::vector<std::unique_ptr<Queue>> queues_;
  std::atomic<bool> lost_{false};
  std::atomic<bool> loss_reported_{false};
  std::atomic<bool> stopping_{false};
  std::mutex sync_mutex_;
  std::condition_variable sync_cv_;
  std::mutex memory_mutex_;
  uint32_t allocation_count_ = 0;
  VkDeviceSize allocated_bytes_ = 0;
  AllocationMap allocations_;
  std::mutex private_data_mutex_;
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> private_data_;

  friend class Queue;
};

template <typename F>
VkResult Device::WaitFor(F&& ready, uint64_t timeout_ns) {
  using Clock = std::chrono::steady_clock;
  std::unique_lock lock(sync_mutex_);
  auto done = [&] { return lost() || stopping() || ready(); };
  if (timeout_ns == UINT64_MAX) {
    sync_cv_.wait(lock, done);
  } else {
    // Clamp: a timeout of centuries must not overflow the clock.
    auto timeout = std::chrono::nanoseconds(std::min<uint64_t>(timeout_ns, uint64_t{1} << 62));
    if (!sync_cv_.wait_until(lock, Clock::now() + timeout, done)) return VK_TIMEOUT;
  }
  if (lost()) return VK_ERROR_DEVICE_LOST;
  return ready() ? VK_SUCCESS : VK_TIMEOUT;
}

}  // namespace vksim::icd
