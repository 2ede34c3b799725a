// The list of every Vulkan command vksim implements, once, as X-macros. entry_points.cpp expands
// it into the proc-address tables; this header also declares each command as a function of
// exactly its PFN_ type, so a definition whose signature drifts from the Vulkan headers fails
// to link (the ICD links with --no-undefined). A command missing here is unimplemented: a core
// one resolves to a generated stand-in that reports and fails (unimplemented.h), never to a
// stub that silently does nothing; any other resolves to null.
//
// Commands live in namespace vksim::icd under their Vulkan names and are defined in the file of
// their object family (buffer.cpp defines vkCreateBuffer, ...).
#pragma once

#include <type_traits>

#include "vulkan/object.h"

// Commands that need no instance (vkGetInstanceProcAddr with instance = NULL).
#define VKSIM_GLOBAL_COMMANDS(X)          \
  X(vkCreateInstance)                     \
  X(vkEnumerateInstanceExtensionProperties) \
  X(vkEnumerateInstanceLayerProperties)   \
  X(vkEnumerateInstanceVersion)

// Instance-level commands whose first parameter is a VkInstance.
#define VKSIM_INSTANCE_COMMANDS(X) \
  X(vkDestroyInstance)             \
  X(vkEnumeratePhysicalDevices)    \
  X(vkEnumeratePhysicalDeviceGroups) \
  X(vkGetInstanceProcAddr)         \
  X(vkCreateDebugUtilsMessengerEXT) \
  X(vkDestroyDebugUtilsMessengerEXT) \
  X(vkSubmitDebugUtilsMessageEXT)  \
  X(vkCreateDebugReportCallbackEXT) \
  X(vkDestroyDebugReportCallbackEXT) \
  X(vkDebugReportMessageEXT)

// Instance-level commands whose first parameter is a VkPhysicalDevice (also reachable through
// vk_icdGetPhysicalDeviceProcAddr).
#define VKSIM_PHYSICAL_DEVICE_COMMANDS(X)            \
  X(vkGetPhysicalDeviceFeatures)                     \
  X(vkGetPhysicalDeviceFeatures2)                    \
  X(vkGetPhysicalDeviceProperties)                   \
  X(vkGetPhysicalDeviceProperties2)                  \
  X(vkGetPhysicalDeviceFormatProperties)             \
  X(vkGetPhysicalDeviceFormatProperties2)            \
  X(vkGetPhysicalDeviceImageFormatProperties)        \
  X(vkGetPhysicalDeviceImageFormatProperties2)       \
  X(vkGetPhysicalDeviceSparseImageFormatProperties)  \
  X(vkGetPhysicalDeviceSparseImageFormatProperties2) \
  X(vkGetPhysicalDeviceQueueFamilyProperties)        \
  X(vkGetPhysicalDeviceQueueFamilyProperties2)       \
  X(vkGetPhysicalDeviceMemoryProperties)             \
  X(vkGetPhysicalDeviceMemoryProperties2)            \
  X(vkGetPhysicalDeviceExternalBufferProperties)     \
  X(vkGetPhysicalDeviceExternalFenceProperties)      \
  X(vkGetPhysicalDeviceExternalSemaphoreProperties)  \
  X(vkGetPhysicalDeviceToolProperties)               \
  X(vkEnumerateDeviceExtensionProperties)            \
  X(vkEnumerateDeviceLayerProperties)                \
  X(vkCreateDevice)

