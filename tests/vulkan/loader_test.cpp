// End-to-end tests of the ICD through the real Vulkan loader: identity and query chains,
// device creation rules, memory, transfer commands, fences, semaphores, events, queries,
// secondary command buffers, shader module validation, pipeline caches, descriptor pools.
// None of these needs the SPIR-V interpreter; compute_test.cpp covers dispatches.
#include <dlfcn.h>
#include <vulkan/vk_icd.h>

#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>

#include "loader_fixture.h"

namespace vksim::test {
namespace {

using Clock = std::chrono::steady_clock;

class Vulkan : public LoaderTest {};

TEST_F(Vulkan, EnumeratesOneHonestVksimDevice) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_, &props);
  EXPECT_NE(std::strstr(props.deviceName, "vksim"), nullptr) << props.deviceName;
  EXPECT_EQ(props.deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU);
  EXPECT_GE(props.apiVersion, VK_API_VERSION_1_3);
  EXPECT_GE(props.limits.maxComputeWorkGroupCount[0], 65535u);
  EXPECT_EQ(props.limits.maxComputeWorkGroupInvocations, 1024u);
  VkPhysicalDeviceVulkan12Properties p12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
  VkPhysicalDeviceVulkan11Properties p11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  p11.pNext = &p12;
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &p11;
  vkGetPhysicalDeviceProperties2(physical_, &props2);
  EXPECT_STREQ(p12.driverName, "vksim");
  EXPECT_EQ(p12.conformanceVersion.major, 0);
  EXPECT_EQ(p11.subgroupSupportedStages, VkShaderStageFlags{VK_SHADER_STAGE_COMPUTE_BIT});
  EXPECT_TRUE(p11.subgroupSupportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT);
  EXPECT_GE(p11.subgroupSize, 4u);
}

TEST_F(Vulkan, FeatureChainsSayWhatWorks) {
  VkPhysicalDeviceTimelineSemaphoreFeatures timeline{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TIMELINE_SEMAPHORE_FEATURES};
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.pNext = &timeline;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f13;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(timeline.timelineSemaphore);
  EXPECT_TRUE(f13.synchronization2);
  EXPECT_TRUE(f13.dynamicRendering);
  EXPECT_FALSE(features.features.geometryShader);
  EXPECT_FALSE(features.features.multiViewport);
  EXPECT_TRUE(features.features.shaderInt64);
  VkFormatProperties format;
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_R8G8B8A8_UNORM, &format);
  // Transfers, sampled and storage images, texel buffers, attachments and vertex input.
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_DST_BIT, 0u);
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT, 0u);
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT, 0u);
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT, 0u);
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT, 0u);
  EXPECT_NE(format.bufferFeatures & VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT, 0u);
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_D32_SFLOAT, &format);
  EXPECT_NE(format.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, 0u);
}

