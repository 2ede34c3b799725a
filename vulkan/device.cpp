// Device creation and destruction, queues lookup, wait idle, device loss, memory accounting and
// private data (Vulkan spec, "Devices", "Private Data"). Creating a device checks every
// requested extension and feature: asking for something vksim does not do fails with
// VK_ERROR_EXTENSION_NOT_PRESENT / VK_ERROR_FEATURE_NOT_PRESENT and a message naming it.
#include "vulkan/device.h"

#include <cstdio>
#include <cstring>

#include "vulkan/debug.h"
#include "vulkan/entry_points.h"
#include "vulkan/physical_device.h"
#include "vulkan/queue.h"
#include "vulkan/stats.h"

namespace vksim::icd {

void AllocationMap::Add(std::byte* base, uint64_t size) {
  std::unique_lock lock(mutex_);
  allocations_[reinterpret_cast<uint64_t>(base)] = size;
}

void AllocationMap::Remove(std::byte* base) {
  std::unique_lock lock(mutex_);
  allocations_.erase(reinterpret_cast<uint64_t>(base));
}

simt::BufferView AllocationMap::Find(uint64_t address) const {
  std::shared_lock lock(mutex_);
  auto it = allocations_.upper_bound(address);  // the first allocation above the address
  if (it == allocations_.begin()) return {};
  --it;
  if (address - it->first >= it->second) return {};
  return {reinterpret_cast<std::byte*>(it->first), it->second};
}

std::vector<simt::BufferView> AllocationMap::All() const {
  std::shared_lock lock(mutex_);
  std::vector<simt::BufferView> all;
  all.reserve(allocations_.size());
  for (const auto& [base, size] : allocations_) all.push_back({reinterpret_cast<std::byte*>(base), size});
  return all;
}

Device::Device(PhysicalDevice* physical_device, const VkDeviceCreateInfo& info,
               const VkAllocationCallbacks*)
    : physical_device_(physical_device) {
  if (info.pEnabledFeatures != nullptr) enabled_features_ = *info.pEnabledFeatures;
  if (const auto* features2 = FindInChain<VkPhysicalDeviceFeatures2>(
          info.pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2)) {
    enabled_features_ = features2->features;
  }
  for (uint32_t i = 0; i < info.queueCreateInfoCount; ++i) {
    const VkDeviceQueueCreateInfo& q = info.pQueueCreateInfos[i];
    for (uint32_t index = 0; index < q.queueCount; ++index) {
      queues_.push_back(std::make_unique<Queue>(this, q.queueFamilyIndex, index, q.flags));
    }
  }
}

Device::~Device() {
  stopping_.store(true, std::memory_order_release);
  ChangeSyncState([] {});  // wake queue threads blocked on semaphores or events
  queues_.clear();         // joins the queue threads
}

Queue* Device::GetQueue(uint32_t family, uint32_t index) const {
  for (const auto& queue : queues_) {
    if (queue->family() == family && queue->index() == index) return queue.get();
  }
  return nullptr;
}

VkResult Device::WaitIdle() {
  VkResult result = VK_SUCCESS;
  for (const auto& queue : queues_) {
    VkResult r = queue->WaitIdle();
    if (r != VK_SUCCESS) result = r;
  }
  return lost() ? VK_ERROR_DEVICE_LOST : result;
}

void Device::Lose(const std::string& report) {
  // Set under the sync lock: queue threads check it under the same lock before they touch a
  // fence or semaphore, so once a wait has returned VK_ERROR_DEVICE_LOST (and the application
  // may destroy those objects) no queue thread touches them again.
  // The report goes out before any wait can return, so the application sees why.
  if (!loss_reported_.exchange(true, std::memory_order_acq_rel)) {
    Report(this, MessageKind::kDeviceLost, "device lost: " + report, ObjectOf(VK_OBJECT_TYPE_DEVICE, ToHandle(this)));
  }
  ChangeSyncState([&] { lost_.store(true, std::memory_order_release); });
}

bool Device::ReserveMemory(VkDeviceSize size) {
  std::lock_guard lock(memory_mutex_);
  if (allocation_count_ >= kMaxMemoryAllocationCount) return false;
  if (size > physical_device_->heap_size() - allocated_bytes_) return false;
  ++allocation_count_;
  allocated_bytes_ += size;
  return true;
}

void Device::ReleaseMemory(VkDeviceSize size) {
  std::lock_guard lock(memory_mutex_);
  --allocation_count_;
  allocated_bytes_ -= size;
}

void Device::SetPrivateData(uint64_t slot, uint64_t object, uint64_t data) {
  std::lock_guard lock(private_data_mutex_);
  private_data_[{slot, object}] = data;
}

uint64_t Device::GetPrivateData(uint64_t slot, uint64_t object) {
  std::lock_guard lock(private_data_mutex_);
  auto it = private_data_.find({slot, object});
  return it == private_data_.end() ? 0 : it->second;
}

void Device::ForgetPrivateDataSlot(uint64_t slot) {
  std::lock_guard lock(private_data_mutex_);
  for (auto it = private_data_.begin(); it != private_data_.end();) {
    it = it->first.first == slot ? private_data_.erase(it) : std::next(it);
  }
}

namespace {

// Empty when the queue requests are valid (VkDeviceCreateInfo / VkDeviceQueueCreateInfo valid
// usage); otherwise what is wrong. These mistakes cost nothing to find here and would crash
// the application later (a queue it asked for comes back null), so vksim refuses the device.
std::string CheckQueueRequests(const VkDeviceCreateInfo& info) {
  if (info.queueCreateInfoCount == 0 || info.pQueueCreateInfos == nullptr) {
    return "no queues are requested (queueCreateInfoCount must be greater than 0)";
  }
  bool family_seen[kQueueFamilyCount] = {};
  for (uint32_t i = 0; i < info.queueCreateInfoCount; ++i) {
    const VkDeviceQueueCreateInfo& q = info.pQueueCreateInfos[i];
    const std::string which = "pQueueCreateInfos[" + std::to_string(i) + "]";
    if (q.queueFamilyIndex >= kQueueFamilyCount) {
      return which + ".queueFamilyIndex is " + std::to_string(q.queueFamilyIndex) +
             ", but the device has " + std::to_string(kQueueFamilyCount) + " queue families";
    }
    if (family_seen[q.queueFamilyIndex]) {
      return which + " names queue family " + std::to_string(q.queueFamilyIndex) +
             " again (each family may appear once)";
    }
    family_seen[q.queueFamilyIndex] = true;
    if (q.queueCount == 0) return which + ".queueCount is 0 (it must be at least 1)";
    if (q.queueCount > kQueuesPerFamily[q.queueFamilyIndex]) {
      return which + ".queueCount is " + std::to_string(q.queueCount) + ", but queue family " +
             std::to_string(q.queueFamilyIndex) + " has " +
             std::to_string(kQueuesPerFamily[q.queueFamilyIndex]) + " queues";
    }
    if (q.pQueuePriorities == nullptr) return which + ".pQueuePriorities is null";
    for (uint32_t p = 0; p < q.queueCount; ++p) {
      const float priority = q.pQueuePriorities[p];
      if (!(priority >= 0.0f && priority <= 1.0f)) {
        return which + ".pQueuePriorities[" + std::to_string(p) + "] is " +
               std::to_string(priority) + " (priorities lie in [0, 1])";
      }
    }
    if (q.flags & VK_DEVICE_QUEUE_CREATE_PROTECTED_BIT) {
      return which + " asks for a protected queue; vksim has no protected memory";
    }
    if (q.flags != 0) return which + ".flags has unknown bits";
  }
  return {};
}

}  // namespace

// --- Commands -----------------------------------------------------------------------------

VkResult vkCreateDevice(VkPhysicalDevice physicalDevice, const VkDeviceCreateInfo* pCreateInfo,
                        const VkAllocationCallbacks* pAllocator, VkDevice* pDevice) {
  auto* physical = FromHandle<PhysicalDevice>(physicalDevice);
  auto extensions = PhysicalDevice::DeviceExtensions();
  for (uint32_t i = 0; i < pCreateInfo->enabledExtensionCount; ++i) {
    const char* name = pCreateInfo->ppEnabledExtensionNames[i];
    bool known = false;
    for (const auto& e : extensions) known = known || std::strcmp(e.extensionName, name) == 0;
    if (!known) {
      Report(physical->instance(), MessageKind::kUnsupported,
             std::string("device extension ") + name + " is not supported");
      return VK_ERROR_EXTENSION_NOT_PRESENT;
    }
  }
  std::string missing;
  if (!physical->SupportsRequestedFeatures(*pCreateInfo, &missing)) {
    Report(physical->instance(), MessageKind::kUnsupported,
           "a requested device feature is not supported: " + missing);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if (std::string wrong = CheckQueueRequests(*pCreateInfo); !wrong.empty()) {
    Report(physical->instance(), MessageKind::kInvalidUsage, "vkCreateDevice: " + wrong);
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  auto* device = NewObject<Device>(pAllocator, VK_SYSTEM_ALLOCATION_SCOPE_DEVICE, physical,
                                   *pCreateInfo, pAllocator);
  if (device == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  *pDevice = ToHandle(device);
  return VK_SUCCESS;
}

void vkDestroyDevice(VkDevice device, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Device>(device));  // joins the queue threads first
  WriteStatsFile();  // so every dispatch of the device is counted
}

namespace {

// The queue, or null with a message saying why (the application's next use of it crashes in
// the loader, which dereferences the handle before vksim sees it).
Queue* FindQueue(const char* command, Device* device, uint32_t family, uint32_t index,
                 VkDeviceQueueCreateFlags flags) {
  Queue* queue = device->GetQueue(family, index);
  if (queue == nullptr) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": the device has no queue " + std::to_string(index) +
               " of family " + std::to_string(family) +
               " (vkCreateDevice did not ask for it); the queue returned is VK_NULL_HANDLE");
    return nullptr;
  }
  // A queue is found by vkGetDeviceQueue2 only with the flags it was created with.
  if (queue->flags() != flags) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": queue " + std::to_string(index) + " of family " +
               std::to_string(family) + " was created with other flags; the queue returned is "
               "VK_NULL_HANDLE");
    return nullptr;
  }
  return queue;
}

}  // namespace

