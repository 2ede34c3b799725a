// Host allocation for API objects through the application's VkAllocationCallbacks (Vulkan
// spec, "Memory Allocation"), falling back to the C++ heap when none were given.
#include "vulkan/object.h"

#include <cstdlib>

namespace vksim::icd {

namespace {
// Without callbacks the alignment is not known at free time, so every fallback allocation uses
// the aligned operator new with one fixed alignment that covers all our objects.
constexpr size_t kFallbackAlignment = 64;
}  // namespace

void* HostAllocate(const VkAllocationCallbacks* allocator, size_t size, size_t alignment,
                   VkSystemAllocationScope scope) {
  if (allocator != nullptr && allocator->pfnAllocation != nullptr) {
    return allocator->pfnAllocation(allocator->pUserData, size, alignment, scope);
  }
  if (alignment > kFallbackAlignment) return nullptr;
  return ::operator new(size, std::align_val_t{kFallbackAlignment}, std::nothrow);
}

void HostFree(const VkAllocationCallbacks* allocator, void* memory) {
  if (memory == nullptr) return;
  if (allocator != nullptr && allocator->pfnFree != nullptr) {
    allocator->pfnFree(allocator->pUserData, memory);
    return;
  }
  ::operator delete(memory, std::align_val_t{kFallbackAlignment});
}

}  // namespace vksim::icd