// Applications ask for core-promoted extensions by name whatever the API version (issue 10,
// item 2): these must be listed, and every listed extension must be accepted by vkCreateDevice,
// alone and all together, with every feature the driver reports for it enabled.
TEST_F(Vulkan, EveryAdvertisedExtensionCanBeEnabledByName) {
  uint32_t count = 0;
  ASSERT_EQ(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, nullptr), VK_SUCCESS);
  std::vector<VkExtensionProperties> extensions(count);
  ASSERT_EQ(vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, extensions.data()),
            VK_SUCCESS);
  auto listed = [&](const char* name) {
    for (const auto& e : extensions) {
      if (std::strcmp(e.extensionName, name) == 0) return true;
    }
    return false;
  };
  for (const char* name :
       {VK_KHR_SPIRV_1_4_EXTENSION_NAME, VK_KHR_SHADER_FLOAT_CONTROLS_EXTENSION_NAME,
        VK_KHR_8BIT_STORAGE_EXTENSION_NAME, VK_KHR_16BIT_STORAGE_EXTENSION_NAME,
        VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME, VK_KHR_STORAGE_BUFFER_STORAGE_CLASS_EXTENSION_NAME,
        VK_KHR_TIMELINE_SEMAPHORE_EXTENSION_NAME, VK_KHR_BUFFER_DEVICE_ADDRESS_EXTENSION_NAME,
        VK_KHR_SYNCHRONIZATION_2_EXTENSION_NAME, VK_KHR_MAINTENANCE_1_EXTENSION_NAME,
        VK_KHR_MAINTENANCE_3_EXTENSION_NAME, VK_KHR_MAINTENANCE_4_EXTENSION_NAME,
        VK_KHR_SHADER_TERMINATE_INVOCATION_EXTENSION_NAME,
        VK_EXT_PIPELINE_CREATION_CACHE_CONTROL_EXTENSION_NAME,
        VK_KHR_SHADER_ATOMIC_INT64_EXTENSION_NAME, VK_EXT_SHADER_ATOMIC_FLOAT_EXTENSION_NAME,
        VK_EXT_SHADER_ATOMIC_FLOAT_2_EXTENSION_NAME,
        VK_KHR_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_EXTENSION_NAME,
        VK_KHR_SHADER_NON_SEMANTIC_INFO_EXTENSION_NAME}) {
    EXPECT_TRUE(listed(name)) << name << " is not listed";
  }

  // Every feature structure the driver knows, filled by the driver, chained as the request.
  VkPhysicalDeviceShaderAtomicFloatFeaturesEXT atomic_float{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_FEATURES_EXT};
  VkPhysicalDeviceShaderAtomicFloat2FeaturesEXT atomic_float2{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_2_FEATURES_EXT};
  atomic_float2.pNext = &atomic_float;
  VkPhysicalDeviceShaderSubgroupUniformControlFlowFeaturesKHR uniform_control_flow{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_SUBGROUP_UNIFORM_CONTROL_FLOW_FEATURES_KHR};
  uniform_control_flow.pNext = &atomic_float2;
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.pNext = &uniform_control_flow;
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.pNext = &f13;
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  f11.pNext = &f12;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f11;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(f12.shaderBufferInt64Atomics);
  EXPECT_TRUE(f12.shaderSharedInt64Atomics);
  EXPECT_TRUE(f13.shaderTerminateInvocation);
  EXPECT_TRUE(f13.pipelineCreationCacheControl);
  EXPECT_TRUE(atomic_float.shaderBufferFloat32AtomicAdd);
  EXPECT_TRUE(atomic_float.shaderSharedFloat64AtomicAdd);
  EXPECT_FALSE(atomic_float.shaderImageFloat32Atomics);  // no images yet
  EXPECT_TRUE(atomic_float2.shaderBufferFloat32AtomicMinMax);
  EXPECT_FALSE(atomic_float2.shaderBufferFloat16AtomicAdd);  // no 16-bit float atomics
  EXPECT_TRUE(uniform_control_flow.shaderSubgroupUniformControlFlow);
  // Capture/replay needs fixed addresses the application never asks for here (and the layer
  // wants it only with its own setup).
  f12.bufferDeviceAddressCaptureReplay = VK_FALSE;
  f12.bufferDeviceAddressMultiDevice = VK_FALSE;

  float priority = 1;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  auto create = [&](std::vector<const char*> names, const void* chain) {
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = chain;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<uint32_t>(names.size());
    info.ppEnabledExtensionNames = names.data();
    VkDevice device = VK_NULL_HANDLE;
    const VkResult result = vkCreateDevice(physical_, &info, nullptr, &device);
    if (result == VK_SUCCESS) vkDestroyDevice(device, nullptr);
    return result;
  };
  std::vector<const char*> all;
  for (const auto& e : extensions) {
    std::vector<const char*> names = {e.extensionName};
    // Device extensions that another one requires (not promoted to core, so the layer wants it).
    if (std::strcmp(e.extensionName, VK_EXT_SHADER_ATOMIC_FLOAT_2_EXTENSION_NAME) == 0) {
      names.push_back(VK_EXT_SHADER_ATOMIC_FLOAT_EXTENSION_NAME);
    }
    EXPECT_EQ(create(names, nullptr), VK_SUCCESS) << e.extensionName;
    all.push_back(e.extensionName);
  }
  EXPECT_EQ(create(all, &features), VK_SUCCESS) << "all " << all.size() << " extensions at once";
  EXPECT_TRUE(DriverMessages().empty()) << Joined(DriverMessages());
}

TEST_F(Vulkan, QueueFamiliesAreGraphicsComputeAndTransferThenComputeOnly) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
  ASSERT_EQ(count, 2u);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
  EXPECT_NE(families[0].queueFlags & VK_QUEUE_GRAPHICS_BIT, 0u);
  EXPECT_NE(families[0].queueFlags & VK_QUEUE_COMPUTE_BIT, 0u);
  EXPECT_NE(families[0].queueFlags & VK_QUEUE_TRANSFER_BIT, 0u);
  EXPECT_EQ(families[1].queueFlags & VK_QUEUE_GRAPHICS_BIT, 0u);
  EXPECT_NE(families[1].queueFlags & VK_QUEUE_COMPUTE_BIT, 0u);
  EXPECT_EQ(families[0].timestampValidBits, 64u);
}

