// Multi-threaded stress test of the ICD through the loader (issue 4, "Threads"): several threads,
// each with its own command pool, shader modules, pipelines, descriptor pool and sets, record
// and submit thousands of small dispatches in total, a few in flight per thread, and check each
// dispatch's result after its fence. Two variants: one queue per thread (the driver must cope
// with submissions on several queues at once), and all threads on one queue behind a mutex
// (Vulkan's external-synchronization rule for VkQueue). Under VK_LAYER_KHRONOS_validation its
// thread-safety checks also watch that the test itself keeps those rules.
#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "loader_fixture.h"

namespace vksim::test {
namespace {

constexpr uint32_t kThreads = 4;
constexpr uint32_t kDispatchesPerThread = 1000;  // 4000 in all: well under a second here
constexpr uint32_t kSlots = 4;                   // submissions in flight per thread
constexpr uint32_t kRebuildEvery = 250;          // a new shader module and pipeline this often
constexpr uint32_t kElements = 100;              // two workgroups of 64, the second partial
constexpr uint64_t kTimeout = UINT64_MAX;  // a wait never decides the result: work ends or the device is lost

struct PushData {
  uint32_t seed, tag, count;
};

// LoaderTest gives the instance, the messengers and their check; the test's own device asks
// for every queue vksim has (4 in family 0, 2 in family 1), so that each thread can have one.
class Stress : public LoaderTest {
 protected:
  void SetUp() override {
    LoaderTest::SetUp();
    if (HasFatalFailure()) return;
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    std::vector<float> priorities(16, 1.0f);
    std::vector<VkDeviceQueueCreateInfo> queue_infos;
    for (uint32_t f = 0; f < count; ++f) {
      if ((families[f].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0) continue;
      VkDeviceQueueCreateInfo q{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
      q.queueFamilyIndex = f;
      q.queueCount = std::min<uint32_t>(families[f].queueCount, 16);
      q.pQueuePriorities = priorities.data();
      queue_infos.push_back(q);
    }
    // glslang's SPIR-V 1.6 uses LocalSizeId, which the validation layer accepts only with this.
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.maintenance4 = VK_TRUE;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &f13;
    info.queueCreateInfoCount = static_cast<uint32_t>(queue_infos.size());
    info.pQueueCreateInfos = queue_infos.data();
    ASSERT_EQ(vkCreateDevice(physical_, &info, nullptr, &stress_device_), VK_SUCCESS);
    // Interleave the families, so that the threads use both.
    for (uint32_t index = 0; queues_.size() < kThreads; ++index) {
      bool any = false;
      for (const VkDeviceQueueCreateInfo& q : queue_infos) {
        if (index >= q.queueCount) continue;
        any = true;
        VkQueue queue = VK_NULL_HANDLE;
        vkGetDeviceQueue(stress_device_, q.queueFamilyIndex, index, &queue);
        queues_.push_back({queue, q.queueFamilyIndex});
      }
      if (!any) break;
    }
    words_ = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/stress.comp.spv");
  }

  void TearDown() override {
    if (stress_device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(stress_device_);
      vkDestroyDevice(stress_device_, nullptr);
    }
    LoaderTest::TearDown();
  }

  struct QueueRef {
    VkQueue queue;
    uint32_t family;
  };

  // What one thread found wrong; empty when all went well.
  struct Report {
    uint32_t checked = 0;
    std::string error;
  };

  // All threads' work; with `shared`, every thread submits to queues_[0] under one mutex.
  void Run(bool shared) {
    ASSERT_FALSE(queues_.empty());
    std::vector<Report> reports(kThreads);
    std::vector<std::thread> threads;
    for (uint32_t t = 0; t < kThreads; ++t) {
      const QueueRef& q = shared ? queues_[0] : queues_[t % queues_.size()];
      // With fewer queues than threads the per-queue variant shares some: then the mutex too.
      const bool lock = shared || queues_.size() < kThreads;
      threads.emplace_back([this, t, q, lock, &reports] { Work(t, q, lock, reports[t]); });
    }
    for (std::thread& thread : threads) thread.join();
    uint32_t checked = 0;
    for (uint32_t t = 0; t < kThreads; ++t) {
      EXPECT_EQ(reports[t].error, "") << "thread " << t;
      checked += reports[t].checked;
    }
    EXPECT_EQ(checked, kThreads * kDispatchesPerThread);
  }

  VkPipeline BuildPipeline(VkPipelineLayout layout) {
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = words_.size() * 4;
    module_info.pCode = words_.data();
    VkShaderModule module = VK_NULL_HANDLE;
    if (vkCreateShaderModule(stress_device_, &module_info, nullptr, &module) != VK_SUCCESS) {
      return VK_NULL_HANDLE;
    }
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (vkCreateComputePipelines(stress_device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline) !=
        VK_SUCCESS) {
      pipeline = VK_NULL_HANDLE;
    }
    vkDestroyShaderModule(stress_device_, module, nullptr);
    return pipeline;
  }

  uint32_t HostMemoryType() const {
    const VkMemoryPropertyFlags wanted =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
      if ((memory_properties_.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    }
    return 0;
  }

  // One thread: its own objects, kDispatchesPerThread dispatches over kSlots slots (a command
  // buffer, fence, buffer and descriptor set each), each result checked when its slot comes
  // round again. Errors end the thread's loop; the objects are freed either way.
  void Work(uint32_t t, QueueRef q, bool lock, Report& report) {
    VkDevice device = stress_device_;
    auto fail = [&](const std::string& what) {
      if (report.error.empty()) report.error = what;
    };
    struct Slot {
      VkCommandBuffer cb = VK_NULL_HANDLE;
      VkFence fence = VK_NULL_HANDLE;
      VkBuffer buffer = VK_NULL_HANDLE;
      VkDeviceMemory memory = VK_NULL_HANDLE;
      uint32_t* mapped = nullptr;
      VkDescriptorSet set = VK_NULL_HANDLE;
      bool pending = false;
      PushData push{};
    };
    Slot slots[kSlots];
    VkCommandPool pool = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
    std::vector<VkPipeline> pipelines;  // older ones may still be used by pending submissions

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = q.family;
    VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                                         VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = 1;
    set_info.pBindings = &binding;
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushData)};
    VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSlots};
    VkDescriptorPoolCreateInfo descriptor_pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    descriptor_pool_info.maxSets = kSlots;
    descriptor_pool_info.poolSizeCount = 1;
    descriptor_pool_info.pPoolSizes = &pool_size;
    if (vkCreateCommandPool(device, &pool_info, nullptr, &pool) != VK_SUCCESS ||
        vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout) != VK_SUCCESS ||
        vkCreateDescriptorPool(device, &descriptor_pool_info, nullptr, &descriptor_pool) !=
            VK_SUCCESS) {
      fail("creating the pool, set layout or descriptor pool failed");
    } else {
      VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
      layout_info.setLayoutCount = 1;
      layout_info.pSetLayouts = &set_layout;
      layout_info.pushConstantRangeCount = 1;
      layout_info.pPushConstantRanges = &range;
      if (vkCreatePipelineLayout(device, &layout_info, nullptr, &layout) != VK_SUCCESS) {
        fail("vkCreatePipelineLayout failed");
      }
    }
    for (Slot& s : slots) {
      if (!report.error.empty()) break;
      VkCommandBufferAllocateInfo cb_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      cb_info.commandPool = pool;
      cb_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      cb_info.commandBufferCount = 1;
      VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      VkBufferCreateInfo buffer_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
      buffer_info.size = kElements * 4;
      buffer_info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
      if (vkAllocateCommandBuffers(device, &cb_info, &s.cb) != VK_SUCCESS ||
          vkCreateFence(device, &fence_info, nullptr, &s.fence) != VK_SUCCESS ||
          vkCreateBuffer(device, &buffer_info, nullptr, &s.buffer) != VK_SUCCESS) {
        fail("creating a slot's command buffer, fence or buffer failed");
        break;
      }
      VkMemoryRequirements req;
      vkGetBufferMemoryRequirements(device, s.buffer, &req);
      VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
      alloc.allocationSize = req.size;
      alloc.memoryTypeIndex = HostMemoryType();
      void* mapped = nullptr;
      VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
      set_alloc.descriptorPool = descriptor_pool;
      set_alloc.descriptorSetCount = 1;
      set_alloc.pSetLayouts = &set_layout;
      if (vkAllocateMemory(device, &alloc, nullptr, &s.memory) != VK_SUCCESS ||
          vkBindBufferMemory(device, s.buffer, s.memory, 0) != VK_SUCCESS ||
          vkMapMemory(device, s.memory, 0, VK_WHOLE_SIZE, 0, &mapped) != VK_SUCCESS ||
          vkAllocateDescriptorSets(device, &set_alloc, &s.set) != VK_SUCCESS) {
        fail("allocating a slot's memory or descriptor set failed");
        break;
      }
      s.mapped = static_cast<uint32_t*>(mapped);
      VkDescriptorBufferInfo buffer_desc{s.buffer, 0, VK_WHOLE_SIZE};
      VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      write.dstSet = s.set;
      write.descriptorCount = 1;
      write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      write.pBufferInfo = &buffer_desc;
      vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
    }

