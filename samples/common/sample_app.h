// Boilerplate shared by the samples: command-line options, instance and device creation (with
// optional VK_LAYER_KHRONOS_validation and a debug messenger that counts what it reports), host
// visible buffers, a one-set compute pipeline, one-shot submission, and timing. The samples are
// ordinary Vulkan programs: this file knows nothing of vksim and talks only to the loader.
//
// A sample's main() is one call to RunSample, which parses options, builds a Context, runs the
// sample's body, tears the Context down, and only then gives its verdict: validation messages
// raised while destroying objects count too. Errors are thrown as SampleError and become exit
// code 1. Context destroys objects in reverse order of creation, so the samples also exercise
// every vkDestroy*/vkFree* entry point they need.
//
// The rest is what more than one sample needs: a --size option, subgroup properties,
// specialization constants, dispatch recording with the barriers between passes, deterministic
// inputs and a mismatch report, so that no sample copies another.
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace samples {

class SampleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SampleError naming the call and its VkResult when `result` is a failure.
void Check(VkResult result, const char* what);
#define SAMPLE_CHECK(call) ::samples::Check((call), #call)

const char* ResultName(VkResult result);

struct Options {
  std::string shader_dir;  // where <name>.comp.spv live
  bool validate = false;   // enable VK_LAYER_KHRONOS_validation; any message fails the run
  // --size N: the problem size (elements, matrix order, image side... as the sample documents);
  // 0 means the sample's default. Lets tests run the full program at a size a slow driver
  // finishes quickly.
  uint32_t size = 0;
  // --out FILE: where a rendering sample writes its PNG (empty: the sample's default name in
  // the working directory).
  std::string output;
};

// --shader-dir DIR (or SAMPLE_SHADER_DIR), --validate (or SAMPLE_VALIDATE=1), --size N. The default
// shader directory is the build tree's, compiled in as SAMPLE_DEFAULT_SHADER_DIR.
Options ParseOptions(int argc, char** argv, const char* sample_name);

std::vector<uint32_t> ReadSpirv(const std::string& path);

// Milliseconds since construction.
class Stopwatch {
 public:
  double ElapsedMs() const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped for the buffer's lifetime
  bool coherent = false;
};

// A compute pipeline with one descriptor set whose binding i has type binding_types[i].
struct ComputePipeline {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  uint32_t push_constant_size = 0;
};

class Context {
 public:
  // `validation_messages` counts the validation layer's warnings and errors; it must outlive
  // the Context because vkDestroyInstance can still report.
  Context(const Options& options, const char* app_name, uint32_t* validation_messages);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  // Vulkan 1.1 subgroup properties (subgroupSize is what a compute shader's gl_SubgroupSize is).
  const VkPhysicalDeviceSubgroupProperties& subgroup_properties() const {
    return subgroup_properties_;
  }

  HostBuffer CreateHostBuffer(VkDeviceSize size, VkBufferUsageFlags usage);
  // Makes host writes visible to the device / device writes visible to the host when the
  // memory is not coherent (a no-op otherwise).
  void FlushToDevice(const HostBuffer& buffer);
  void InvalidateFromDevice(const HostBuffer& buffer);

  // `specialization[i]` is the value of the shader's constant_id = i (32-bit constants only),
  // e.g. local_size_x_id: one module serves several workgroup shapes.
  ComputePipeline CreateComputePipeline(const std::vector<uint32_t>& spirv,
                                        const std::vector<VkDescriptorType>& binding_types,
                                        uint32_t push_constant_size,
                                        const std::vector<uint32_t>& specialization = {},
                                        const char* entry_point = "main");
  // The same for a module in the shader directory: ReadSpirv(shader_dir/name.comp.spv) with
  // binding_count storage buffers.
  ComputePipeline CreateStoragePipeline(const Options& options, const std::string& name,
                                        uint32_t binding_count, uint32_t push_constant_size,
                                        const std::vector<uint32_t>& specialization = {});
  // Binds buffers[i] to binding i as storage buffers.
  void BindStorageBuffers(const ComputePipeline& pipeline,
                          const std::vector<const HostBuffer*>& buffers);
  // Points binding i of the pipeline's set at buffers[i] (whole range).
  void BindBuffers(const ComputePipeline& pipeline, const std::vector<VkDescriptorType>& types,
                   const std::vector<const HostBuffer*>& buffers);

  // Records commands with `record`, submits once, waits on a fence. Returns the milliseconds
  // from submission to the fence signalling.
  double SubmitAndWait(const std::function<void(VkCommandBuffer)>& record);

  // Milliseconds since the Context began construction (the samples' "setup" time).
  double SinceStartMs() const { return since_start_.ElapsedMs(); }

  // Registers the destruction of an object made outside the Context (render_app.h), run with
  // the Context's own, last registered first.
  void Defer(std::function<void()> destroy) { cleanups_.push_back(std::move(destroy)); }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL OnDebugMessage(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  uint32_t FindHostMemoryType(uint32_t allowed_types, bool* coherent) const;

  Stopwatch since_start_;
  bool validate_ = false;
  uint32_t* validation_messages_ = nullptr;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceSubgroupProperties subgroup_properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  uint32_t queue_family_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  std::vector<std::function<void()>> cleanups_;  // device objects, destroyed last-first
};

// Recording helpers. CmdDispatch binds the pipeline and its set, pushes `push` (when the pipeline
// has push constants) and dispatches; the barriers order one pass's storage writes before the
// next pass's reads, and the last pass's writes before the host reads them after the fence.
void CmdDispatch(VkCommandBuffer commands, const ComputePipeline& pipeline, const void* push,
                 uint32_t groups_x, uint32_t groups_y = 1, uint32_t groups_z = 1);
void CmdComputeToCompute(VkCommandBuffer commands);
void CmdComputeToHost(VkCommandBuffer commands);

// Deterministic, well-mixed 32-bit inputs (a finalizer of MurmurHash3): the same on every run
// and driver, with no pattern a wrong index could accidentally reproduce.
inline uint32_t Hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x85ebca6bu;
  x ^= x >> 13;
  x *= 0xc2b2ae35u;
  x ^= x >> 16;
  return x;
}

// out[i] = Hash32(i ^ seed) & mask for i < count: inputs whose sums a test can bound by the mask.
void FillHashed(uint32_t* out, uint64_t count, uint32_t seed, uint32_t mask);

// Counts wrong results and prints the first few, so that a failing run says where it went
// wrong without flooding the log.
class MismatchReport {
 public:
  explicit MismatchReport(const char* what) : what_(what) {}
  // Records index as wrong (printing `detail` for the first few); returns false.
  bool Fail(uint64_t index, const std::string& detail);
  template <typename T>
  bool Expect(uint64_t index, T got, T expected) {
    if (got == expected) return true;
    return Fail(index, "got " + std::to_string(got) + ", expected " + std::to_string(expected));
  }
  uint64_t count() const { return count_; }
  // Prints "N of M <what> wrong" when any were; returns whether none were.
  bool Summarize(uint64_t checked) const;

 private:
  static constexpr uint64_t kPrinted = 5;
  const char* what_;
  uint64_t count_ = 0;
};

// The --size value, or `fallback` when it was not given.
inline uint32_t SizeOr(const Options& options, uint32_t fallback) {
  return options.size != 0 ? options.size : fallback;
}

struct Outcome {
  bool correct = false;
  double setup_ms = 0;     // instance creation up to the first submission
  double dispatch_ms = 0;  // submission up to the fence signalling
};

// The whole life of a sample (see the top of this file). Returns the process exit code: 0 only
// when body reports a correct result and, with --validate, the layer reported nothing.
int RunSample(int argc, char** argv, const char* sample_name,
              const std::function<Outcome(Context&, const Options&)>& body);

}  // namespace samples