TEST_F(Vulkan, DeviceCreationRejectsUnsupportedFeaturesAndExtensions) {
  if (ValidationRequested()) GTEST_SKIP() << "asking for missing features is invalid usage";
  float priority = 1;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures features{};
  features.geometryShader = VK_TRUE;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.pEnabledFeatures = &features;
  VkDevice device = VK_NULL_HANDLE;
  testing::internal::CaptureStderr();
  EXPECT_EQ(vkCreateDevice(physical_, &info, nullptr, &device), VK_ERROR_FEATURE_NOT_PRESENT);
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  f11.multiview = VK_TRUE;  // not offered yet
  info.pEnabledFeatures = nullptr;
  info.pNext = &f11;
  EXPECT_EQ(vkCreateDevice(physical_, &info, nullptr, &device), VK_ERROR_FEATURE_NOT_PRESENT);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("vksim: "), std::string::npos);
  // The same findings reach the application's messengers, the chained one included.
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "feature is not supported")) << Joined(DriverMessages());
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "feature is not supported", true));
  EXPECT_EQ(DriverMessages().size(), 2u) << Joined(DriverMessages());
  // The loader's own lines about the failure ("terminator_CreateDevice: Failed in ICD ...").
  ExpectOthersSaid("CreateDevice");
}

TEST_F(Vulkan, MappedPointerIsTheAllocationItself) {
  Buffer b = MakeBuffer(4096);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(b.mapped) % 64, 0u);
  b.As<uint32_t>()[10] = 0xdeadbeef;
  vkUnmapMemory(device_, b.memory);
  void* again = nullptr;
  ASSERT_EQ(vkMapMemory(device_, b.memory, 16, VK_WHOLE_SIZE, 0, &again), VK_SUCCESS);
  EXPECT_EQ(static_cast<std::byte*>(again), static_cast<std::byte*>(b.mapped) + 16);
  EXPECT_EQ(static_cast<uint32_t*>(again)[6], 0xdeadbeefu);
  vkUnmapMemory(device_, b.memory);
  ASSERT_EQ(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &again), VK_SUCCESS);
}

TEST_F(Vulkan, AllocationBeyondTheHeapFailsCleanly) {
  // Two allocations of just over half the heap: the first fits, the second cannot.
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = memory_properties_.memoryHeaps[0].size / 2 + 4096;
  VkDeviceMemory first = VK_NULL_HANDLE, second = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &first), VK_SUCCESS);
  EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &second), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  vkFreeMemory(device_, first, nullptr);
  ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &second), VK_SUCCESS);  // room again
  vkFreeMemory(device_, second, nullptr);
}

TEST_F(Vulkan, UnsupportedImagesAreRefusedOutLoud) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = VK_FORMAT_BC1_RGB_UNORM_BLOCK;  // block-compressed: cannot be rendered to
  info.extent = {8, 8, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  VkImage image = VK_NULL_HANDLE;
  if (ValidationRequested()) GTEST_SKIP() << "invalid usage by design (no format supports it)";
  // VK_EXT_debug_report callbacks hear the driver too (the loader forwards their creation).
  auto create = reinterpret_cast<PFN_vkCreateDebugReportCallbackEXT>(
      vkGetInstanceProcAddr(instance_, "vkCreateDebugReportCallbackEXT"));
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugReportCallbackEXT>(
      vkGetInstanceProcAddr(instance_, "vkDestroyDebugReportCallbackEXT"));
  ASSERT_NE(create, nullptr);
  struct Heard {
    std::mutex mutex;
    std::vector<std::string> messages;
  } heard;
  VkDebugReportCallbackCreateInfoEXT report{VK_STRUCTURE_TYPE_DEBUG_REPORT_CALLBACK_CREATE_INFO_EXT};
  report.flags = VK_DEBUG_REPORT_ERROR_BIT_EXT;
  report.pfnCallback = [](VkDebugReportFlagsEXT, VkDebugReportObjectTypeEXT, uint64_t, size_t,
                          int32_t, const char* prefix, const char* message, void* user) -> VkBool32 {
    auto* h = static_cast<Heard*>(user);
    std::lock_guard lock(h->mutex);
    h->messages.push_back(std::string(prefix) + ": " + message);
    return VK_FALSE;
  };
  report.pUserData = &heard;
  VkDebugReportCallbackEXT callback = VK_NULL_HANDLE;
  ASSERT_EQ(create(instance_, &report, nullptr, &callback), VK_SUCCESS);
  testing::internal::CaptureStderr();
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("vksim: vkCreateImage: "), std::string::npos);
  destroy(instance_, callback, nullptr);
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_FEATURE_NOT_PRESENT);
  ASSERT_EQ(heard.messages.size(), 1u);  // none after the callback was destroyed
  EXPECT_EQ(heard.messages[0].rfind("vksim: vksim: vkCreateImage: VUID-VkImageCreateInfo-"
                                    "imageCreateMaxMipLevels-02251: VK_FORMAT_BC1_RGB_UNORM_BLOCK", 0),
            0u);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "VK_FORMAT_BC1_RGB_UNORM_BLOCK with this type, tiling, usage and flags is not supported"));
}