void vkGetDeviceQueue(VkDevice device, uint32_t queueFamilyIndex, uint32_t queueIndex,
                      VkQueue* pQueue) {
  Queue* queue =
      FindQueue("vkGetDeviceQueue", FromHandle<Device>(device), queueFamilyIndex, queueIndex, 0);
  *pQueue = queue != nullptr ? ToHandle(queue) : VK_NULL_HANDLE;
}

void vkGetDeviceQueue2(VkDevice device, const VkDeviceQueueInfo2* pQueueInfo, VkQueue* pQueue) {
  Queue* queue = FindQueue("vkGetDeviceQueue2", FromHandle<Device>(device),
                           pQueueInfo->queueFamilyIndex, pQueueInfo->queueIndex, pQueueInfo->flags);
  *pQueue = queue != nullptr ? ToHandle(queue) : VK_NULL_HANDLE;
}

VkResult vkDeviceWaitIdle(VkDevice device) { return FromHandle<Device>(device)->WaitIdle(); }

void vkGetDeviceGroupPeerMemoryFeatures(VkDevice, uint32_t, uint32_t, uint32_t,
                                        VkPeerMemoryFeatureFlags* pPeerMemoryFeatures) {
  // A group of one device has no peers (the query needs two different indices); were there
  // any, device memory is host memory, which every access reaches.
  *pPeerMemoryFeatures = VK_PEER_MEMORY_FEATURE_COPY_SRC_BIT | VK_PEER_MEMORY_FEATURE_COPY_DST_BIT |
                         VK_PEER_MEMORY_FEATURE_GENERIC_SRC_BIT |
                         VK_PEER_MEMORY_FEATURE_GENERIC_DST_BIT;
}

