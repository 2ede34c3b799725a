// The little Vulkan the benchmark's child process needs: one instance, one device with one compute
// queue, host-visible coherent buffers, compute pipelines over storage buffers, and timed
// submissions. It talks only to the system loader, so the driver is whichever one the parent put
// in VK_DRIVER_FILES. Every object it creates is destroyed by ~Harness, in reverse order, so a
// driver's destroy paths run too.
//
// Failures throw BenchError naming the call and its VkResult; the child turns that into an
// "error" line for the parent, and the table shows it instead of a time.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

class BenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void Check(VkResult result, const char* what);
#define BENCH_CHECK(call) ::bench::Check((call), #call)

std::vector<uint32_t> ReadSpirv(const std::string& path);

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped; host writes need no flush (coherent memory)

  template <typename T>
  T* As() const {
    return static_cast<T*>(mapped);
  }
};

// A compute pipeline whose set 0 holds `binding_count` storage buffers at bindings 0..n-1.
struct ComputeKernel {
  VkShaderModule module = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  uint32_t push_constant_size = 0;
};

// Workgroup counts for `groups` workgroups laid out as x * y; shaders rebuild the linear index
// from gl_NumWorkGroups.x. Needed because maxComputeWorkGroupCount[0] may be only 65535, and
// 16M elements in workgroups of 256 make 65536 groups.
struct GroupCount {
  uint32_t x = 1;
  uint32_t y = 1;
};
GroupCount SplitGroups(uint64_t groups);

class Harness {
 public:
  explicit Harness(std::string shader_dir);
  ~Harness();
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  const std::string& DeviceName() const { return device_name_; }
  const VkPhysicalDeviceSubgroupProperties& SubgroupProperties() const { return subgroup_; }

  HostBuffer CreateBuffer(VkDeviceSize size);
  // For the rendering workloads (graphics_workloads.cpp): the device, a memory type among `bits`
  // (device-local preferred), <shader_dir>/<file> as SPIR-V, and objects they create, destroyed
  // by ~Harness before its own, last registered first.
  VkDevice device() const { return device_; }
  uint32_t MemoryTypeFor(uint32_t bits) const;
  std::vector<uint32_t> LoadSpirv(const std::string& file) const;
  void Defer(std::function<void()> destroy) { deferred_.push_back(std::move(destroy)); }
  // Reads <shader_dir>/<name>.comp.spv and builds the pipeline. Reading the file is the only
  // part the first-result workload leaves outside its timer, so it is separate.
  std::vector<uint32_t> LoadShader(const std::string& name) const;
  ComputeKernel CreateKernel(const std::vector<uint32_t>& spirv, uint32_t binding_count,
                             uint32_t push_constant_size);
  VkDescriptorSet CreateSet(const ComputeKernel& kernel, const std::vector<HostBuffer>& buffers);

  // Records a fresh primary command buffer with `record` and returns it, ready to submit.
  VkCommandBuffer Record(const std::function<void(VkCommandBuffer)>& record);
  // Submits and waits for the fence; returns wall milliseconds from vkQueueSubmit to the return
  // of vkWaitForFences.
  double SubmitAndWait(VkCommandBuffer commands);

  // Binds kernel and set, pushes constants and dispatches `groups` workgroups.
  static void Dispatch(VkCommandBuffer commands, const ComputeKernel& kernel, VkDescriptorSet set,
                       const void* push_constants, uint64_t groups);
  // Shader writes of one dispatch visible to shader reads of the next.
  static void ComputeToComputeBarrier(VkCommandBuffer commands);

  // Destroys one kernel now (first_result builds a new pipeline per run).
  void DestroyKernel(ComputeKernel& kernel);

 private:
  std::string shader_dir_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t memory_type_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::string device_name_;
  VkPhysicalDeviceSubgroupProperties subgroup_{};
  std::vector<HostBuffer> buffers_;
  std::vector<ComputeKernel> kernels_;
  std::vector<std::function<void()>> deferred_;
};

}  // namespace bench
