// Implementation of the samples' shared boilerplate (see sample_app.h). Everything goes through
// the system loader; the driver is whichever one VK_DRIVER_FILES (or the system) provides.
#include "common/sample_app.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <utility>

#ifndef SAMPLE_DEFAULT_SHADER_DIR
#define SAMPLE_DEFAULT_SHADER_DIR "shaders"
#endif

namespace samples {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool EnvIsTrue(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' && std::strcmp(value, "0") != 0;
}

bool HasLayer(const char* name) {
  uint32_t count = 0;
  SAMPLE_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  SAMPLE_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (const VkLayerProperties& layer : layers) {
    if (std::strcmp(layer.layerName, name) == 0) return true;
  }
  return false;
}

// A positive decimal that fits in 32 bits (the samples index their buffers with uint).
bool ParseSize(const char* text, uint32_t* size) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || value == 0 || value > UINT32_MAX) return false;
  *size = static_cast<uint32_t>(value);
  return true;
}

}  // namespace

const char* ResultName(VkResult result) {
  switch (result) {
#define SAMPLE_RESULT_NAME(r) \
  case r:                     \
    return #r;
    SAMPLE_RESULT_NAME(VK_SUCCESS)
    SAMPLE_RESULT_NAME(VK_NOT_READY)
    SAMPLE_RESULT_NAME(VK_TIMEOUT)
    SAMPLE_RESULT_NAME(VK_INCOMPLETE)
    SAMPLE_RESULT_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
    SAMPLE_RESULT_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SAMPLE_RESULT_NAME(VK_ERROR_INITIALIZATION_FAILED)
    SAMPLE_RESULT_NAME(VK_ERROR_DEVICE_LOST)
    SAMPLE_RESULT_NAME(VK_ERROR_MEMORY_MAP_FAILED)
    SAMPLE_RESULT_NAME(VK_ERROR_LAYER_NOT_PRESENT)
    SAMPLE_RESULT_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
    SAMPLE_RESULT_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
    SAMPLE_RESULT_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
    SAMPLE_RESULT_NAME(VK_ERROR_TOO_MANY_OBJECTS)
    SAMPLE_RESULT_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SAMPLE_RESULT_NAME(VK_ERROR_UNKNOWN)
    SAMPLE_RESULT_NAME(VK_ERROR_INVALID_SHADER_NV)
#undef SAMPLE_RESULT_NAME
    default:
      return "VkResult(?)";
  }
}

void Check(VkResult result, const char* what) {
  if (result < 0) {
    throw SampleError(std::string(what) + " failed with " + ResultName(result) + " (" +
                      std::to_string(static_cast<int>(result)) + ")");
  }
}

Options ParseOptions(int argc, char** argv, const char* sample_name) {
  Options options;
  options.shader_dir = SAMPLE_DEFAULT_SHADER_DIR;
  if (const char* dir = std::getenv("SAMPLE_SHADER_DIR"); dir != nullptr && *dir != '\0') {
    options.shader_dir = dir;
  }
  options.validate = EnvIsTrue("SAMPLE_VALIDATE");
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--shader-dir" && i + 1 < argc) {
      options.shader_dir = argv[++i];
    } else if (arg == "--validate") {
      options.validate = true;
    } else if (arg == "--size" && i + 1 < argc && ParseSize(argv[i + 1], &options.size)) {
      ++i;
    } else if (arg == "--out" && i + 1 < argc) {
      options.output = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: %s [--shader-dir DIR] [--validate] [--size N] [--out FILE]\n"
                   "  --shader-dir DIR  where the compiled .spv files are (env SAMPLE_SHADER_DIR)\n"
                   "  --validate        run under VK_LAYER_KHRONOS_validation and fail on any\n"
                   "                    warning or error it reports (env SAMPLE_VALIDATE=1)\n"
                   "  --size N          problem size (elements, matrix order...; see the\n"
                   "                    sample's source), default: the sample's full size\n"
                   "  --out FILE        where a rendering sample writes its PNG\n",
                   sample_name);
      std::exit(2);
    }
  }
  return options;
}

