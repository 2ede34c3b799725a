// Instance creation and the global queries (Vulkan spec, "Initialization"). vksim has exactly
// one physical device; it is part of the instance and lives as long as it does. Instance
// extensions are only those whose commands vksim implements itself; WSI and
// VK_KHR_portability_enumeration are the loader's business. VK_EXT_debug_utils and
// VK_EXT_debug_report are implemented by the loader for layers, but the driver's own messages
// reach the application only if vksim exposes them too (debug.h). VK_KHR_device_group_creation is not
// offered: device groups are core since 1.1 (vkEnumeratePhysicalDeviceGroups works), and
// offering the extension makes vulkaninfo probe VK_KHR_device_group + VK_KHR_swapchain, which
// vksim does not have, and the loader print an error line for it.
#include "vulkan/instance.h"

#include <cstring>

#include "vulkan/entry_points.h"
#include "vulkan/enumerate.h"
#include "vulkan/stats.h"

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
    {VK_EXT_DEBUG_REPORT_EXTENSION_NAME, VK_EXT_DEBUG_REPORT_SPEC_VERSION},
    {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_DEBUG_UTILS_SPEC_VERSION},
};

bool IsInstanceExtension(const char* name) {
  for (const auto& e : kInstanceExtensions) {
    if (std::strcmp(e.extensionName, name) == 0) return true;
  }
  return false;
}

}  // namespace

Instance::Instance(uint32_t api_version, const VkInstanceCreateInfo* info)
    : api_version_(api_version), physical_device_(this) {
  if (info == nullptr) return;
  // The spec promises chained callbacks only for vkCreateInstance and vkDestroyInstance; like
  // the loader and the validation layer, vksim keeps them for the instance's whole life (they
  // are the only callbacks of applications that create no messenger). They have no handle, so
  // their key is null, which no vkDestroy*EXT call can name.
  for (auto* s = static_cast<const VkBaseInStructure*>(info->pNext); s != nullptr; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT) {
      messengers_.Add(*reinterpret_cast<const VkDebugUtilsMessengerCreateInfoEXT*>(s), nullptr);
    } else if (s->sType == VK_STRUCTURE_TYPE_DEBUG_REPORT_CALLBACK_CREATE_INFO_EXT) {
      messengers_.Add(*reinterpret_cast<const VkDebugReportCallbackCreateInfoEXT*>(s), nullptr);
    }
  }
}

Instance::~Instance() { WriteStatsFile(); }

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
  return CreateObject<Instance>(pAllocator, pInstance, api_version, pCreateInfo);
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
