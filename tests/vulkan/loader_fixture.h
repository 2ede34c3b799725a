// A gtest fixture that reaches vksim the way an application does: through the system Vulkan
// loader, with VK_DRIVER_FILES naming the build tree's manifest (VKSIM_ICD_MANIFEST, a compile
// definition). The instance always enables VK_EXT_debug_utils and VK_EXT_debug_report and has
// two messengers, one chained into VkInstanceCreateInfo and one created afterwards, so tests can
// check what the driver itself reports (messages whose pMessageIdName starts with "vksim").
// With VKSIM_TEST_VALIDATION=1 in the environment it also enables VK_LAYER_KHRONOS_validation;
// any test during which anything but vksim says something at warning level or above fails.
#pragma once

#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

namespace vksim::test {

// VKSIM_TEST_DRIVER=<manifest> points the tests at another driver instead, to check a test
// itself (e.g. lavapipe: /usr/share/vulkan/icd.d/lvp_icd.x86_64.json); tests of what vksim
// alone reports then fail, the others must pass.
inline void PointLoaderAtVksim() {
  const char* other = std::getenv("VKSIM_TEST_DRIVER");
  const char* manifest = other != nullptr && *other != '\0' ? other : VKSIM_ICD_MANIFEST;
  setenv("VK_DRIVER_FILES", manifest, 1);
  setenv("VK_ICD_FILENAMES", manifest, 1);  // older loaders
}

inline bool ValidationRequested() {
  const char* v = std::getenv("VKSIM_TEST_VALIDATION");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
  template <typename T>
  T* As() const {
    return static_cast<T*>(mapped);
  }
};

class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PointLoaderAtVksim();
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "vksim-vulkan-test";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                                VK_EXT_DEBUG_REPORT_EXTENSION_NAME};
    info.enabledExtensionCount = 2;
    info.ppEnabledExtensionNames = extensions;
    if (ValidationRequested()) {
      info.enabledLayerCount = 1;
      info.ppEnabledLayerNames = &layer;
    }
    VkDebugUtilsMessengerCreateInfoEXT messenger_info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                     VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
    messenger_info.pfnUserCallback = &OnMessage;
    messenger_info.pUserData = &chained_;
    info.pNext = &messenger_info;
    ASSERT_EQ(vkCreateInstance(&info, nullptr, &instance_), VK_SUCCESS);
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    ASSERT_NE(create, nullptr);
    messenger_info.pUserData = &created_;
    ASSERT_EQ(create(instance_, &messenger_info, nullptr, &messenger_), VK_SUCCESS);
    uint32_t count = 1;
    ASSERT_EQ(vkEnumeratePhysicalDevices(instance_, &count, &physical_), VK_SUCCESS);
    ASSERT_EQ(count, 1u);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_properties_);
    uint32_t families = 0;  // the validation layer wants these queried before vkCreateDevice
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &families, nullptr);
    std::vector<VkQueueFamilyProperties> family_properties(families);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &families, family_properties.data());
    CreateDevice();
  }

  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device_);
      for (auto& b : buffers_) {
        vkDestroyBuffer(device_, b.buffer, nullptr);
        vkFreeMemory(device_, b.memory, nullptr);
      }
      if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, pool_, nullptr);
      if (compute_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, compute_pool_, nullptr);
      vkDestroyDevice(device_, nullptr);
    }
    if (messenger_ != VK_NULL_HANDLE) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
      destroy(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
    for (Messages* m : {&chained_, &created_}) {
      std::lock_guard lock(m->mutex);
      EXPECT_TRUE(m->others.empty()) << "a layer or the loader said: " << m->others.front();
    }
  }

  // What the messengers heard. `driver`: vksim's own messages, as "<id>: <message>".
  struct Messages {
    std::mutex mutex;
    std::vector<std::string> driver;
    std::vector<std::string> others;
  };
  // The driver's messages so far, from the chained (`chained`) or the created messenger.
  std::vector<std::string> DriverMessages(bool chained = false) {
    Messages& m = chained ? chained_ : created_;
    std::lock_guard lock(m.mutex);
    return m.driver;
  }
  // True when one of the driver's messages has `id` and contains `text`.
  bool DriverSaid(const std::string& id, const std::string& text, bool chained = false) {
    for (const std::string& m : DriverMessages(chained)) {
      if (m.rfind(id + ": ", 0) == 0 && m.find(text) != std::string::npos) return true;
    }
    return false;
  }
  // Checks that the loader (or a layer) said something containing `text` to one of the
  // messengers, and forgets all such messages, so that TearDown does not count expected ones.
  void ExpectOthersSaid(const std::string& text) {
    size_t forgotten = 0;
    for (Messages* m : {&chained_, &created_}) {
      std::lock_guard lock(m->mutex);
      forgotten += std::erase_if(
          m->others, [&](const std::string& s) { return s.find(text) != std::string::npos; });
    }
    EXPECT_GT(forgotten, 0u) << "nobody said " << text;
  }
  static std::string Joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& line : lines) all += line + "\n";
    return all;
  }

  // Features a test fixture adds to those CreateDevice always enables.
  virtual void RequestFeatures(VkPhysicalDeviceFeatures&, VkPhysicalDeviceVulkan12Features&) {}
  // Device extensions and Vulkan 1.3 features a test fixture adds, and feature structures it
  // chains (`*next`: the head of its own chain; the fixture keeps the structures alive).
  virtual void RequestExtensions(std::vector<const char*>&, VkPhysicalDeviceVulkan13Features&,
                                 void** /*next*/) {}

  // Device with every queue of both families, timeline semaphores and synchronization2 on.
  void CreateDevice() {
    float priorities[4] = {1, 1, 1, 1};
    VkDeviceQueueCreateInfo queues[2] = {{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO},
                                         {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO}};
    // vksim has two families (two queues in the first); another driver checked with
    // VKSIM_TEST_DRIVER gets what it has.
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, families.data());
    queues[0].queueFamilyIndex = 0;
    queues[0].queueCount = std::min(2u, families[0].queueCount);
    queues[0].pQueuePriorities = priorities;
    queues[1].queueFamilyIndex = 1;
    queues[1].queueCount = 1;
    queues[1].pQueuePriorities = priorities;
    const uint32_t queue_families = std::min(2u, family_count);
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.synchronization2 = VK_TRUE;
    f13.subgroupSizeControl = VK_TRUE;
    f13.maintenance4 = VK_TRUE;  // glslang for Vulkan 1.3 emits LocalSizeId, which needs it
    f13.pipelineCreationCacheControl = VK_TRUE;
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    f12.pNext = &f13;
    f12.timelineSemaphore = VK_TRUE;
    f12.hostQueryReset = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &f12;
    features.features.pipelineStatisticsQuery = VK_TRUE;
    RequestFeatures(features.features, f12);
    std::vector<const char*> extensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    RequestExtensions(extensions, f13, &f13.pNext);
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = queue_families;
    info.pQueueCreateInfos = queues;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    ASSERT_EQ(vkCreateDevice(physical_, &info, nullptr, &device_), VK_SUCCESS);
    vkGetDeviceQueue(device_, 0, 0, &queue_);
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    ASSERT_EQ(vkCreateCommandPool(device_, &pool, nullptr, &pool_), VK_SUCCESS);
    pool.queueFamilyIndex = queue_families - 1;
    ASSERT_EQ(vkCreateCommandPool(device_, &pool, nullptr, &compute_pool_), VK_SUCCESS);
  }

  uint32_t MemoryType(VkMemoryPropertyFlags wanted) const {
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
      if ((memory_properties_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    }
    ADD_FAILURE() << "no memory type with flags " << wanted;
    return 0;
  }

  // A host-visible buffer, mapped for its whole life; freed in TearDown.
  // `memory_flags`: VkMemoryAllocateFlagsInfo flags (VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT).
  Buffer MakeBuffer(VkDeviceSize size, VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    VkMemoryAllocateFlags memory_flags = 0) {
    Buffer b;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    EXPECT_EQ(vkCreateBuffer(device_, &info, nullptr, &b.buffer), VK_SUCCESS);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, b.buffer, &req);
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = memory_flags;
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.pNext = memory_flags != 0 ? &flags : nullptr;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = MemoryType(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                       VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &b.memory), VK_SUCCESS);
    EXPECT_EQ(vkBindBufferMemory(device_, b.buffer, b.memory, 0), VK_SUCCESS);
    EXPECT_EQ(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), VK_SUCCESS);
    buffers_.push_back(b);
    return b;
  }

  // A command buffer in the recording state, from the pool of family 0 (or `pool`).
  VkCommandBuffer BeginCommands(VkCommandBufferLevel level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                VkCommandPool pool = VK_NULL_HANDLE) {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool != VK_NULL_HANDLE ? pool : pool_;
    info.level = level;
    info.commandBufferCount = 1;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    EXPECT_EQ(vkAllocateCommandBuffers(device_, &info, &cb), VK_SUCCESS);
    VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    if (level == VK_COMMAND_BUFFER_LEVEL_SECONDARY) begin.pInheritanceInfo = &inheritance;
    EXPECT_EQ(vkBeginCommandBuffer(cb, &begin), VK_SUCCESS);
    return cb;
  }

  // Ends, submits and waits for `cb` on `queue` (default: queue 0 of family 0).
  void SubmitAndWait(VkCommandBuffer cb, VkQueue queue = VK_NULL_HANDLE) {
    if (queue == VK_NULL_HANDLE) queue = queue_;
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cb;
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    ASSERT_EQ(vkCreateFence(device_, &fence_info, nullptr, &fence), VK_SUCCESS);
    ASSERT_EQ(vkQueueSubmit(queue, 1, &submit, fence), VK_SUCCESS);
    EXPECT_EQ(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX), VK_SUCCESS);
    vkDestroyFence(device_, fence, nullptr);
  }

  static std::vector<uint32_t> ReadSpirv(const std::string& path) {
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    EXPECT_TRUE(file) << "cannot open " << path;
    std::vector<uint32_t> words(static_cast<size_t>(file.tellg()) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
    return words;
  }

  static VKAPI_ATTR VkBool32 VKAPI_CALL OnMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* user) {
    auto* m = static_cast<Messages*>(user);
    const std::string id = data->pMessageIdName != nullptr ? data->pMessageIdName : "";
    const std::string text = data->pMessage != nullptr ? data->pMessage : "?";
    std::lock_guard lock(m->mutex);
    (id.rfind("vksim", 0) == 0 ? m->driver : m->others).push_back(id + ": " + text);
    return VK_FALSE;
  }

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;          // queue family 0
  VkCommandPool compute_pool_ = VK_NULL_HANDLE;  // queue family 1
  std::vector<Buffer> buffers_;
  Messages chained_;  // heard by the messenger chained into VkInstanceCreateInfo
  Messages created_;  // heard by the one from vkCreateDebugUtilsMessengerEXT
};

}  // namespace vksim::test