TEST_F(Vulkan, FillUpdateCopyRecordedOnceSubmittedTwice) {
  Buffer a = MakeBuffer(1024), b = MakeBuffer(1024), c = MakeBuffer(1024);
  std::memset(a.mapped, 0, 1024);
  VkCommandBuffer cb = BeginCommands();
  vkCmdFillBuffer(cb, a.buffer, 0, VK_WHOLE_SIZE, 0x01020304u);
  const uint32_t words[4] = {7, 8, 9, 10};
  vkCmdUpdateBuffer(cb, a.buffer, 16, sizeof(words), words);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1,
                       &barrier, 0, nullptr, 0, nullptr);
  VkBufferCopy region{0, 256, 512};
  vkCmdCopyBuffer(cb, a.buffer, b.buffer, 1, &region);
  VkBufferCopy2 region2{VK_STRUCTURE_TYPE_BUFFER_COPY_2, nullptr, 0, 0, 1024};
  VkCopyBufferInfo2 copy2{VK_STRUCTURE_TYPE_COPY_BUFFER_INFO_2};
  copy2.srcBuffer = b.buffer;
  copy2.dstBuffer = c.buffer;
  copy2.regionCount = 1;
  copy2.pRegions = &region2;
  VkMemoryBarrier2 barrier2{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier2.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  barrier2.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  barrier2.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  barrier2.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier2;
  vkCmdPipelineBarrier2(cb, &dependency);
  vkCmdCopyBuffer2(cb, &copy2);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
  SubmitAndWait(cb);
  const uint32_t* out = c.As<uint32_t>();
  EXPECT_EQ(out[0], 0u);             // before the copied range
  EXPECT_EQ(out[64], 0x01020304u);   // byte 256 = a[0]
  EXPECT_EQ(out[68], 7u);            // a[16..32) came from vkCmdUpdateBuffer
  EXPECT_EQ(out[71], 10u);
  EXPECT_EQ(out[64 + 127], 0x01020304u);
  EXPECT_EQ(out[64 + 128], 0u);      // past the 512 copied bytes
  // The same recording runs again and sees the memory as it is now.
  std::memset(b.mapped, 0xff, 1024);
  std::memset(c.mapped, 0, 1024);
  SubmitAndWait(cb);
  EXPECT_EQ(out[0], 0xffffffffu);
  EXPECT_EQ(out[68], 7u);
}

TEST_F(Vulkan, FenceWaitsHonourTheirTimeouts) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence unsignaled, signaled;
  ASSERT_EQ(vkCreateFence(device_, &info, nullptr, &unsignaled), VK_SUCCESS);
  info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  ASSERT_EQ(vkCreateFence(device_, &info, nullptr, &signaled), VK_SUCCESS);
  EXPECT_EQ(vkGetFenceStatus(device_, unsignaled), VK_NOT_READY);
  EXPECT_EQ(vkGetFenceStatus(device_, signaled), VK_SUCCESS);
  // Only lower bounds on time: a wait may not return before its timeout, but how much later it
  // returns depends on the machine's load, so no test decides on that.
  EXPECT_EQ(vkWaitForFences(device_, 1, &unsignaled, VK_TRUE, 0), VK_TIMEOUT);
  const auto start = Clock::now();
  EXPECT_EQ(vkWaitForFences(device_, 1, &unsignaled, VK_TRUE, 30'000'000), VK_TIMEOUT);
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(30));
  VkFence both[2] = {unsignaled, signaled};
  EXPECT_EQ(vkWaitForFences(device_, 2, both, VK_FALSE, 0), VK_SUCCESS);  // any
  EXPECT_EQ(vkWaitForFences(device_, 2, both, VK_TRUE, 0), VK_TIMEOUT);   // all
  // An empty submission signals its fence once the queue gets there.
  ASSERT_EQ(vkQueueSubmit(queue_, 0, nullptr, unsignaled), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(device_, 1, &unsignaled, VK_TRUE, UINT64_MAX), VK_SUCCESS);
  ASSERT_EQ(vkResetFences(device_, 2, both), VK_SUCCESS);
  EXPECT_EQ(vkGetFenceStatus(device_, signaled), VK_NOT_READY);
  vkDestroyFence(device_, unsignaled, nullptr);
  vkDestroyFence(device_, signaled, nullptr);
}

