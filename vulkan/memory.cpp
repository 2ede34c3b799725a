// Device memory allocation and host mapping (Vulkan spec, "Device Memory"). Blocks come from
// mmap: page aligned (far above minMemoryMapAlignment), zero filled lazily by the OS, and
// returned to it on free. Both memory types are host coherent, so flush and invalidate have
// nothing to do. Limits are honoured: past maxMemoryAllocationCount or the heap size an
// allocation fails with VK_ERROR_OUT_OF_DEVICE_MEMORY. Every live allocation is in its device's
// AllocationMap, which buffer device addresses resolve through.
#include "vulkan/memory.h"

#include <sys/mman.h>

#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {

DeviceMemory::DeviceMemory(Device* device, VkDeviceSize size, uint32_t type_index)
    : device_(device), size_(size), type_index_(type_index) {
  if (!device_->ReserveMemory(size)) return;
  mapped_size_ = size == 0 ? 1 : size;
  void* block = mmap(nullptr, mapped_size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                     -1, 0);
  if (block == MAP_FAILED) {
    device_->ReleaseMemory(size);
    mapped_size_ = 0;
    return;
  }
  data_ = static_cast<std::byte*>(block);
  device_->allocations().Add(data_, size_);
}

DeviceMemory::~DeviceMemory() {
  if (data_ == nullptr) return;
  device_->allocations().Remove(data_);  // before the pages go back to the OS
  munmap(data_, mapped_size_);
  device_->ReleaseMemory(size_);
}

VkResult vkAllocateMemory(VkDevice device, const VkMemoryAllocateInfo* pAllocateInfo,
                          const VkAllocationCallbacks* pAllocator, VkDeviceMemory* pMemory) {
  Device* d = FromHandle<Device>(device);
  if (pAllocateInfo->memoryTypeIndex >= kMemoryTypeCount) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  // VkMemoryDedicatedAllocateInfo and VkMemoryAllocateFlagsInfo need nothing: every allocation
  // is its own block already.
  auto* memory = NewObject<DeviceMemory>(pAllocator, VK_SYSTEM_ALLOCATION_SCOPE_OBJECT, d,
                                         pAllocateInfo->allocationSize,
                                         pAllocateInfo->memoryTypeIndex);
  if (memory == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  if (memory->data() == nullptr) {
    DeleteObject(pAllocator, memory);
    return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  }
  *pMemory = ToHandle(memory);
  return VK_SUCCESS;
}

void vkFreeMemory(VkDevice, VkDeviceMemory memory, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<DeviceMemory>(memory));
}

VkResult vkMapMemory(VkDevice, VkDeviceMemory memory, VkDeviceSize offset, VkDeviceSize,
                     VkMemoryMapFlags, void** ppData) {
  *ppData = FromHandle<DeviceMemory>(memory)->data() + offset;
  return VK_SUCCESS;
}

void vkUnmapMemory(VkDevice, VkDeviceMemory) {
  // The block stays where it is: the pointer simply stops being the application's to use.
}

VkResult vkFlushMappedMemoryRanges(VkDevice, uint32_t, const VkMappedMemoryRange*) {
  return VK_SUCCESS;  // every memory type is host coherent
}

VkResult vkInvalidateMappedMemoryRanges(VkDevice, uint32_t, const VkMappedMemoryRange*) {
  return VK_SUCCESS;  // every memory type is host coherent
}

uint64_t vkGetDeviceMemoryOpaqueCaptureAddress(VkDevice,
                                               const VkDeviceMemoryOpaqueCaptureAddressInfo*) {
  return 0;  // bufferDeviceAddressCaptureReplay is not supported: no address can be replayed
}

void vkGetDeviceMemoryCommitment(VkDevice, VkDeviceMemory memory,
                                 VkDeviceSize* pCommittedMemoryInBytes) {
  *pCommittedMemoryInBytes = FromHandle<DeviceMemory>(memory)->size();
}

}  // namespace vksim::icd