std::vector<uint32_t> ReadSpirv(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw SampleError("cannot open " + path + " (see --shader-dir)");
  const std::streamsize bytes = file.tellg();
  if (bytes <= 0 || bytes % 4 != 0) throw SampleError(path + " is not a SPIR-V module");
  std::vector<uint32_t> words(static_cast<size_t>(bytes) / 4);
  file.seekg(0);
  file.read(reinterpret_cast<char*>(words.data()), bytes);
  return words;
}

double Stopwatch::ElapsedMs() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::OnDebugMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  ++*static_cast<uint32_t*>(user);
  const char* level =
      (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::fprintf(stderr, "validation %s: %s\n", level,
               data->pMessage != nullptr ? data->pMessage : "(no message)");
  return VK_FALSE;  // the application does not abort the call; the count fails the run later
}

Context::Context(const Options& options, const char* app_name, uint32_t* validation_messages)
    : validate_(options.validate), validation_messages_(validation_messages) {
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (validate_) {
    if (!HasLayer(kValidationLayer)) {
      throw SampleError(std::string(kValidationLayer) +
                        " is not installed (Debian package vulkan-validationlayers)");
    }
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{};
  messenger_info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  // Warnings and errors only: info/verbose include the loader's ordinary chatter.
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = &Context::OnDebugMessage;
  messenger_info.pUserData = validation_messages_;

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = app_name;
  app.applicationVersion = 1;
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo instance_info{};
  instance_info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  // Chaining the messenger info also covers vkCreateInstance/vkDestroyInstance themselves.
  instance_info.pNext = validate_ ? &messenger_info : nullptr;
  instance_info.pApplicationInfo = &app;
  instance_info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  instance_info.ppEnabledLayerNames = layers.data();
  instance_info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  instance_info.ppEnabledExtensionNames = extensions.data();
  SAMPLE_CHECK(vkCreateInstance(&instance_info, nullptr, &instance_));

  if (validate_) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create_messenger == nullptr) throw SampleError("vkCreateDebugUtilsMessengerEXT missing");
    SAMPLE_CHECK(create_messenger(instance_, &messenger_info, nullptr, &messenger_));
  }

  uint32_t device_count = 0;
  SAMPLE_CHECK(vkEnumeratePhysicalDevices(instance_, &device_count, nullptr));
  std::vector<VkPhysicalDevice> devices(device_count);
  SAMPLE_CHECK(vkEnumeratePhysicalDevices(instance_, &device_count, devices.data()));
  // The first device with a compute queue: VK_DRIVER_FILES normally leaves exactly one. Its
  // first family that also does graphics is preferred (the rendering samples need it).
  for (VkPhysicalDevice candidate : devices) {
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, families.data());
    auto has = [&](uint32_t i, VkQueueFlags bit) { return (families[i].queueFlags & bit) != 0; };
    int best = -1;
    for (uint32_t i = 0; i < family_count; ++i) {
      if (!has(i, VK_QUEUE_COMPUTE_BIT)) continue;
      if (best < 0 || (has(i, VK_QUEUE_GRAPHICS_BIT) && !has(uint32_t(best), VK_QUEUE_GRAPHICS_BIT))) {
        best = static_cast<int>(i);
      }
    }
    if (best >= 0) {
      physical_device_ = candidate;
      queue_family_ = static_cast<uint32_t>(best);
    }
    if (physical_device_ != VK_NULL_HANDLE) break;
  }
  if (physical_device_ == VK_NULL_HANDLE)
    throw SampleError("no Vulkan device with a compute queue");
  vkGetPhysicalDeviceProperties(physical_device_, &properties_);
  subgroup_properties_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES;
  VkPhysicalDeviceProperties2 properties2{};
  properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  properties2.pNext = &subgroup_properties_;
  vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{};
  queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{};
  device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  SAMPLE_CHECK(vkCreateDevice(physical_device_, &device_info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{};
  pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool_info.queueFamilyIndex = queue_family_;
  SAMPLE_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));

  // One set per pipeline, a few pipelines per sample; sized generously rather than per sample.
  const VkDescriptorPoolSize pool_sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 64},
                                             {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 16},
                                             {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16},
                                             {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 16}};
  VkDescriptorPoolCreateInfo descriptor_pool_info{};
  descriptor_pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  descriptor_pool_info.maxSets = 16;
  descriptor_pool_info.poolSizeCount = 4;
  descriptor_pool_info.pPoolSizes = pool_sizes;
  SAMPLE_CHECK(vkCreateDescriptorPool(device_, &descriptor_pool_info, nullptr, &descriptor_pool_));

  std::printf("device: %s (Vulkan %u.%u.%u)\n", properties_.deviceName,
              VK_API_VERSION_MAJOR(properties_.apiVersion),
              VK_API_VERSION_MINOR(properties_.apiVersion),
              VK_API_VERSION_PATCH(properties_.apiVersion));
}