class TimelineTest : public Vulkan {
 protected:
  VkSemaphore MakeTimeline(uint64_t initial) {
    VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
    type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
    type.initialValue = initial;
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    info.pNext = &type;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateSemaphore(device_, &info, nullptr, &semaphore), VK_SUCCESS);
    return semaphore;
  }
  VkResult WaitValue(VkSemaphore semaphore, uint64_t value, uint64_t timeout) {
    VkSemaphoreWaitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
    wait.semaphoreCount = 1;
    wait.pSemaphores = &semaphore;
    wait.pValues = &value;
    return vkWaitSemaphores(device_, &wait, timeout);
  }
};

TEST_F(TimelineTest, HostSignalReleasesAQueueWaitingOnIt) {
  VkSemaphore timeline = MakeTimeline(1);
  Buffer a = MakeBuffer(256);
  VkCommandBuffer cb = BeginCommands();
  vkCmdFillBuffer(cb, a.buffer, 0, VK_WHOLE_SIZE, 42);
  vkEndCommandBuffer(cb);
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = timeline;
  wait.value = 2;
  wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSemaphoreSubmitInfo signal = wait;
  signal.value = 3;
  VkCommandBufferSubmitInfo cb_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cb_info.commandBuffer = cb;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cb_info;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  ASSERT_EQ(vkQueueSubmit2(queue_, 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
  EXPECT_EQ(WaitValue(timeline, 3, 20'000'000), VK_TIMEOUT);
  EXPECT_EQ(a.As<uint32_t>()[0], 0u);
  uint64_t value = 0;
  ASSERT_EQ(vkGetSemaphoreCounterValue(device_, timeline, &value), VK_SUCCESS);
  EXPECT_EQ(value, 1u);
  VkSemaphoreSignalInfo host{VK_STRUCTURE_TYPE_SEMAPHORE_SIGNAL_INFO};
  host.semaphore = timeline;
  host.value = 2;
  ASSERT_EQ(vkSignalSemaphore(device_, &host), VK_SUCCESS);
  EXPECT_EQ(WaitValue(timeline, 3, UINT64_MAX), VK_SUCCESS);
  EXPECT_EQ(a.As<uint32_t>()[63], 42u);
  vkQueueWaitIdle(queue_);
  vkDestroySemaphore(device_, timeline, nullptr);
}

TEST_F(TimelineTest, OrdersWorkAcrossTwoQueues) {
  VkQueue compute_only = VK_NULL_HANDLE;
  vkGetDeviceQueue(device_, 1, 0, &compute_only);
  ASSERT_NE(compute_only, VK_NULL_HANDLE);
  VkSemaphore timeline = MakeTimeline(0);
  Buffer a = MakeBuffer(256), b = MakeBuffer(256);
  // Queue 0 copies a -> b after value 1; queue 1 fills a, then signals 1 after a delay.
  VkCommandBuffer copy = BeginCommands();
  VkBufferCopy region{0, 0, 256};
  vkCmdCopyBuffer(copy, a.buffer, b.buffer, 1, &region);
  vkEndCommandBuffer(copy);
  VkCommandBuffer fill = BeginCommands(VK_COMMAND_BUFFER_LEVEL_PRIMARY, compute_pool_);
  vkCmdFillBuffer(fill, a.buffer, 0, VK_WHOLE_SIZE, 7);
  vkEndCommandBuffer(fill);
  uint64_t one = 1;
  VkTimelineSemaphoreSubmitInfo wait_values{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
  wait_values.waitSemaphoreValueCount = 1;
  wait_values.pWaitSemaphoreValues = &one;
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo first{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  first.pNext = &wait_values;
  first.waitSemaphoreCount = 1;
  first.pWaitSemaphores = &timeline;
  first.pWaitDstStageMask = &stage;
  first.commandBufferCount = 1;
  first.pCommandBuffers = &copy;
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &first, VK_NULL_HANDLE), VK_SUCCESS);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(b.As<uint32_t>()[0], 0u);  // still waiting
  VkTimelineSemaphoreSubmitInfo signal_values{VK_STRUCTURE_TYPE_TIMELINE_SEMAPHORE_SUBMIT_INFO};
  signal_values.signalSemaphoreValueCount = 1;
  signal_values.pSignalSemaphoreValues = &one;
  VkSubmitInfo second{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  second.pNext = &signal_values;
  second.commandBufferCount = 1;
  second.pCommandBuffers = &fill;
  second.signalSemaphoreCount = 1;
  second.pSignalSemaphores = &timeline;
  ASSERT_EQ(vkQueueSubmit(compute_only, 1, &second, VK_NULL_HANDLE), VK_SUCCESS);
  ASSERT_EQ(vkQueueWaitIdle(queue_), VK_SUCCESS);
  EXPECT_EQ(b.As<uint32_t>()[0], 7u);
  EXPECT_EQ(b.As<uint32_t>()[63], 7u);
  vkDestroySemaphore(device_, timeline, nullptr);
}

TEST_F(Vulkan, BinarySemaphoreChainsTwoSubmissions) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore;
  ASSERT_EQ(vkCreateSemaphore(device_, &info, nullptr, &semaphore), VK_SUCCESS);
  VkQueue other;
  vkGetDeviceQueue(device_, 0, 1, &other);
  Buffer a = MakeBuffer(64), b = MakeBuffer(64);
  VkCommandBuffer fill = BeginCommands();
  vkCmdFillBuffer(fill, a.buffer, 0, VK_WHOLE_SIZE, 5);
  vkEndCommandBuffer(fill);
  VkCommandBuffer copy = BeginCommands();
  VkBufferCopy region{0, 0, 64};
  vkCmdCopyBuffer(copy, a.buffer, b.buffer, 1, &region);
  vkEndCommandBuffer(copy);
  VkSubmitInfo signal{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  signal.commandBufferCount = 1;
  signal.pCommandBuffers = &fill;
  signal.signalSemaphoreCount = 1;
  signal.pSignalSemaphores = &semaphore;
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &signal, VK_NULL_HANDLE), VK_SUCCESS);
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo wait{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  wait.waitSemaphoreCount = 1;
  wait.pWaitSemaphores = &semaphore;
  wait.pWaitDstStageMask = &stage;
  wait.commandBufferCount = 1;
  wait.pCommandBuffers = &copy;
  ASSERT_EQ(vkQueueSubmit(other, 1, &wait, VK_NULL_HANDLE), VK_SUCCESS);
  ASSERT_EQ(vkDeviceWaitIdle(device_), VK_SUCCESS);
  EXPECT_EQ(b.As<uint32_t>()[15], 5u);
  vkDestroySemaphore(device_, semaphore, nullptr);
}

TEST_F(Vulkan, HostSetEventReleasesWaitEvents) {
  VkEventCreateInfo info{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
  VkEvent event;
  ASSERT_EQ(vkCreateEvent(device_, &info, nullptr, &event), VK_SUCCESS);
  EXPECT_EQ(vkGetEventStatus(device_, event), VK_EVENT_RESET);
  Buffer a = MakeBuffer(64);
  VkCommandBuffer cb = BeginCommands();
  vkCmdWaitEvents(cb, 1, &event, VK_PIPELINE_STAGE_HOST_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                  nullptr, 0, nullptr, 0, nullptr);
  vkCmdFillBuffer(cb, a.buffer, 0, VK_WHOLE_SIZE, 9);
  vkCmdResetEvent(cb, event, VK_PIPELINE_STAGE_TRANSFER_BIT);
  vkEndCommandBuffer(cb);
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  vkCreateFence(device_, &fence_info, nullptr, &fence);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  ASSERT_EQ(vkQueueSubmit(queue_, 1, &submit, fence), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(device_, 1, &fence, VK_TRUE, 20'000'000), VK_TIMEOUT);
  EXPECT_EQ(a.As<uint32_t>()[0], 0u);
  ASSERT_EQ(vkSetEvent(device_, event), VK_SUCCESS);
  EXPECT_EQ(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), VK_SUCCESS);
  EXPECT_EQ(a.As<uint32_t>()[0], 9u);
  EXPECT_EQ(vkGetEventStatus(device_, event), VK_EVENT_RESET);  // reset by the command buffer
  vkDestroyFence(device_, fence, nullptr);
  vkDestroyEvent(device_, event, nullptr);
}

TEST_F(Vulkan, TimestampsAreNanosecondsInOrder) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2;
  VkQueryPool pool;
  ASSERT_EQ(vkCreateQueryPool(device_, &info, nullptr, &pool), VK_SUCCESS);
  vkResetQueryPool(device_, pool, 0, 2);
  uint64_t results[4] = {};
  EXPECT_EQ(vkGetQueryPoolResults(device_, pool, 0, 2, sizeof(results), results, 16,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT),
            VK_NOT_READY);
  Buffer a = MakeBuffer(1 << 20), out = MakeBuffer(64);
  VkCommandBuffer cb = BeginCommands();
  vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 0);
  vkCmdFillBuffer(cb, a.buffer, 0, VK_WHOLE_SIZE, 1);
  vkCmdWriteTimestamp(cb, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool, 1);
  vkCmdCopyQueryPoolResults(cb, pool, 0, 2, out.buffer, 0, 8, VK_QUERY_RESULT_64_BIT);
  vkEndCommandBuffer(cb);
  auto before = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    Clock::now().time_since_epoch()).count();
  SubmitAndWait(cb);
  ASSERT_EQ(vkGetQueryPoolResults(device_, pool, 0, 2, sizeof(results), results, 16,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT |
                                      VK_QUERY_RESULT_WITH_AVAILABILITY_BIT),
            VK_SUCCESS);
  EXPECT_EQ(results[1], 1u);
  EXPECT_EQ(results[3], 1u);
  EXPECT_GE(results[0], static_cast<uint64_t>(before));
  EXPECT_GT(results[2], results[0]);  // a megabyte fill takes more than a nanosecond
  EXPECT_EQ(out.As<uint64_t>()[0], results[0]);
  EXPECT_EQ(out.As<uint64_t>()[1], results[2]);
  vkDestroyQueryPool(device_, pool, nullptr);
}

