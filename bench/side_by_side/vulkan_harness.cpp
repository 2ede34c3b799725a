// Implementation of the child's Vulkan harness (see vulkan_harness.h). The device is the first
// physical device the loader reports: the parent's VK_DRIVER_FILES leaves exactly one driver.
#include "side_by_side/vulkan_harness.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <utility>

namespace bench {

namespace {

// The results a benchmark run meets in practice, with what they usually mean here.
std::string DescribeResult(VkResult result) {
  switch (result) {
    case VK_ERROR_INCOMPATIBLE_DRIVER:
      return "VK_ERROR_INCOMPATIBLE_DRIVER (no driver loaded: does the manifest's library_path "
             "exist?)";
    case VK_ERROR_INITIALIZATION_FAILED:
      return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_DEVICE_LOST:
      return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_FEATURE_NOT_PRESENT:
      return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INVALID_SHADER_NV:
      return "VK_ERROR_INVALID_SHADER_NV";
    default:
      return "VkResult " + std::to_string(result);
  }
}

}  // namespace

void Check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) {
    throw BenchError(std::string(what) + " returned " + DescribeResult(result));
  }
}

std::vector<uint32_t> ReadSpirv(const std::string& path) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw BenchError("cannot open shader " + path);
  const auto bytes = static_cast<size_t>(file.tellg());
  if (bytes == 0 || bytes % 4 != 0) throw BenchError("not a SPIR-V module: " + path);
  std::vector<uint32_t> words(bytes / 4);
  file.seekg(0);
  file.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(bytes));
  return words;
}

GroupCount SplitGroups(uint64_t groups) {
  constexpr uint64_t kMaxX = 32768;
  GroupCount count;
  count.x = static_cast<uint32_t>(std::min<uint64_t>(groups, kMaxX));
  count.y = static_cast<uint32_t>((groups + count.x - 1) / count.x);
  return count;
}

Harness::Harness(std::string shader_dir) : shader_dir_(std::move(shader_dir)) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vksim-bench";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  BENCH_CHECK(vkCreateInstance(&instance_info, nullptr, &instance_));

  uint32_t count = 0;
  BENCH_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
  if (count == 0) throw BenchError("the driver reports no physical device");
  std::vector<VkPhysicalDevice> physicals(count);
  BENCH_CHECK(vkEnumeratePhysicalDevices(instance_, &count, physicals.data()));
  physical_ = physicals[0];

  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  subgroup_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES;
  properties.pNext = &subgroup_;
  vkGetPhysicalDeviceProperties2(physical_, &properties);
  subgroup_.pNext = nullptr;
  device_name_ = properties.properties.deviceName;

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, families.data());
  auto compute = std::find_if(families.begin(), families.end(), [](const auto& family) {
    return (family.queueFlags & (VK_QUEUE_COMPUTE_BIT | VK_QUEUE_GRAPHICS_BIT)) ==
           (VK_QUEUE_COMPUTE_BIT | VK_QUEUE_GRAPHICS_BIT);
  });
  if (compute == families.end()) {
    compute = std::find_if(families.begin(), families.end(), [](const auto& family) {
      return (family.queueFlags & VK_QUEUE_COMPUTE_BIT) != 0;
    });
  }
  if (compute == families.end()) throw BenchError("no compute queue family");
  queue_family_ = static_cast<uint32_t>(compute - families.begin());

  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  constexpr VkMemoryPropertyFlags kWanted =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  memory_type_ = memory.memoryTypeCount;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((memory.memoryTypes[i].propertyFlags & kWanted) == kWanted) {
      memory_type_ = i;
      break;
    }
  }
  if (memory_type_ == memory.memoryTypeCount) throw BenchError("no host-coherent memory type");

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  BENCH_CHECK(vkCreateDevice(physical_, &device_info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = queue_family_;
  BENCH_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &command_pool_));

  // Enough for every workload's sets, including first_result's one set per run.
  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1024};
  VkDescriptorPoolCreateInfo descriptor_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  descriptor_info.maxSets = 256;
  descriptor_info.poolSizeCount = 1;
  descriptor_info.pPoolSizes = &pool_size;
  BENCH_CHECK(vkCreateDescriptorPool(device_, &descriptor_info, nullptr, &descriptor_pool_));

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  BENCH_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_));
}