Context::~Context() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    for (auto it = cleanups_.rbegin(); it != cleanups_.rend(); ++it) (*it)();
    if (descriptor_pool_ != VK_NULL_HANDLE) {
      vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
    }
    if (command_pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy_messenger != nullptr) destroy_messenger(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

uint32_t Context::FindHostMemoryType(uint32_t allowed_types, bool* coherent) const {
  // Prefer host-coherent memory; accept any host-visible type otherwise (and flush by hand).
  for (const bool want_coherent : {true, false}) {
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
      const VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
      const bool is_coherent = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
      if ((allowed_types & (1u << i)) && (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) &&
          (is_coherent || !want_coherent)) {
        *coherent = is_coherent;
        return i;
      }
    }
  }
  throw SampleError("no host-visible memory type for the buffer");
}

HostBuffer Context::CreateHostBuffer(VkDeviceSize size, VkBufferUsageFlags usage) {
  HostBuffer result;
  result.size = size;
  VkBufferCreateInfo buffer_info{};
  buffer_info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  buffer_info.size = size;
  buffer_info.usage = usage;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  SAMPLE_CHECK(vkCreateBuffer(device_, &buffer_info, nullptr, &result.buffer));
  Defer([device = device_, buffer = result.buffer] { vkDestroyBuffer(device, buffer, nullptr); });

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device_, result.buffer, &requirements);
  VkMemoryAllocateInfo alloc_info{};
  alloc_info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc_info.allocationSize = requirements.size;
  alloc_info.memoryTypeIndex = FindHostMemoryType(requirements.memoryTypeBits, &result.coherent);
  SAMPLE_CHECK(vkAllocateMemory(device_, &alloc_info, nullptr, &result.memory));
  // Registered after the buffer, so it is freed before the buffer is destroyed; both orders are
  // valid Vulkan, this one also checks that a driver tolerates it.
  Defer([device = device_, memory = result.memory] { vkFreeMemory(device, memory, nullptr); });
  SAMPLE_CHECK(vkBindBufferMemory(device_, result.buffer, result.memory, 0));
  SAMPLE_CHECK(vkMapMemory(device_, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
  return result;
}

void Context::FlushToDevice(const HostBuffer& buffer) {
  if (buffer.coherent) return;
  VkMappedMemoryRange range{};
  range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
  range.memory = buffer.memory;
  range.size = VK_WHOLE_SIZE;
  SAMPLE_CHECK(vkFlushMappedMemoryRanges(device_, 1, &range));
}

void Context::InvalidateFromDevice(const HostBuffer& buffer) {
  if (buffer.coherent) return;
  VkMappedMemoryRange range{};
  range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
  range.memory = buffer.memory;
  range.size = VK_WHOLE_SIZE;
  SAMPLE_CHECK(vkInvalidateMappedMemoryRanges(device_, 1, &range));
}

ComputePipeline Context::CreateComputePipeline(const std::vector<uint32_t>& spirv,
                                               const std::vector<VkDescriptorType>& binding_types,
                                               uint32_t push_constant_size,
                                               const std::vector<uint32_t>& specialization,
                                               const char* entry_point) {
  ComputePipeline result;
  result.push_constant_size = push_constant_size;

  std::vector<VkDescriptorSetLayoutBinding> bindings(binding_types.size());
  for (uint32_t i = 0; i < bindings.size(); ++i) {
    bindings[i].binding = i;
    bindings[i].descriptorType = binding_types[i];
    bindings[i].descriptorCount = 1;
    bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo set_layout_info{};
  set_layout_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  set_layout_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_layout_info.pBindings = bindings.data();
  SAMPLE_CHECK(vkCreateDescriptorSetLayout(device_, &set_layout_info, nullptr, &result.set_layout));
  Defer([device = device_, layout = result.set_layout] {
    vkDestroyDescriptorSetLayout(device, layout, nullptr);
  });

  VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_size};
  VkPipelineLayoutCreateInfo layout_info{};
  layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &result.set_layout;
  layout_info.pushConstantRangeCount = push_constant_size > 0 ? 1 : 0;
  layout_info.pPushConstantRanges = &push_range;
  SAMPLE_CHECK(vkCreatePipelineLayout(device_, &layout_info, nullptr, &result.layout));
  Defer([device = device_, layout = result.layout] {
    vkDestroyPipelineLayout(device, layout, nullptr);
  });

  VkShaderModuleCreateInfo module_info{};
  module_info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  module_info.codeSize = spirv.size() * sizeof(uint32_t);
  module_info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  SAMPLE_CHECK(vkCreateShaderModule(device_, &module_info, nullptr, &module));

  VkComputePipelineCreateInfo pipeline_info{};
  pipeline_info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = module;
  pipeline_info.stage.pName = entry_point;
  std::vector<VkSpecializationMapEntry> entries(specialization.size());
  for (uint32_t i = 0; i < entries.size(); ++i) {
    entries[i] = {i, i * static_cast<uint32_t>(sizeof(uint32_t)), sizeof(uint32_t)};
  }
  const VkSpecializationInfo specialization_info{
      static_cast<uint32_t>(entries.size()), entries.data(),
      specialization.size() * sizeof(uint32_t), specialization.data()};
  if (!specialization.empty()) pipeline_info.stage.pSpecializationInfo = &specialization_info;
  pipeline_info.layout = result.layout;
  const VkResult pipeline_result = vkCreateComputePipelines(
      device_, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &result.pipeline);
  // The module is not needed once the pipeline exists; destroying it now is valid Vulkan and
  // checks that the driver's pipeline does not point into it.
  vkDestroyShaderModule(device_, module, nullptr);
  SAMPLE_CHECK(pipeline_result);
  Defer([device = device_, pipeline = result.pipeline] {
    vkDestroyPipeline(device, pipeline, nullptr);
  });

  VkDescriptorSetAllocateInfo set_info{};
  set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  set_info.descriptorPool = descriptor_pool_;
  set_info.descriptorSetCount = 1;
  set_info.pSetLayouts = &result.set_layout;
  SAMPLE_CHECK(vkAllocateDescriptorSets(device_, &set_info, &result.set));
  return result;
}

ComputePipeline Context::CreateStoragePipeline(const Options& options, const std::string& name,
                                               uint32_t binding_count, uint32_t push_constant_size,
                                               const std::vector<uint32_t>& specialization) {
  const std::vector<VkDescriptorType> types(binding_count, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  return CreateComputePipeline(ReadSpirv(options.shader_dir + "/" + name + ".comp.spv"), types,
                               push_constant_size, specialization);
}

void Context::BindStorageBuffers(const ComputePipeline& pipeline,
                                 const std::vector<const HostBuffer*>& buffers) {
  BindBuffers(pipeline,
              std::vector<VkDescriptorType>(buffers.size(), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
              buffers);
}

void Context::BindBuffers(const ComputePipeline& pipeline,
                          const std::vector<VkDescriptorType>& types,
                          const std::vector<const HostBuffer*>& buffers) {
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (uint32_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i]->buffer, 0, VK_WHOLE_SIZE};
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = pipeline.set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = types[i];
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

double Context::SubmitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc_info{};
  alloc_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc_info.commandPool = command_pool_;
  alloc_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc_info.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  SAMPLE_CHECK(vkAllocateCommandBuffers(device_, &alloc_info, &commands));

  VkCommandBufferBeginInfo begin_info{};
  begin_info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin_info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SAMPLE_CHECK(vkBeginCommandBuffer(commands, &begin_info));
  record(commands);
  SAMPLE_CHECK(vkEndCommandBuffer(commands));

  VkFenceCreateInfo fence_info{};
  fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  VkFence fence = VK_NULL_HANDLE;
  SAMPLE_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence));

  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  const Stopwatch dispatch_clock;
  VkResult result = vkQueueSubmit(queue_, 1, &submit, fence);
  if (result == VK_SUCCESS) result = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
  const double elapsed_ms = dispatch_clock.ElapsedMs();
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, command_pool_, 1, &commands);
  SAMPLE_CHECK(result);
  return elapsed_ms;
}