TEST_F(Vulkan, SecondaryCommandBuffersExecuteInline) {
  Buffer a = MakeBuffer(64), b = MakeBuffer(64);
  VkCommandBuffer secondary = BeginCommands(VK_COMMAND_BUFFER_LEVEL_SECONDARY);
  vkCmdFillBuffer(secondary, a.buffer, 0, VK_WHOLE_SIZE, 3);
  vkEndCommandBuffer(secondary);
  VkCommandBuffer primary = BeginCommands();
  vkCmdExecuteCommands(primary, 1, &secondary);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  vkCmdPipelineBarrier(primary, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                       1, &barrier, 0, nullptr, 0, nullptr);
  VkBufferCopy region{0, 0, 32};
  vkCmdCopyBuffer(primary, a.buffer, b.buffer, 1, &region);
  vkEndCommandBuffer(primary);
  SubmitAndWait(primary);
  EXPECT_EQ(b.As<uint32_t>()[7], 3u);
  EXPECT_EQ(b.As<uint32_t>()[8], 0u);
}

TEST_F(Vulkan, ResetCommandBufferForgetsItsCommands) {
  Buffer a = MakeBuffer(64);
  VkCommandBuffer cb = BeginCommands();
  vkCmdFillBuffer(cb, a.buffer, 0, VK_WHOLE_SIZE, 1);
  vkEndCommandBuffer(cb);
  ASSERT_EQ(vkResetCommandBuffer(cb, 0), VK_SUCCESS);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cb, &begin);
  vkCmdFillBuffer(cb, a.buffer, 0, 16, 2);
  vkEndCommandBuffer(cb);
  SubmitAndWait(cb);
  EXPECT_EQ(a.As<uint32_t>()[0], 2u);
  EXPECT_EQ(a.As<uint32_t>()[4], 0u);
}

