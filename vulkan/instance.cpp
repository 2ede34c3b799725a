// Instance creation and the global queries (Vulkan spec, "Initialization"). vksim has exactly
// one physical device; it is part of the instance and lives as long as it does. Instance
// extensions are only those whose commands vksim implements itself; WSI and
// VK_KHR_portability_enumeration are the loader's business. VK_KHR_device_group_creation is not
// offered: device groups are core since 1.1 (vkEnumeratePhysicalDeviceGroups works), and
// offering the extension makes vulkaninfo probe VK_KHR_device_group + VK_KHR_swapchain, which
// vksim does not have, and the loader print an error line for it.
#include "vulkan/instance.h"

#include <cstring>

#include "vulkan/entry_points.h"
#include "vulkan/enumerate.h"

namespace vksim::icd {

namespace {

constexpr VkExtensionProperties kInstanceExtensions[] = {
    {VK_KHR_GET_PHYSICAL_DEVICE_PROPERTIES_2_EXTENSION_NAME,
     VK_KHR_GET_PHYSICAL_DEVICE_PROPERTIES_2_SPEC_VERSION},
    {VK_KHR_EXTERNAL_MEMORY_CAPABILITIES_EXTENSION_NAME,
     VK_KHR_EXTERNAL_MEMORY_CAPABILITIES_SPEC_VERSION},
    {VK_KHR_EXTERNAL_FENCE_CAPABILITIES_EXTENSION_NAME,
     VK_KHR_EXTERNAL_FENCE_CAPABILITIES_SPEC_VERSION},
    {VK_KHR_EXTERNAL_SEMAPHORE_CAPABILITIES_EXTENSION_NAME,
     VK_KHR_EXTERNAL_SEMAPHORE_CAPABILITIES_SPEC_VERSION},
};

bool IsInstanceExtension(const char* name) {
  for (const auto& e : kInstanceExtensions) {
    if (std::strcmp(e.extensionName, name) == 0) return true;
  }
  return false;
}

}  // namespace

Instance::Instance(uint32_t api_version) : api_version_(api_version), physical_device_(this) {}

VkResult vkEnumerateInstanceVersion(uint32_t* pApiVersion) {
  *pApiVersion = kVksimApiVersion;
  return VK_SUCCESS;
}

VkResult vkEnumerateInstanceExtensionProperties(const char* pLayerName, uint32_t* pPropertyCount,
                                                VkExtensionProperties* pProperties) {
  if (pLayerName != nullptr) return VK_ERROR_LAYER_NOT_PRESENT;
  return Enumerate(std::span(kInstanceExtensions), pPropertyCount, pProperties);
}

VkResult vkEnumerateInstanceLayerProperties(uint32_t* pPropertyCount, VkLayerProperties*) {
  *pPropertyCount = 0;
  return VK_SUCCESS;
}

VkResult vkCreateInstance(const VkInstanceCreateInfo* pCreateInfo,
                          const VkAllocationCallbacks* pAllocator, VkInstance* pInstance) {
  for (uint32_t i = 0; i < pCreateInfo->enabledExtensionCount; ++i) {
    if (!IsInstanceExtension(pCreateInfo->ppEnabledExtensionNames[i])) {
      return VK_ERROR_EXTENSION_NOT_PRESENT;
    }
  }
  uint32_t api_version = VK_API_VERSION_1_0;
  if (pCreateInfo->pApplicationInfo != nullptr && pCreateInfo->pApplicationInfo->apiVersion != 0) {
    api_version = pCreateInfo->pApplicationInfo->apiVersion;
  }
  return CreateObject<Instance>(pAllocator, pInstance, api_version);
}

void vkDestroyInstance(VkInstance instance, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Instance>(instance));
}

VkResult vkEnumeratePhysicalDevices(VkInstance instance, uint32_t* pPhysicalDeviceCount,
                                    VkPhysicalDevice* pPhysicalDevices) {
  VkPhysicalDevice devices[] = {ToHandle(&FromHandle<Instance>(instance)->physical_device())};
  return Enumerate(std::span(devices), pPhysicalDeviceCount, pPhysicalDevices);
}

VkResult vkEnumeratePhysicalDeviceGroups(VkInstance instance, uint32_t* pPhysicalDeviceGroupCount,
                                         VkPhysicalDeviceGroupProperties* pGroups) {
  if (pGroups == nullptr) {
    *pPhysicalDeviceGroupCount = 1;
    return VK_SUCCESS;
  }
  if (*pPhysicalDeviceGroupCount == 0) return VK_INCOMPLETE;
  *pPhysicalDeviceGroupCount = 1;
  pGroups[0].physicalDeviceCount = 1;
  pGroups[0].physicalDevices[0] = ToHandle(&FromHandle<Instance>(instance)->physical_device());
  pGroups[0].subsetAllocation = VK_FALSE;
  return VK_SUCCESS;
}

}  // namespace vksim::icd
