// Unit tests of the ICD's plumbing: the loader's magic word at the start of dispatchable
// handles, handle <-> object casts, the proc-address tables, allocation callbacks, and the
// allocation map that buffer device addresses resolve through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <cstring>
#include <fstream>
#include <string>

#include "vulkan/command_buffer.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/instance.h"
#include "vulkan/object.h"
#include "vulkan/sync.h"

namespace vksim::icd {
namespace {

TEST(Handle, DispatchableHandleStartsWithLoaderMagic) {
  Instance instance(VK_API_VERSION_1_3);
  VkInstance handle = ToHandle(&instance);
  uintptr_t first_word;
  std::memcpy(&first_word, reinterpret_cast<const void*>(handle), sizeof(first_word));
  EXPECT_EQ(first_word, uintptr_t{ICD_LOADER_MAGIC});
  EXPECT_TRUE(valid_loader_magic_value(reinterpret_cast<void*>(handle)));
  VkPhysicalDevice physical = ToHandle(&instance.physical_device());
  EXPECT_TRUE(valid_loader_magic_value(reinterpret_cast<void*>(physical)));
}

TEST(Handle, DispatchableRoundTripSurvivesLoaderOverwritingTheFirstWord) {
  Instance instance(VK_API_VERSION_1_3);
  VkPhysicalDevice handle = ToHandle(&instance.physical_device());
  // The loader stores its dispatch table pointer in the first word; the cast must not care.
  static int loader_table;
  reinterpret_cast<VK_LOADER_DATA*>(handle)->loaderData = &loader_table;
  EXPECT_EQ(FromHandle<PhysicalDevice>(handle), &instance.physical_device());
  EXPECT_EQ(FromHandle<PhysicalDevice>(handle)->instance(), &instance);
}

TEST(Handle, NonDispatchableRoundTripAndNull) {
  Fence fence(true);
  VkFence handle = ToHandle(&fence);
  EXPECT_EQ(FromHandle<Fence>(handle), &fence);
  EXPECT_EQ(FromHandle<Fence>(VK_NULL_HANDLE), nullptr);
  EXPECT_EQ(FromHandle<Instance>(VK_NULL_HANDLE), nullptr);
}

TEST(EntryPoints, GlobalLevelOffersOnlyGlobalCommands) {
  EXPECT_NE(LookUpCommand("vkCreateInstance", CommandLevel::kGlobal), nullptr);
  EXPECT_NE(LookUpCommand("vkEnumerateInstanceVersion", CommandLevel::kGlobal), nullptr);
  EXPECT_NE(LookUpCommand("vkGetInstanceProcAddr", CommandLevel::kGlobal), nullptr);
  EXPECT_EQ(LookUpCommand("vkCreateDevice", CommandLevel::kGlobal), nullptr);
  EXPECT_EQ(LookUpCommand("vkCmdDispatch", CommandLevel::kGlobal), nullptr);
}

TEST(EntryPoints, DeviceLevelExcludesInstanceCommands) {
  EXPECT_NE(LookUpCommand("vkCmdDispatch", CommandLevel::kDevice), nullptr);
  EXPECT_NE(LookUpCommand("vkQueueSubmit2KHR", CommandLevel::kDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCreateDevice", CommandLevel::kDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkGetPhysicalDeviceProperties", CommandLevel::kDevice), nullptr);
}

TEST(EntryPoints, PhysicalDeviceLevelForTheLoaderLookup) {
  EXPECT_NE(LookUpCommand("vkGetPhysicalDeviceFeatures2KHR", CommandLevel::kPhysicalDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkDestroyInstance", CommandLevel::kPhysicalDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCmdDispatch", CommandLevel::kPhysicalDevice), nullptr);
}

TEST(EntryPoints, AliasesResolveToTheSameFunction) {
  EXPECT_EQ(LookUpCommand("vkCmdPipelineBarrier2KHR", CommandLevel::kInstance),
            LookUpCommand("vkCmdPipelineBarrier2", CommandLevel::kInstance));
  EXPECT_EQ(LookUpCommand("vkGetPhysicalDeviceProperties2KHR", CommandLevel::kInstance),
            LookUpCommand("vkGetPhysicalDeviceProperties2", CommandLevel::kInstance));
  for (const char* alias : {"vkGetBufferDeviceAddressKHR", "vkGetBufferDeviceAddressEXT"}) {
    EXPECT_EQ(LookUpCommand(alias, CommandLevel::kDevice),
              LookUpCommand("vkGetBufferDeviceAddress", CommandLevel::kDevice))
        << alias;
  }
  EXPECT_NE(LookUpCommand("vkGetBufferOpaqueCaptureAddressKHR", CommandLevel::kDevice), nullptr);
  EXPECT_NE(LookUpCommand("vkGetDeviceMemoryOpaqueCaptureAddressKHR", CommandLevel::kDevice),
            nullptr);
}

TEST(EntryPoints, DebugCommandsAreAtTheirLevels) {
  // The loader calls the messenger commands on the ICD's instance, the label and name
  // commands through the device's dispatch table.
  EXPECT_NE(LookUpCommand("vkCreateDebugUtilsMessengerEXT", CommandLevel::kInstance), nullptr);
  EXPECT_NE(LookUpCommand("vkCreateDebugReportCallbackEXT", CommandLevel::kInstance), nullptr);
  EXPECT_EQ(LookUpCommand("vkCreateDebugUtilsMessengerEXT", CommandLevel::kDevice), nullptr);
  EXPECT_NE(LookUpCommand("vkCmdBeginDebugUtilsLabelEXT", CommandLevel::kDevice), nullptr);
  EXPECT_NE(LookUpCommand("vkSetDebugUtilsObjectNameEXT", CommandLevel::kDevice), nullptr);
}

TEST(AllocationMap, FindsTheAllocationHoldingAnAddressAndNothingElse) {
  alignas(64) static std::byte a[256], b[64];
  AllocationMap map;
  map.Add(a, sizeof(a));
  map.Add(b, sizeof(b));
  auto at = [](const std::byte* p) { return reinterpret_cast<uint64_t>(p); };
  EXPECT_EQ(map.Find(at(a)).data, a);
  EXPECT_EQ(map.Find(at(a)).size, sizeof(a));
  EXPECT_EQ(map.Find(at(a) + 255).data, a);  // the last byte
  EXPECT_EQ(map.Find(at(b) + 10).data, b);
  EXPECT_EQ(map.Find(at(b) + 10).size, sizeof(b));
  // One past the end belongs to nobody (unless another allocation starts there).
  if (at(a) + 256 != at(b)) {
    EXPECT_EQ(map.Find(at(a) + 256).data, nullptr);
  }
  EXPECT_NE(map.Find(at(b) + 64).data, b);
  EXPECT_EQ(map.Find(0).data, nullptr);
  EXPECT_EQ(map.Find(std::min(at(a), at(b)) - 1).data, nullptr);
  map.Remove(a);
  EXPECT_EQ(map.Find(at(a) + 1).data, nullptr);  // freed memory has no address any more
  EXPECT_EQ(map.Find(at(b)).data, b);
}

TEST(EntryPoints, EveryCoreCommandResolvesAtItsLevel) {
  // VKSIM_CORE_COMMAND_LIST: every Vulkan 1.0-1.3 command, generated from vk.xml. Those vksim
  // lacks resolve to stand-ins that fail (unimplemented.h), never to null.
  std::ifstream list(VKSIM_CORE_COMMAND_LIST);
  std::string name;
  int count = 0;
  while (std::getline(list, name)) {
    if (name.empty()) continue;
    ++count;
    EXPECT_NE(LookUpCommand(name.c_str(), CommandLevel::kInstance), nullptr) << name;
  }
  EXPECT_GE(count, 200);
  // Device-level commands resolve at their level (device) only.
  EXPECT_NE(LookUpCommand("vkCreateGraphicsPipelines", CommandLevel::kDevice), nullptr);
  EXPECT_NE(LookUpCommand("vkCmdDraw", CommandLevel::kDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCmdDraw", CommandLevel::kPhysicalDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCmdDraw", CommandLevel::kGlobal), nullptr);
}

TEST(EntryPoints, CommandsOfExtensionsNotAdvertisedAreNull) {
  // vkCmdDrawIndirectCountKHR aliases a core command, but VK_KHR_draw_indirect_count is not
  // offered: its name must not resolve, while the core name does.
  EXPECT_NE(LookUpCommand("vkCmdDrawIndirectCount", CommandLevel::kDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCmdDrawIndirectCountKHR", CommandLevel::kDevice), nullptr);
  EXPECT_EQ(LookUpCommand("vkCreateSwapchainKHR", CommandLevel::kInstance), nullptr);
  EXPECT_EQ(LookUpCommand("vkNotAThing", CommandLevel::kInstance), nullptr);
  EXPECT_EQ(LookUpCommand(nullptr, CommandLevel::kInstance), nullptr);
}

struct CountingAllocator {
  int allocations = 0;
  int frees = 0;
  static void* VKAPI_PTR Allocate(void* user, size_t size, size_t alignment,
                                  VkSystemAllocationScope) {
    ++static_cast<CountingAllocator*>(user)->allocations;
    // posix_memalign/free: the free callback is not told the alignment, so the pair must not
    // depend on it (an aligned operator new would need the same alignment at delete).
    void* memory = nullptr;
    if (posix_memalign(&memory, std::max(alignment, sizeof(void*)), size) != 0) return nullptr;
    return memory;
  }
  static void VKAPI_PTR Free(void* user, void* memory) {
    if (memory == nullptr) return;
    ++static_cast<CountingAllocator*>(user)->frees;
    std::free(memory);
  }
  VkAllocationCallbacks Callbacks() {
    VkAllocationCallbacks callbacks{};
    callbacks.pUserData = this;
    callbacks.pfnAllocation = &Allocate;
    callbacks.pfnFree = &Free;
    return callbacks;
  }
};

TEST(Allocation, ApplicationCallbacksAreUsedForApiObjects) {
  CountingAllocator counter;
  VkAllocationCallbacks callbacks = counter.Callbacks();
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFence(VK_NULL_HANDLE, &info, &callbacks, &fence), VK_SUCCESS);
  EXPECT_EQ(counter.allocations, 1);
  vkDestroyFence(VK_NULL_HANDLE, fence, &callbacks);
  EXPECT_EQ(counter.frees, 1);
}

TEST(Allocation, FailingCallbacksGiveOutOfHostMemory) {
  VkAllocationCallbacks callbacks{};
  callbacks.pfnAllocation = [](void*, size_t, size_t, VkSystemAllocationScope) -> void* {
    return nullptr;
  };
  callbacks.pfnFree = [](void*, void*) {};
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  EXPECT_EQ(vkCreateFence(VK_NULL_HANDLE, &info, &callbacks, &fence), VK_ERROR_OUT_OF_HOST_MEMORY);
}

}  // namespace
}  // namespace vksim::icd