Harness::~Harness() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    for (auto destroy = deferred_.rbegin(); destroy != deferred_.rend(); ++destroy) (*destroy)();
    for (auto kernel = kernels_.rbegin(); kernel != kernels_.rend(); ++kernel) {
      DestroyKernel(*kernel);
    }
    for (auto buffer = buffers_.rbegin(); buffer != buffers_.rend(); ++buffer) {
      vkDestroyBuffer(device_, buffer->buffer, nullptr);
      vkUnmapMemory(device_, buffer->memory);
      vkFreeMemory(device_, buffer->memory, nullptr);
    }
    vkDestroyFence(device_, fence_, nullptr);
    vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
    vkDestroyCommandPool(device_, command_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

HostBuffer Harness::CreateBuffer(VkDeviceSize size) {
  HostBuffer result;
  result.size = size;
  VkBufferCreateInfo buffer_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  buffer_info.size = size;
  buffer_info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  buffer_info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  BENCH_CHECK(vkCreateBuffer(device_, &buffer_info, nullptr, &result.buffer));
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device_, result.buffer, &requirements);
  if ((requirements.memoryTypeBits & (1u << memory_type_)) == 0) {
    throw BenchError("storage buffers cannot use the host-coherent memory type");
  }
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = memory_type_;
  BENCH_CHECK(vkAllocateMemory(device_, &allocate, nullptr, &result.memory));
  BENCH_CHECK(vkBindBufferMemory(device_, result.buffer, result.memory, 0));
  BENCH_CHECK(vkMapMemory(device_, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
  buffers_.push_back(result);
  return result;
}

std::vector<uint32_t> Harness::LoadShader(const std::string& name) const {
  return ReadSpirv(shader_dir_ + "/" + name + ".comp.spv");
}

std::vector<uint32_t> Harness::LoadSpirv(const std::string& file) const {
  return ReadSpirv(shader_dir_ + "/" + file + ".spv");
}

uint32_t Harness::MemoryTypeFor(uint32_t bits) const {
  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) return i;
  }
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if (bits & (1u << i)) return i;
  }
  throw BenchError("no memory type for an image");
}

ComputeKernel Harness::CreateKernel(const std::vector<uint32_t>& spirv, uint32_t binding_count,
                                    uint32_t push_constant_size) {
  ComputeKernel kernel;
  kernel.push_constant_size = push_constant_size;
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size() * sizeof(uint32_t);
  module_info.pCode = spirv.data();
  BENCH_CHECK(vkCreateShaderModule(device_, &module_info, nullptr, &kernel.module));

  std::vector<VkDescriptorSetLayoutBinding> bindings(binding_count);
  for (uint32_t i = 0; i < binding_count; ++i) {
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  }
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = binding_count;
  set_info.pBindings = bindings.data();
  BENCH_CHECK(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &kernel.set_layout));

  VkPushConstantRange push_range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_size};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &kernel.set_layout;
  layout_info.pushConstantRangeCount = push_constant_size > 0 ? 1 : 0;
  layout_info.pPushConstantRanges = &push_range;
  BENCH_CHECK(vkCreatePipelineLayout(device_, &layout_info, nullptr, &kernel.layout));

  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = kernel.module;
  pipeline_info.stage.pName = "main";
  pipeline_info.layout = kernel.layout;
  BENCH_CHECK(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &pipeline_info, nullptr,
                                       &kernel.pipeline));
  kernels_.push_back(kernel);
  return kernel;
}

void Harness::DestroyKernel(ComputeKernel& kernel) {
  if (kernel.pipeline == VK_NULL_HANDLE) return;
  vkDestroyPipeline(device_, kernel.pipeline, nullptr);
  vkDestroyPipelineLayout(device_, kernel.layout, nullptr);
  vkDestroyDescriptorSetLayout(device_, kernel.set_layout, nullptr);
  vkDestroyShaderModule(device_, kernel.module, nullptr);
  // Forget it in kernels_ too, so ~Harness does not destroy it twice.
  for (ComputeKernel& owned : kernels_) {
    if (owned.pipeline == kernel.pipeline) owned = ComputeKernel{};
  }
  kernel = ComputeKernel{};
}

VkDescriptorSet Harness::CreateSet(const ComputeKernel& kernel,
                                   const std::vector<HostBuffer>& buffers) {
  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = descriptor_pool_;
  allocate.descriptorSetCount = 1;
  allocate.pSetLayouts = &kernel.set_layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  BENCH_CHECK(vkAllocateDescriptorSets(device_, &allocate, &set));
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (size_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i].buffer, 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = static_cast<uint32_t>(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  return set;
}

VkCommandBuffer Harness::Record(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = command_pool_;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  BENCH_CHECK(vkAllocateCommandBuffers(device_, &allocate, &commands));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  BENCH_CHECK(vkBeginCommandBuffer(commands, &begin));
  record(commands);
  BENCH_CHECK(vkEndCommandBuffer(commands));
  return commands;
}

double Harness::SubmitAndWait(VkCommandBuffer commands) {
  BENCH_CHECK(vkResetFences(device_, 1, &fence_));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands;
  const auto start = std::chrono::steady_clock::now();
  BENCH_CHECK(vkQueueSubmit(queue_, 1, &submit, fence_));
  BENCH_CHECK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
  const auto stop = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

void Harness::Dispatch(VkCommandBuffer commands, const ComputeKernel& kernel, VkDescriptorSet set,
                       const void* push_constants, uint64_t groups) {
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout, 0, 1, &set, 0,
                          nullptr);
  if (kernel.push_constant_size > 0) {
    vkCmdPushConstants(commands, kernel.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       kernel.push_constant_size, push_constants);
  }
  const GroupCount count = SplitGroups(groups);
  vkCmdDispatch(commands, count.x, count.y, 1);
}

void Harness::ComputeToComputeBarrier(VkCommandBuffer commands) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0,
                       nullptr);
}

}  // namespace bench