// Device-level commands (first parameter VkDevice, VkQueue or VkCommandBuffer).
#define VKSIM_DEVICE_COMMANDS(X)             \
  X(vkGetDeviceProcAddr)                     \
  X(vkDestroyDevice)                         \
  X(vkGetDeviceQueue)                        \
  X(vkGetDeviceQueue2)                       \
  X(vkDeviceWaitIdle)                        \
  X(vkGetDeviceGroupPeerMemoryFeatures)      \
  X(vkQueueSubmit)                           \
  X(vkQueueSubmit2)                          \
  X(vkQueueWaitIdle)                         \
  X(vkAllocateMemory)                        \
  X(vkFreeMemory)                            \
  X(vkMapMemory)                             \
  X(vkUnmapMemory)                           \
  X(vkFlushMappedMemoryRanges)               \
  X(vkInvalidateMappedMemoryRanges)          \
  X(vkGetDeviceMemoryCommitment)             \
  X(vkCreateBuffer)                          \
  X(vkDestroyBuffer)                         \
  X(vkGetBufferMemoryRequirements)           \
  X(vkGetBufferMemoryRequirements2)          \
  X(vkGetDeviceBufferMemoryRequirements)     \
  X(vkBindBufferMemory)                      \
  X(vkBindBufferMemory2)                     \
  X(vkGetBufferDeviceAddress)                \
  X(vkGetBufferOpaqueCaptureAddress)         \
  X(vkGetDeviceMemoryOpaqueCaptureAddress)   \
  X(vkCreateBufferView)                      \
  X(vkDestroyBufferView)                     \
  X(vkCreateImage)                           \
  X(vkDestroyImage)                          \
  X(vkGetImageMemoryRequirements)            \
  X(vkGetImageMemoryRequirements2)           \
  X(vkGetDeviceImageMemoryRequirements)      \
  X(vkGetImageSparseMemoryRequirements)      \
  X(vkGetImageSparseMemoryRequirements2)     \
  X(vkGetDeviceImageSparseMemoryRequirements) \
  X(vkBindImageMemory)                       \
  X(vkBindImageMemory2)                      \
  X(vkGetImageSubresourceLayout)             \
  X(vkCreateImageView)                       \
  X(vkDestroyImageView)                      \
  X(vkCreateSampler)                         \
  X(vkDestroySampler)                        \
  X(vkCreateFence)                           \
  X(vkDestroyFence)                          \
  X(vkResetFences)                           \
  X(vkGetFenceStatus)                        \
  X(vkWaitForFences)                         \
  X(vkCreateSemaphore)                       \
  X(vkDestroySemaphore)                      \
  X(vkGetSemaphoreCounterValue)              \
  X(vkWaitSemaphores)                        \
  X(vkSignalSemaphore)                       \
  X(vkCreateEvent)                           \
  X(vkDestroyEvent)                          \
  X(vkGetEventStatus)                        \
  X(vkSetEvent)                              \
  X(vkResetEvent)                            \
  X(vkCreateQueryPool)                       \
  X(vkDestroyQueryPool)                      \
  X(vkGetQueryPoolResults)                   \
  X(vkResetQueryPool)                        \
  X(vkCreateShaderModule)                    \
  X(vkDestroyShaderModule)                   \
  X(vkCreatePipelineCache)                   \
  X(vkDestroyPipelineCache)                  \
  X(vkGetPipelineCacheData)                  \
  X(vkMergePipelineCaches)                   \
  X(vkCreatePipelineLayout)                  \
  X(vkDestroyPipelineLayout)                 \
  X(vkCreateComputePipelines)                \
  X(vkDestroyPipeline)                       \
  X(vkCreateDescriptorSetLayout)             \
  X(vkDestroyDescriptorSetLayout)            \
  X(vkGetDescriptorSetLayoutSupport)         \
  X(vkCreateDescriptorPool)                  \
  X(vkDestroyDescriptorPool)                 \
  X(vkResetDescriptorPool)                   \
  X(vkAllocateDescriptorSets)                \
  X(vkFreeDescriptorSets)                    \
  X(vkUpdateDescriptorSets)                  \
  X(vkCreateDescriptorUpdateTemplate)        \
  X(vkDestroyDescriptorUpdateTemplate)       \
  X(vkUpdateDescriptorSetWithTemplate)       \
  X(vkCreatePrivateDataSlot)                 \
  X(vkDestroyPrivateDataSlot)                \
  X(vkSetPrivateData)                        \
  X(vkGetPrivateData)                        \
  X(vkCreateCommandPool)                     \
  X(vkDestroyCommandPool)                    \
  X(vkResetCommandPool)                      \
  X(vkTrimCommandPool)                       \
  X(vkAllocateCommandBuffers)                \
  X(vkFreeCommandBuffers)                    \
  X(vkBeginCommandBuffer)                    \
  X(vkEndCommandBuffer)                      \
  X(vkResetCommandBuffer)                    \
  X(vkCmdBindPipeline)                       \
  X(vkCmdBindDescriptorSets)                 \
  X(vkCmdPushConstants)                      \
  X(vkCmdPushDescriptorSetKHR)               \
  X(vkCmdPushDescriptorSetWithTemplateKHR)   \
  X(vkCmdDispatch)                           \
  X(vkCmdDispatchBase)                       \
  X(vkCmdSetDeviceMask)                      \
  X(vkCmdDispatchIndirect)                   \
  X(vkCmdCopyBuffer)                         \
  X(vkCmdCopyBuffer2)                        \
  X(vkCmdFillBuffer)                         \
  X(vkCmdUpdateBuffer)                       \
  X(vkCmdCopyBufferToImage)                  \
  X(vkCmdCopyBufferToImage2)                 \
  X(vkCmdCopyImageToBuffer)                  \
  X(vkCmdCopyImageToBuffer2)                 \
  X(vkCmdCopyImage)                          \
  X(vkCmdCopyImage2)                         \
  X(vkCmdBlitImage)                          \
  X(vkCmdBlitImage2)                         \
  X(vkCmdResolveImage)                       \
  X(vkCmdResolveImage2)                      \
  X(vkCmdClearColorImage)                    \
  X(vkCmdClearDepthStencilImage)             \
  X(vkCmdPipelineBarrier)                    \
  X(vkCmdPipelineBarrier2)                   \
  X(vkCmdSetEvent)                           \
  X(vkCmdSetEvent2)                          \
  X(vkCmdResetEvent)                         \
  X(vkCmdResetEvent2)                        \
  X(vkCmdWaitEvents)                         \
  X(vkCmdWaitEvents2)                        \
  X(vkCmdWriteTimestamp)                     \
  X(vkCmdWriteTimestamp2)                    \
  X(vkCmdResetQueryPool)                     \
  X(vkCmdBeginQuery)                         \
  X(vkCmdEndQuery)                           \
  X(vkCmdCopyQueryPoolResults)               \
  X(vkCmdExecuteCommands)                    \
  X(vkCreateGraphicsPipelines) \
  X(vkCreateRenderPass) \
  X(vkCreateRenderPass2) \
  X(vkDestroyRenderPass) \
  X(vkGetRenderAreaGranularity) \
  X(vkCreateFramebuffer) \
  X(vkDestroyFramebuffer) \
  X(vkCmdBeginRenderPass) \
  X(vkCmdBeginRenderPass2) \
  X(vkCmdNextSubpass) \
  X(vkCmdNextSubpass2) \
  X(vkCmdEndRenderPass) \
  X(vkCmdEndRenderPass2) \
  X(vkCmdBeginRendering) \
  X(vkCmdEndRendering) \
  X(vkCmdClearAttachments) \
  X(vkCmdBindVertexBuffers) \
  X(vkCmdBindVertexBuffers2) \
  X(vkCmdBindIndexBuffer) \
  X(vkCmdDraw) \
  X(vkCmdDrawIndexed) \
  X(vkCmdDrawIndirect) \
  X(vkCmdDrawIndexedIndirect) \
  X(vkCmdDrawIndirectCount) \
  X(vkCmdDrawIndexedIndirectCount) \
  X(vkCmdSetViewport) \
  X(vkCmdSetScissor) \
  X(vkCmdSetViewportWithCount) \
  X(vkCmdSetScissorWithCount) \
  X(vkCmdSetLineWidth) \
  X(vkCmdSetDepthBias) \
  X(vkCmdSetBlendConstants) \
  X(vkCmdSetDepthBounds) \
  X(vkCmdSetStencilCompareMask) \
  X(vkCmdSetStencilWriteMask) \
  X(vkCmdSetStencilReference) \
  X(vkCmdSetStencilOp) \
  X(vkCmdSetCullMode) \
  X(vkCmdSetFrontFace) \
  X(vkCmdSetPrimitiveTopology) \
  X(vkCmdSetDepthTestEnable) \
  X(vkCmdSetDepthWriteEnable) \
  X(vkCmdSetDepthCompareOp) \
  X(vkCmdSetDepthBoundsTestEnable) \
  X(vkCmdSetStencilTestEnable) \
  X(vkCmdSetRasterizerDiscardEnable) \
  X(vkCmdSetDepthBiasEnable) \
  X(vkCmdSetPrimitiveRestartEnable) \
  X(vkSetDebugUtilsObjectNameEXT)            \
  X(vkSetDebugUtilsObjectTagEXT)             \
  X(vkQueueBeginDebugUtilsLabelEXT)          \
  X(vkQueueEndDebugUtilsLabelEXT)            \
  X(vkQueueInsertDebugUtilsLabelEXT)         \
  X(vkCmdBeginDebugUtilsLabelEXT)            \
  X(vkCmdEndDebugUtilsLabelEXT)              \
  X(vkCmdInsertDebugUtilsLabelEXT)

