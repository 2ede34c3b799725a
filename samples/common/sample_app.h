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
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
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
};

// --shader-dir DIR (or SAMPLE_SHADER_DIR) and --validate (or SAMPLE_VALIDATE=1). The default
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
  const VkPhysicalDeviceProperties& properties() const { return properties_; }

  HostBuffer CreateHostBuffer(VkDeviceSize size, VkBufferUsageFlags usage);
  // Makes host writes visible to the device / device writes visible to the host when the
  // memory is not coherent (a no-op otherwise).
  void FlushToDevice(const HostBuffer& buffer);
  void InvalidateFromDevice(const HostBuffer& buffer);

  ComputePipeline CreateComputePipeline(const std::vector<uint32_t>& spirv,
                                        const std::vector<VkDescriptorType>& binding_types,
                                        uint32_t push_constant_size);
  // Points binding i of the pipeline's set at buffers[i] (whole range).
  void BindBuffers(const ComputePipeline& pipeline, const std::vector<VkDescriptorType>& types,
                   const std::vector<const HostBuffer*>& buffers);

  // Records commands with `record`, submits once, waits on a fence. Returns the milliseconds
  // from submission to the fence signalling.
  double SubmitAndWait(const std::function<void(VkCommandBuffer)>& record);

  // Milliseconds since the Context began construction (the samples' "setup" time).
  double SinceStartMs() const { return since_start_.ElapsedMs(); }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL OnDebugMessage(
      VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
      const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
  void Defer(std::function<void()> destroy) { cleanups_.push_back(std::move(destroy)); }
  uint32_t FindHostMemoryType(uint32_t allowed_types, bool* coherent) const;

  Stopwatch since_start_;
  bool validate_ = false;
  uint32_t* validation_messages_ = nullptr;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  uint32_t queue_family_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  std::vector<std::function<void()>> cleanups_;  // device objects, destroyed last-first
};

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