TEST_F(Vulkan, InvalidSpirvIsRejectedWithAVksimMessage) {
  if (ValidationRequested()) GTEST_SKIP() << "the layer rightly rejects the module itself";
  const uint32_t words[] = {0x07230203, 0x00010000, 0, 1, 0, 0xdeadbeef};
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = sizeof(words);
  info.pCode = words;
  VkShaderModule module = VK_NULL_HANDLE;
  testing::internal::CaptureStderr();
  EXPECT_NE(vkCreateShaderModule(device_, &info, nullptr, &module), VK_SUCCESS);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("vksim: vkCreateShaderModule: invalid SPIR-V"), std::string::npos) << err;
  EXPECT_EQ(module, VK_NULL_HANDLE);
  // The application's messengers hear it as a validation error with vksim's message id.
  const std::string said = "vksim: vkCreateShaderModule: invalid SPIR-V module:";
  EXPECT_TRUE(DriverSaid("vksim-invalid-shader", said)) << Joined(DriverMessages());
  EXPECT_TRUE(DriverSaid("vksim-invalid-shader", said, true)) << Joined(DriverMessages(true));
}

TEST_F(Vulkan, PipelineCacheDataHasTheStandardHeaderAndRoundTrips) {
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache;
  ASSERT_EQ(vkCreatePipelineCache(device_, &info, nullptr, &cache), VK_SUCCESS);
  size_t size = 0;
  ASSERT_EQ(vkGetPipelineCacheData(device_, cache, &size, nullptr), VK_SUCCESS);
  ASSERT_GE(size, sizeof(VkPipelineCacheHeaderVersionOne));
  std::vector<std::byte> data(size);
  ASSERT_EQ(vkGetPipelineCacheData(device_, cache, &size, data.data()), VK_SUCCESS);
  VkPipelineCacheHeaderVersionOne header;
  std::memcpy(&header, data.data(), sizeof(header));
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_, &props);
  EXPECT_EQ(header.headerSize, 32u);
  EXPECT_EQ(header.headerVersion, VK_PIPELINE_CACHE_HEADER_VERSION_ONE);
  EXPECT_EQ(std::memcmp(header.pipelineCacheUUID, props.pipelineCacheUUID, VK_UUID_SIZE), 0);
  info.initialDataSize = size;
  info.pInitialData = data.data();
  VkPipelineCache restored;
  ASSERT_EQ(vkCreatePipelineCache(device_, &info, nullptr, &restored), VK_SUCCESS);
  ASSERT_EQ(vkMergePipelineCaches(device_, restored, 1, &cache), VK_SUCCESS);
  vkDestroyPipelineCache(device_, restored, nullptr);
  vkDestroyPipelineCache(device_, cache, nullptr);
}