// Extension and pre-promotion names that resolve to the same implementation: A(alias, command).
#define VKSIM_ALIASES(A)                                                                   \
  A(vkEnumeratePhysicalDeviceGroupsKHR, vkEnumeratePhysicalDeviceGroups)                   \
  A(vkGetPhysicalDeviceFeatures2KHR, vkGetPhysicalDeviceFeatures2)                         \
  A(vkGetPhysicalDeviceProperties2KHR, vkGetPhysicalDeviceProperties2)                     \
  A(vkGetPhysicalDeviceFormatProperties2KHR, vkGetPhysicalDeviceFormatProperties2)         \
  A(vkGetPhysicalDeviceImageFormatProperties2KHR, vkGetPhysicalDeviceImageFormatProperties2) \
  A(vkGetPhysicalDeviceSparseImageFormatProperties2KHR,                                    \
    vkGetPhysicalDeviceSparseImageFormatProperties2)                                       \
  A(vkGetPhysicalDeviceQueueFamilyProperties2KHR, vkGetPhysicalDeviceQueueFamilyProperties2) \
  A(vkGetPhysicalDeviceMemoryProperties2KHR, vkGetPhysicalDeviceMemoryProperties2)         \
  A(vkGetPhysicalDeviceExternalBufferPropertiesKHR, vkGetPhysicalDeviceExternalBufferProperties) \
  A(vkGetPhysicalDeviceExternalFencePropertiesKHR, vkGetPhysicalDeviceExternalFenceProperties) \
  A(vkGetPhysicalDeviceExternalSemaphorePropertiesKHR,                                     \
    vkGetPhysicalDeviceExternalSemaphoreProperties)                                        \
  A(vkGetPhysicalDeviceToolPropertiesEXT, vkGetPhysicalDeviceToolProperties)               \
  A(vkQueueSubmit2KHR, vkQueueSubmit2)                                                     \
  A(vkGetBufferMemoryRequirements2KHR, vkGetBufferMemoryRequirements2)                     \
  A(vkGetDeviceBufferMemoryRequirementsKHR, vkGetDeviceBufferMemoryRequirements)           \
  A(vkBindBufferMemory2KHR, vkBindBufferMemory2)                                           \
  A(vkGetBufferDeviceAddressKHR, vkGetBufferDeviceAddress)                                 \
  A(vkGetBufferDeviceAddressEXT, vkGetBufferDeviceAddress)                                 \
  A(vkGetBufferOpaqueCaptureAddressKHR, vkGetBufferOpaqueCaptureAddress)                   \
  A(vkGetDeviceMemoryOpaqueCaptureAddressKHR, vkGetDeviceMemoryOpaqueCaptureAddress)       \
  A(vkGetSemaphoreCounterValueKHR, vkGetSemaphoreCounterValue)                             \
  A(vkWaitSemaphoresKHR, vkWaitSemaphores)                                                 \
  A(vkSignalSemaphoreKHR, vkSignalSemaphore)                                               \
  A(vkResetQueryPoolEXT, vkResetQueryPool)                                                 \
  A(vkGetDescriptorSetLayoutSupportKHR, vkGetDescriptorSetLayoutSupport)                   \
  A(vkCreateDescriptorUpdateTemplateKHR, vkCreateDescriptorUpdateTemplate)                 \
  A(vkDestroyDescriptorUpdateTemplateKHR, vkDestroyDescriptorUpdateTemplate)               \
  A(vkUpdateDescriptorSetWithTemplateKHR, vkUpdateDescriptorSetWithTemplate)               \
  A(vkCreatePrivateDataSlotEXT, vkCreatePrivateDataSlot)                                   \
  A(vkDestroyPrivateDataSlotEXT, vkDestroyPrivateDataSlot)                                 \
  A(vkSetPrivateDataEXT, vkSetPrivateData)                                                 \
  A(vkGetPrivateDataEXT, vkGetPrivateData)                                                 \
  A(vkTrimCommandPoolKHR, vkTrimCommandPool)                                               \
  A(vkCmdDispatchBaseKHR, vkCmdDispatchBase)                                               \
  A(vkCmdCopyBuffer2KHR, vkCmdCopyBuffer2)                                                 \
  A(vkGetImageMemoryRequirements2KHR, vkGetImageMemoryRequirements2)                       \
  A(vkGetDeviceImageMemoryRequirementsKHR, vkGetDeviceImageMemoryRequirements)             \
  A(vkGetImageSparseMemoryRequirements2KHR, vkGetImageSparseMemoryRequirements2)           \
  A(vkGetDeviceImageSparseMemoryRequirementsKHR, vkGetDeviceImageSparseMemoryRequirements) \
  A(vkBindImageMemory2KHR, vkBindImageMemory2)                                             \
  A(vkCmdCopyBufferToImage2KHR, vkCmdCopyBufferToImage2)                                   \
  A(vkCmdCopyImageToBuffer2KHR, vkCmdCopyImageToBuffer2)                                   \
  A(vkCmdCopyImage2KHR, vkCmdCopyImage2)                                                   \
  A(vkCmdBlitImage2KHR, vkCmdBlitImage2)                                                   \
  A(vkCmdResolveImage2KHR, vkCmdResolveImage2)                                             \
  A(vkCmdPipelineBarrier2KHR, vkCmdPipelineBarrier2)                                       \
  A(vkCmdSetEvent2KHR, vkCmdSetEvent2)                                                     \
  A(vkCmdResetEvent2KHR, vkCmdResetEvent2)                                                 \
  A(vkCmdWaitEvents2KHR, vkCmdWaitEvents2)                                                 \
  A(vkCmdWriteTimestamp2KHR, vkCmdWriteTimestamp2)

namespace vksim::icd {

#define VKSIM_DECLARE_COMMAND(name) std::remove_pointer_t<PFN_##name> name;
VKSIM_GLOBAL_COMMANDS(VKSIM_DECLARE_COMMAND)
VKSIM_INSTANCE_COMMANDS(VKSIM_DECLARE_COMMAND)
VKSIM_PHYSICAL_DEVICE_COMMANDS(VKSIM_DECLARE_COMMAND)
VKSIM_DEVICE_COMMANDS(VKSIM_DECLARE_COMMAND)
#undef VKSIM_DECLARE_COMMAND

enum class CommandLevel : uint8_t { kGlobal, kInstance, kPhysicalDevice, kDevice };

// The implementation of `name` at `level` or below, or null when vksim does not implement it.
PFN_vkVoidFunction LookUpCommand(const char* name, CommandLevel level);

}  // namespace vksim::icd
