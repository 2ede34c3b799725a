// VkPhysicalDevice: the simulated GPU's identity, limits, features, memory and queue families.
// Everything here is computed once, from the executor's MachineConfig, and only read afterwards.
#pragma once

#include <span>
#include <string>

#include "vulkan/object.h"

namespace vksim::icd {

class Instance;

inline constexpr uint32_t kVksimApiVersion = VK_MAKE_API_VERSION(0, 1, 3, VK_HEADER_VERSION);

// Memory types (vkGetPhysicalDeviceMemoryProperties): both live in the one heap of host RAM.
inline constexpr uint32_t kMemoryTypeDeviceLocal = 0;  // device-local | host-visible | coherent
inline constexpr uint32_t kMemoryTypeHostCached = 1;   // host-visible | coherent | cached
inline constexpr uint32_t kMemoryTypeCount = 2;
inline constexpr uint32_t kMaxMemoryAllocationCount = 4096;
inline constexpr VkDeviceSize kBufferAlignment = 64;

// Queue families: 0 = graphics + compute + transfer, 1 = compute only (like a GPU's async
// compute).
inline constexpr uint32_t kQueueFamilyCount = 2;
inline constexpr uint32_t kQueuesPerFamily[kQueueFamilyCount] = {4, 2};

class PhysicalDevice : public Dispatchable {
 public:
  using VkHandle = VkPhysicalDevice;

  explicit PhysicalDevice(Instance* instance);

  Instance* instance() const { return instance_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceFeatures& features() const { return features_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }
  VkDeviceSize heap_size() const { return memory_.memoryHeaps[0].size; }
  uint32_t subgroup_size() const { return vulkan11_properties_.subgroupSize; }

  void FillFeatures2(VkPhysicalDeviceFeatures2* features) const;
  void FillProperties2(VkPhysicalDeviceProperties2* properties) const;
  void FillQueueFamilies(uint32_t* count, VkQueueFamilyProperties2* families) const;

  // Fills one feature structure of a pNext chain; returns the end offset of its last member, or
  // 0 for an sType vksim does not know.
  size_t FillFeatureStruct(VkBaseOutStructure* s) const;

  // Checks every feature a VkDeviceCreateInfo enables; on failure names the first missing one.
  bool SupportsRequestedFeatures(const VkDeviceCreateInfo& info, std::string* missing) const;

  static std::span<const VkExtensionProperties> DeviceExtensions();

 private:
  Instance* instance_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceFeatures features_{};
  VkPhysicalDeviceVulkan11Features vulkan11_features_{};
  VkPhysicalDeviceVulkan12Features vulkan12_features_{};
  VkPhysicalDeviceVulkan13Features vulkan13_features_{};
  VkPhysicalDeviceShaderAtomicFloatFeaturesEXT atomic_float_features_{};
  VkPhysicalDeviceShaderAtomicFloat2FeaturesEXT atomic_float2_features_{};
  VkPhysicalDeviceVulkan11Properties vulkan11_properties_{};
  VkPhysicalDeviceVulkan12Properties vulkan12_properties_{};
  VkPhysicalDeviceVulkan13Properties vulkan13_properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
};

}  // namespace vksim::icd