    // Waits for a slot's submission and checks what its dispatch wrote.
    auto retire = [&](Slot& s) {
      if (!s.pending) return;
      s.pending = false;
      if (vkWaitForFences(device, 1, &s.fence, VK_TRUE, kTimeout) != VK_SUCCESS) {
        fail("a fence did not signal (tag " + std::to_string(s.push.tag) + ")");
        return;
      }
      vkResetFences(device, 1, &s.fence);
      for (uint32_t i = 0; i < kElements; ++i) {
        const uint32_t want = i * s.push.seed + s.push.tag;
        if (s.mapped[i] != want) {
          fail("tag " + std::to_string(s.push.tag) + " element " + std::to_string(i) + ": got " +
               std::to_string(s.mapped[i]) + ", want " + std::to_string(want));
          return;
        }
      }
      ++report.checked;
    };

    for (uint32_t j = 0; j < kDispatchesPerThread && report.error.empty(); ++j) {
      if (j % kRebuildEvery == 0) {
        VkPipeline pipeline = BuildPipeline(layout);
        if (pipeline == VK_NULL_HANDLE) {
          fail("building a pipeline failed");
          break;
        }
        pipelines.push_back(pipeline);
      }
      Slot& s = slots[j % kSlots];
      retire(s);
      if (!report.error.empty()) break;
      // Poison the buffer, so that a dispatch that writes nothing cannot pass.
      std::memset(s.mapped, 0xA5, kElements * 4);
      s.push = {j * 2654435761u + t * 40503u + 1u, (t << 24) | j, kElements};
      VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      vkBeginCommandBuffer(s.cb, &begin);  // resets it (the pool allows that)
      vkCmdBindPipeline(s.cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines.back());
      vkCmdBindDescriptorSets(s.cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &s.set, 0,
                              nullptr);
      vkCmdPushConstants(s.cb, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushData), &s.push);
      vkCmdDispatch(s.cb, (kElements + 63) / 64, 1, 1);
      VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
      to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      vkCmdPipelineBarrier(s.cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                           0, 1, &to_host, 0, nullptr, 0, nullptr);
      if (vkEndCommandBuffer(s.cb) != VK_SUCCESS) {
        fail("vkEndCommandBuffer failed");
        break;
      }
      VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
      submit.commandBufferCount = 1;
      submit.pCommandBuffers = &s.cb;
      VkResult result;
      if (lock) {
        std::lock_guard guard(queue_mutex_);
        result = vkQueueSubmit(q.queue, 1, &submit, s.fence);
      } else {
        result = vkQueueSubmit(q.queue, 1, &submit, s.fence);
      }
      if (result != VK_SUCCESS) {
        fail("vkQueueSubmit returned " + std::to_string(result));
        break;
      }
      s.pending = true;
    }
    for (Slot& s : slots) retire(s);

    // Everything of this thread's is idle now (or the device is broken and the test failed).
    for (Slot& s : slots) {
      vkDestroyFence(device, s.fence, nullptr);
      vkDestroyBuffer(device, s.buffer, nullptr);
      vkFreeMemory(device, s.memory, nullptr);
    }
    for (VkPipeline p : pipelines) vkDestroyPipeline(device, p, nullptr);
    vkDestroyPipelineLayout(device, layout, nullptr);
    vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
    vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
    vkDestroyCommandPool(device, pool, nullptr);
  }

  VkDevice stress_device_ = VK_NULL_HANDLE;
  std::vector<QueueRef> queues_;
  std::vector<uint32_t> words_;
  std::mutex queue_mutex_;
};

TEST_F(Stress, ThreadsSubmitToTheirOwnQueues) { Run(/*shared=*/false); }

TEST_F(Stress, ThreadsShareOneQueueBehindAMutex) { Run(/*shared=*/true); }

}  // namespace
}  // namespace vksim::test