TEST_F(Vulkan, DescriptorPoolsHonourMaxSetsAndUpdatesWork) {
  VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout_info.bindingCount = 2;
  layout_info.pBindings = bindings;
  VkDescriptorSetLayout layout;
  ASSERT_EQ(vkCreateDescriptorSetLayout(device_, &layout_info, nullptr, &layout), VK_SUCCESS);
  VkDescriptorSetLayoutSupport support{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_SUPPORT};
  vkGetDescriptorSetLayoutSupport(device_, &layout_info, &support);
  EXPECT_TRUE(support.supported);
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                   {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 2}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool_info.maxSets = 2;
  pool_info.poolSizeCount = 2;
  pool_info.pPoolSizes = sizes;
  VkDescriptorPool pool;
  ASSERT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool), VK_SUCCESS);
  VkDescriptorSetLayout layouts[2] = {layout, layout};
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 2;
  alloc.pSetLayouts = layouts;
  VkDescriptorSet sets[2];
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, sets), VK_SUCCESS);
  Buffer a = MakeBuffer(256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  VkDescriptorBufferInfo infos[2] = {{a.buffer, 0, 128}, {a.buffer, 0, 64}};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                    {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = sets[0];
  writes[0].dstBinding = 0;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[0].pBufferInfo = &infos[0];
  writes[1] = writes[0];
  writes[1].dstBinding = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
  writes[1].pBufferInfo = &infos[1];
  VkCopyDescriptorSet copy{VK_STRUCTURE_TYPE_COPY_DESCRIPTOR_SET};
  copy.srcSet = sets[0];
  copy.dstSet = sets[1];
  copy.descriptorCount = 1;
  vkUpdateDescriptorSets(device_, 2, writes, 0, nullptr);
  vkUpdateDescriptorSets(device_, 0, nullptr, 1, &copy);
  ASSERT_EQ(vkFreeDescriptorSets(device_, pool, 1, &sets[1]), VK_SUCCESS);
  alloc.descriptorSetCount = 1;
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, &sets[1]), VK_SUCCESS);
  if (!ValidationRequested()) {  // asking past maxSets is the test, and invalid usage
    VkDescriptorSet third = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateDescriptorSets(device_, &alloc, &third), VK_ERROR_OUT_OF_POOL_MEMORY);
  }
  ASSERT_EQ(vkResetDescriptorPool(device_, pool, 0), VK_SUCCESS);
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &alloc, sets), VK_SUCCESS);
  vkDestroyDescriptorPool(device_, pool, nullptr);
  vkDestroyDescriptorSetLayout(device_, layout, nullptr);
}

TEST(IcdLibrary, ExportsOnlyTheLoaderInterface) {
  void* library = dlopen(VKSIM_ICD_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(library, nullptr) << dlerror();
  EXPECT_NE(dlsym(library, "vk_icdNegotiateLoaderICDInterfaceVersion"), nullptr);
  EXPECT_NE(dlsym(library, "vk_icdGetInstanceProcAddr"), nullptr);
  EXPECT_NE(dlsym(library, "vk_icdGetPhysicalDeviceProcAddr"), nullptr);
  EXPECT_EQ(dlsym(library, "vkCreateInstance"), nullptr);
  EXPECT_EQ(dlsym(library, "vkGetInstanceProcAddr"), nullptr);
  auto negotiate = reinterpret_cast<PFN_vk_icdNegotiateLoaderICDInterfaceVersion>(
      dlsym(library, "vk_icdNegotiateLoaderICDInterfaceVersion"));
  uint32_t version = 7;
  ASSERT_EQ(negotiate(&version), VK_SUCCESS);
  EXPECT_EQ(version, 5u);
  dlclose(library);
}

}  // namespace
}  // namespace vksim::test
