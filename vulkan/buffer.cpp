// Buffers and their memory requirements and binding (Vulkan spec, "Resource Creation"). A
// buffer's contents live in the memory it is bound to; vksim adds no storage of its own. Buffer
// views (texel buffers) are buffer_view.cpp's, images image.cpp's.
#include "vulkan/buffer.h"

#include <algorithm>

#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/memory.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {

simt::BufferView Buffer::View(VkDeviceSize offset, VkDeviceSize range) const {
  if (data_ == nullptr || offset >= size_) return {data_ == nullptr ? nullptr : data_ + size_, 0};
  VkDeviceSize available = size_ - offset;
  return {data_ + offset, range == VK_WHOLE_SIZE ? available : std::min(range, available)};
}

namespace {

VkMemoryRequirements Requirements(VkDeviceSize size) {
  VkMemoryRequirements r{};
  r.alignment = kBufferAlignment;
  r.size = (size + kBufferAlignment - 1) / kBufferAlignment * kBufferAlignment;
  r.memoryTypeBits = (1u << kMemoryTypeCount) - 1;
  return r;
}

void FillRequirements2(VkDeviceSize size, VkMemoryRequirements2* out) {
  out->memoryRequirements = Requirements(size);
  for (auto* s = static_cast<VkBaseOutStructure*>(out->pNext); s; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_MEMORY_DEDICATED_REQUIREMENTS) {
      auto* d = reinterpret_cast<VkMemoryDedicatedRequirements*>(s);
      d->prefersDedicatedAllocation = VK_FALSE;
      d->requiresDedicatedAllocation = VK_FALSE;
    }
  }
}

}  // namespace

VkResult vkCreateBuffer(VkDevice device, const VkBufferCreateInfo* pCreateInfo,
                        const VkAllocationCallbacks* pAllocator, VkBuffer* pBuffer) {
  if (pCreateInfo->flags & (VK_BUFFER_CREATE_SPARSE_BINDING_BIT | VK_BUFFER_CREATE_PROTECTED_BIT)) {
    Report(FromHandle<Device>(device), MessageKind::kUnsupported,
           "sparse and protected buffers are not supported");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  return CreateObject<Buffer>(pAllocator, pBuffer, pCreateInfo->size, pCreateInfo->usage);
}

void vkDestroyBuffer(VkDevice, VkBuffer buffer, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Buffer>(buffer));
}

void vkGetBufferMemoryRequirements(VkDevice, VkBuffer buffer,
                                   VkMemoryRequirements* pMemoryRequirements) {
  *pMemoryRequirements = Requirements(FromHandle<Buffer>(buffer)->size());
}

void vkGetBufferMemoryRequirements2(VkDevice, const VkBufferMemoryRequirementsInfo2* pInfo,
                                    VkMemoryRequirements2* pMemoryRequirements) {
  FillRequirements2(FromHandle<Buffer>(pInfo->buffer)->size(), pMemoryRequirements);
}

void vkGetDeviceBufferMemoryRequirements(VkDevice, const VkDeviceBufferMemoryRequirements* pInfo,
                                         VkMemoryRequirements2* pMemoryRequirements) {
  FillRequirements2(pInfo->pCreateInfo->size, pMemoryRequirements);
}

VkResult vkBindBufferMemory(VkDevice, VkBuffer buffer, VkDeviceMemory memory,
                            VkDeviceSize memoryOffset) {
  FromHandle<Buffer>(buffer)->Bind(FromHandle<DeviceMemory>(memory)->data() + memoryOffset);
  return VK_SUCCESS;
}

VkResult vkBindBufferMemory2(VkDevice, uint32_t bindInfoCount,
                             const VkBindBufferMemoryInfo* pBindInfos) {
  for (uint32_t i = 0; i < bindInfoCount; ++i) {
    FromHandle<Buffer>(pBindInfos[i].buffer)
        ->Bind(FromHandle<DeviceMemory>(pBindInfos[i].memory)->data() + pBindInfos[i].memoryOffset);
  }
  return VK_SUCCESS;
}

VkDeviceAddress vkGetBufferDeviceAddress(VkDevice, const VkBufferDeviceAddressInfo* pInfo) {
  // The host address is the device address (device.h, AllocationMap): shaders dereference it
  // after finding the allocation that holds it.
  return reinterpret_cast<VkDeviceAddress>(FromHandle<Buffer>(pInfo->buffer)->data());
}

uint64_t vkGetBufferOpaqueCaptureAddress(VkDevice, const VkBufferDeviceAddressInfo*) {
  return 0;  // bufferDeviceAddressCaptureReplay is not supported: no address can be replayed
}

}  // namespace vksim::icd