void CmdDispatch(VkCommandBuffer commands, const ComputePipeline& pipeline, const void* push,
                 uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) {
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1,
                          &pipeline.set, 0, nullptr);
  if (pipeline.push_constant_size > 0) {
    vkCmdPushConstants(commands, pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       pipeline.push_constant_size, push);
  }
  vkCmdDispatch(commands, groups_x, groups_y, groups_z);
}

void CmdComputeToCompute(VkCommandBuffer commands) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0,
                       nullptr);
}

void CmdComputeToHost(VkCommandBuffer commands) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_ACCESS_HOST_READ_BIT};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                       0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void FillHashed(uint32_t* out, uint64_t count, uint32_t seed, uint32_t mask) {
  for (uint64_t i = 0; i < count; ++i) out[i] = Hash32(static_cast<uint32_t>(i) ^ seed) & mask;
}

bool MismatchReport::Fail(uint64_t index, const std::string& detail) {
  if (count_ < kPrinted) {
    std::printf("mismatch in %s at %llu: %s\n", what_, static_cast<unsigned long long>(index),
                detail.c_str());
  }
  ++count_;
  return false;
}

bool MismatchReport::Summarize(uint64_t checked) const {
  if (count_ != 0) {
    std::printf("%llu of %llu %s wrong\n", static_cast<unsigned long long>(count_),
                static_cast<unsigned long long>(checked), what_);
  }
  return count_ == 0;
}

int RunSample(int argc, char** argv, const char* sample_name,
              const std::function<Outcome(Context&, const Options&)>& body) {
  const Options options = ParseOptions(argc, argv, sample_name);
  uint32_t validation_messages = 0;
  Outcome outcome;
  try {
    Context context(options, sample_name, &validation_messages);
    outcome = body(context, options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", sample_name, error.what());
    return 1;
  }
  std::printf("time: setup %.1f ms, dispatch %.1f ms\n", outcome.setup_ms, outcome.dispatch_ms);
  if (options.validate) std::printf("validation messages: %u\n", validation_messages);
  std::printf("result: %s\n", outcome.correct ? "correct" : "INCORRECT");
  if (validation_messages != 0) {
    std::printf("FAILED: the validation layer reported problems (see stderr)\n");
  }
  return outcome.correct && validation_messages == 0 ? 0 : 1;
}

}  // namespace samples