VkResult vkCreatePrivateDataSlot(VkDevice, const VkPrivateDataSlotCreateInfo*,
                                 const VkAllocationCallbacks* pAllocator,
                                 VkPrivateDataSlot* pPrivateDataSlot) {
  // A slot is only a key; allocate one byte so that the handle is unique.
  void* key = HostAllocate(pAllocator, 1, 1, VK_SYSTEM_ALLOCATION_SCOPE_OBJECT);
  if (key == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  *pPrivateDataSlot = reinterpret_cast<VkPrivateDataSlot>(key);
  return VK_SUCCESS;
}

void vkDestroyPrivateDataSlot(VkDevice device, VkPrivateDataSlot privateDataSlot,
                              const VkAllocationCallbacks* pAllocator) {
  if (privateDataSlot == VK_NULL_HANDLE) return;
  FromHandle<Device>(device)->ForgetPrivateDataSlot(reinterpret_cast<uint64_t>(privateDataSlot));
  HostFree(pAllocator, reinterpret_cast<void*>(privateDataSlot));
}

VkResult vkSetPrivateData(VkDevice device, VkObjectType, uint64_t objectHandle,
                          VkPrivateDataSlot privateDataSlot, uint64_t data) {
  FromHandle<Device>(device)->SetPrivateData(reinterpret_cast<uint64_t>(privateDataSlot),
                                             objectHandle, data);
  return VK_SUCCESS;
}

void vkGetPrivateData(VkDevice device, VkObjectType, uint64_t objectHandle,
                      VkPrivateDataSlot privateDataSlot, uint64_t* pData) {
  *pData = FromHandle<Device>(device)->GetPrivateData(reinterpret_cast<uint64_t>(privateDataSlot),
                                                      objectHandle);
}

}  // namespace vksim::icd
