// The one handle template of the ICD: how a Vulkan handle becomes a vksim object and back, and
// how API objects are allocated with the application's VkAllocationCallbacks.
//
// Dispatchable handles (VkInstance, VkPhysicalDevice, VkDevice, VkQueue, VkCommandBuffer) point
// at a `Dispatchable` base whose first word is the loader's word: ICD_LOADER_MAGIC when we create
// the object, overwritten by the loader with its dispatch table pointer afterwards (see
// vk_icd.h). The handle points at that base sub-object, never at the derived object, so the
// layout of the derived class does not matter. Non-dispatchable handles are plain pointers to
// the object (64-bit builds only: VK_USE_64_BIT_PTR_DEFINES).
#pragma once

#include <vulkan/vk_icd.h>
#include <vulkan/vulkan.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

static_assert(VK_USE_64_BIT_PTR_DEFINES == 1, "vksim needs 64-bit handles (pointers)");

namespace vksim::icd {

struct Dispatchable {
  VK_LOADER_DATA loader_data;
  Dispatchable() { loader_data.loaderMagic = ICD_LOADER_MAGIC; }
};

// Each object class names its handle type: `using VkHandle = VkBuffer;`.
template <typename T>
concept DispatchableObject = std::is_base_of_v<Dispatchable, T>;

template <typename T>
typename T::VkHandle ToHandle(T* object) {
  if constexpr (DispatchableObject<T>) {
    return reinterpret_cast<typename T::VkHandle>(static_cast<Dispatchable*>(object));
  } else {
    return reinterpret_cast<typename T::VkHandle>(object);
  }
}

template <typename T>
T* FromHandle(typename T::VkHandle handle) {
  if (handle == VK_NULL_HANDLE) return nullptr;
  if constexpr (DispatchableObject<T>) {
    return static_cast<T*>(reinterpret_cast<Dispatchable*>(handle));
  } else {
    return reinterpret_cast<T*>(handle);
  }
}

// Host memory for API objects: the application's callbacks when given, else the C++ heap.
void* HostAllocate(const VkAllocationCallbacks* allocator, size_t size, size_t alignment,
                   VkSystemAllocationScope scope);
void HostFree(const VkAllocationCallbacks* allocator, void* memory);

// Constructs a T in memory from `allocator`; null when out of host memory.
template <typename T, typename... Args>
T* NewObject(const VkAllocationCallbacks* allocator, VkSystemAllocationScope scope,
             Args&&... args) {
  void* memory = HostAllocate(allocator, sizeof(T), alignof(T), scope);
  if (memory == nullptr) return nullptr;
  try {
    return new (memory) T(std::forward<Args>(args)...);
  } catch (...) {
    HostFree(allocator, memory);
    return nullptr;
  }
}

template <typename T>
void DeleteObject(const VkAllocationCallbacks* allocator, T* object) {
  if (object == nullptr) return;
  object->~T();
  HostFree(allocator, object);
}

// Creates the object for a vkCreate* call and stores its handle, or reports out of memory.
template <typename T, typename... Args>
VkResult CreateObject(const VkAllocationCallbacks* allocator, typename T::VkHandle* handle,
                      Args&&... args) {
  T* object = NewObject<T>(allocator, VK_SYSTEM_ALLOCATION_SCOPE_OBJECT,
                           std::forward<Args>(args)...);
  if (object == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  *handle = ToHandle(object);
  return VK_SUCCESS;
}

// Walks a const pNext chain for the structure with the given sType.
template <typename T>
const T* FindInChain(const void* next, VkStructureType type) {
  for (auto* s = static_cast<const VkBaseInStructure*>(next); s != nullptr; s = s->pNext) {
    if (s->sType == type) return reinterpret_cast<const T*>(s);
  }
  return nullptr;
}

}  // namespace vksim::icd
