// Host-side synchronization commands (Vulkan spec, "Synchronization and Cache Control"):
// fences, binary and timeline semaphores, events. Waits honour their timeouts exactly: a zero
// timeout polls, UINT64_MAX waits forever, and on a lost device they return
// VK_ERROR_DEVICE_LOST instead of hanging.
#include "vulkan/sync.h"

#include "vulkan/device.h"
#include "vulkan/entry_points.h"

namespace vksim::icd {

VkResult vkCreateFence(VkDevice, const VkFenceCreateInfo* pCreateInfo,
                       const VkAllocationCallbacks* pAllocator, VkFence* pFence) {
  return CreateObject<Fence>(pAllocator, pFence,
                             (pCreateInfo->flags & VK_FENCE_CREATE_SIGNALED_BIT) != 0);
}

void vkDestroyFence(VkDevice, VkFence fence, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Fence>(fence));
}

VkResult vkResetFences(VkDevice device, uint32_t fenceCount, const VkFence* pFences) {
  FromHandle<Device>(device)->ChangeSyncState([&] {
    for (uint32_t i = 0; i < fenceCount; ++i) FromHandle<Fence>(pFences[i])->signaled_ = false;
  });
  return VK_SUCCESS;
}

VkResult vkGetFenceStatus(VkDevice device, VkFence fence) {
  Device* d = FromHandle<Device>(device);
  if (d->lost()) return VK_ERROR_DEVICE_LOST;
  std::lock_guard lock(d->sync_mutex());
  return FromHandle<Fence>(fence)->signaled_ ? VK_SUCCESS : VK_NOT_READY;
}

VkResult vkWaitForFences(VkDevice device, uint32_t fenceCount, const VkFence* pFences,
                         VkBool32 waitAll, uint64_t timeout) {
  return FromHandle<Device>(device)->WaitFor(
      [&] {
        uint32_t signaled = 0;
        for (uint32_t i = 0; i < fenceCount; ++i) {
          signaled += FromHandle<Fence>(pFences[i])->signaled_ ? 1 : 0;
        }
        return waitAll ? signaled == fenceCount : signaled > 0;
      },
      timeout);
}

VkResult vkCreateSemaphore(VkDevice, const VkSemaphoreCreateInfo* pCreateInfo,
                           const VkAllocationCallbacks* pAllocator, VkSemaphore* pSemaphore) {
  const auto* type = FindInChain<VkSemaphoreTypeCreateInfo>(
      pCreateInfo->pNext, VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO);
  bool timeline = type != nullptr && type->semaphoreType == VK_SEMAPHORE_TYPE_TIMELINE;
  return CreateObject<Semaphore>(pAllocator, pSemaphore, timeline,
                                 timeline ? type->initialValue : 0);
}

void vkDestroySemaphore(VkDevice, VkSemaphore semaphore, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Semaphore>(semaphore));
}

VkResult vkGetSemaphoreCounterValue(VkDevice device, VkSemaphore semaphore, uint64_t* pValue) {
  Device* d = FromHandle<Device>(device);
  std::lock_guard lock(d->sync_mutex());
  *pValue = FromHandle<Semaphore>(semaphore)->value();
  return d->lost() ? VK_ERROR_DEVICE_LOST : VK_SUCCESS;
}

VkResult vkWaitSemaphores(VkDevice device, const VkSemaphoreWaitInfo* pWaitInfo,
                          uint64_t timeout) {
  const bool any = (pWaitInfo->flags & VK_SEMAPHORE_WAIT_ANY_BIT) != 0;
  return FromHandle<Device>(device)->WaitFor(
      [&] {
        uint32_t reached = 0;
        for (uint32_t i = 0; i < pWaitInfo->semaphoreCount; ++i) {
          reached += FromHandle<Semaphore>(pWaitInfo->pSemaphores[i])->Reached(pWaitInfo->pValues[i]);
        }
        return any ? reached > 0 : reached == pWaitInfo->semaphoreCount;
      },
      timeout);
}

VkResult vkSignalSemaphore(VkDevice device, const VkSemaphoreSignalInfo* pSignalInfo) {
  FromHandle<Device>(device)->ChangeSyncState(
      [&] { FromHandle<Semaphore>(pSignalInfo->semaphore)->Signal(pSignalInfo->value); });
  return VK_SUCCESS;
}

VkResult vkCreateEvent(VkDevice, const VkEventCreateInfo*, const VkAllocationCallbacks* pAllocator,
                       VkEvent* pEvent) {
  return CreateObject<Event>(pAllocator, pEvent);
}

void vkDestroyEvent(VkDevice, VkEvent event, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Event>(event));
}

VkResult vkGetEventStatus(VkDevice device, VkEvent event) {
  Device* d = FromHandle<Device>(device);
  if (d->lost()) return VK_ERROR_DEVICE_LOST;
  std::lock_guard lock(d->sync_mutex());
  return FromHandle<Event>(event)->set_ ? VK_EVENT_SET : VK_EVENT_RESET;
}

VkResult vkSetEvent(VkDevice device, VkEvent event) {
  FromHandle<Device>(device)->ChangeSyncState([&] { FromHandle<Event>(event)->set_ = true; });
  return VK_SUCCESS;
}

VkResult vkResetEvent(VkDevice device, VkEvent event) {
  FromHandle<Device>(device)->ChangeSyncState([&] { FromHandle<Event>(event)->set_ = false; });
  return VK_SUCCESS;
}

}  // namespace vksim::icd
