// accuracy-nvidia-runner: replays the accuracy suite's dispatches on a real Vulkan device (issue 6,
// item 6). `vksim-accuracy --hardware --dump DIR` writes the dispatches (manifest.txt, inputs.bin,
// shaders/*.spv); this program runs each one on the first Vulkan device the loader offers and
// appends every output buffer to results.bin; `vksim-accuracy --replay` measures those results
// against the suite's MPFR reference back on the build machine. It is deliberately standalone,
// C++17 linked only against libvulkan, so that run_on_nvidia.sh can build it with g++ on a
// machine that has a driver, the loader and the headers but neither vksim nor glslang nor MPFR.
//
//   accuracy-nvidia-runner DUMP_DIR OUT_DIR     writes OUT_DIR/results.bin and OUT_DIR/device.txt
//
// Every feature the device supports is enabled (the shaders need fp16/fp64/int64 arithmetic and
// 16-bit storage); no float-controls execution modes are requested, so the driver's defaults are
// what is measured, as an application that asks for nothing would see them.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

void Check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) {
    std::fprintf(stderr, "%s failed: VkResult %d\n", what, static_cast<int>(r));
    std::exit(1);
  }
}
#define CHECK(call) Check((call), #call)

std::vector<char> ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(1);
  }
  return std::vector<char>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct BufferSpec {
  uint64_t size = 0;
  bool input = false;
};
struct Dispatch {
  std::string shader;
  uint32_t op = 0, count = 0;
  std::vector<BufferSpec> buffers;
};

struct Kernel {
  VkShaderModule module = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DUMP_DIR OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dump = argv[1], out_dir = argv[2];

  // The manifest: "dispatch SHADER OP COUNT NBUF (SIZE in HASH | SIZE out)...".
  std::vector<Dispatch> dispatches;
  {
    std::ifstream manifest(dump + "/manifest.txt");
    for (std::string line; std::getline(manifest, line);) {
      std::istringstream in(line);
      std::string word;
      in >> word;
      if (word != "dispatch") continue;
      Dispatch d;
      size_t n = 0;
      in >> d.shader >> d.op >> d.count >> n;
      for (size_t i = 0; i < n; ++i) {
        BufferSpec b;
        std::string kind, hash;
        in >> b.size >> kind;
        b.input = kind == "in";
        if (b.input) in >> hash;
        d.buffers.push_back(b);
      }
      dispatches.push_back(d);
    }
  }
  std::ifstream inputs(dump + "/inputs.bin", std::ios::binary);
  std::ofstream results(out_dir + "/results.bin", std::ios::binary);
  if (dispatches.empty() || !inputs || !results) {
    std::fprintf(stderr, "bad dump directory %s or output directory %s\n", dump.c_str(), out_dir.c_str());
    return 1;
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "accuracy-nvidia-runner";
  app.apiVersion = VK_API_VERSION_1_2;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  VkInstance instance;
  CHECK(vkCreateInstance(&instance_info, nullptr, &instance));
  uint32_t count = 0;
  CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  if (count == 0) {
    std::fprintf(stderr, "no Vulkan device\n");
    return 1;
  }
  std::vector<VkPhysicalDevice> physicals(count);
  CHECK(vkEnumeratePhysicalDevices(instance, &count, physicals.data()));
  // A discrete GPU if there is one (a CPU driver may be installed beside it).
  VkPhysicalDevice physical = physicals[0];
  for (VkPhysicalDevice p : physicals) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(p, &props);
    if (props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
      physical = p;
      break;
    }
  }
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceFloatControlsProperties float_controls{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FLOAT_CONTROLS_PROPERTIES};
  float_controls.pNext = &driver;
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &float_controls;
  vkGetPhysicalDeviceProperties2(physical, &props2);
  {
    std::ofstream device_text(out_dir + "/device.txt");
    device_text << "device " << props2.properties.deviceName << "\n"
                << "driver " << driver.driverName << " " << driver.driverInfo << "\n"
                << "denormPreserve32 " << float_controls.shaderDenormPreserveFloat32 << " flushToZero32 "
                << float_controls.shaderDenormFlushToZeroFloat32 << " denormPreserve16 "
                << float_controls.shaderDenormPreserveFloat16 << " signedZeroInfNanPreserve32 "
                << float_controls.shaderSignedZeroInfNanPreserveFloat32 << "\n";
  }
  std::printf("device %s, driver %s %s\n", props2.properties.deviceName, driver.driverName, driver.driverInfo);

  // Every supported feature on (the chain as queried is what is passed to vkCreateDevice).
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan11Features features11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  features11.pNext = &features12;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &features11;
  vkGetPhysicalDeviceFeatures2(physical, &features);
  features.features.robustBufferAccess = VK_FALSE;  // costs time, changes no arithmetic

  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  uint32_t family = 0;
  while (family < count && (families[family].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0) ++family;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.pNext = &features;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  VkDevice device;
  CHECK(vkCreateDevice(physical, &device_info, nullptr, &device));
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  VkPhysicalDeviceMemoryProperties memory_props;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory_props);
  const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  uint32_t memory_type = UINT32_MAX;
  for (uint32_t i = 0; i < memory_props.memoryTypeCount; ++i) {
    if ((memory_props.memoryTypes[i].propertyFlags & wanted) == wanted) {
      memory_type = i;
      break;
    }
  }

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = family;
  VkCommandPool command_pool;
  CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &command_pool));
  VkCommandBufferAllocateInfo cb_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cb_info.commandPool = command_pool;
  cb_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cb_info.commandBufferCount = 1;
  VkCommandBuffer commands;
  CHECK(vkAllocateCommandBuffers(device, &cb_info, &commands));
  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 16};
  VkDescriptorPoolCreateInfo dp_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dp_info.maxSets = 1;
  dp_info.poolSizeCount = 1;
  dp_info.pPoolSizes = &pool_size;
  VkDescriptorPool descriptor_pool;
  CHECK(vkCreateDescriptorPool(device, &dp_info, nullptr, &descriptor_pool));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));

  std::map<std::string, Kernel> kernels;
  auto kernel_for = [&](const Dispatch& d) -> Kernel& {
    Kernel& k = kernels[d.shader];
    if (k.pipeline != VK_NULL_HANDLE) return k;
    const std::vector<char> code = ReadFile(dump + "/shaders/" + d.shader + ".spv");
    VkShaderModuleCreateInfo sm{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    sm.codeSize = code.size();
    sm.pCode = reinterpret_cast<const uint32_t*>(code.data());
    CHECK(vkCreateShaderModule(device, &sm, nullptr, &k.module));
    std::vector<VkDescriptorSetLayoutBinding> bindings(d.buffers.size());
    for (uint32_t i = 0; i < bindings.size(); ++i) {
      bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    }
    VkDescriptorSetLayoutCreateInfo sl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sl.bindingCount = static_cast<uint32_t>(bindings.size());
    sl.pBindings = bindings.data();
    CHECK(vkCreateDescriptorSetLayout(device, &sl, nullptr, &k.set_layout));
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 8};
    VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pl.setLayoutCount = 1;
    pl.pSetLayouts = &k.set_layout;
    pl.pushConstantRangeCount = 1;
    pl.pPushConstantRanges = &range;
    CHECK(vkCreatePipelineLayout(device, &pl, nullptr, &k.layout));
    VkComputePipelineCreateInfo cp{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    cp.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                k.module, "main", nullptr};
    cp.layout = k.layout;
    CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &cp, nullptr, &k.pipeline));
    return k;
  };

  for (const Dispatch& d : dispatches) {
    Kernel& k = kernel_for(d);
    std::vector<VkBuffer> buffers;
    std::vector<VkDeviceMemory> memories;
    std::vector<void*> mapped;
    for (const BufferSpec& b : d.buffers) {
      VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
      bi.size = b.size == 0 ? 16 : b.size;
      bi.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
      VkBuffer buffer;
      CHECK(vkCreateBuffer(device, &bi, nullptr, &buffer));
      VkMemoryRequirements req;
      vkGetBufferMemoryRequirements(device, buffer, &req);
      VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
      ai.allocationSize = req.size;
      ai.memoryTypeIndex = memory_type;
      VkDeviceMemory memory;
      CHECK(vkAllocateMemory(device, &ai, nullptr, &memory));
      CHECK(vkBindBufferMemory(device, buffer, memory, 0));
      void* p = nullptr;
      CHECK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &p));
      if (b.input) {
        inputs.read(static_cast<char*>(p), static_cast<std::streamsize>(b.size));
      } else {
        std::memset(p, 0, b.size);
      }
      buffers.push_back(buffer);
      memories.push_back(memory);
      mapped.push_back(p);
    }
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = descriptor_pool;
    dsa.descriptorSetCount = 1;
    dsa.pSetLayouts = &k.set_layout;
    VkDescriptorSet set;
    CHECK(vkAllocateDescriptorSets(device, &dsa, &set));
    std::vector<VkDescriptorBufferInfo> infos(buffers.size());
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (uint32_t i = 0; i < buffers.size(); ++i) {
      infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set, i, 0, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   nullptr, &infos[i], nullptr};
    }
    vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    CHECK(vkBeginCommandBuffer(commands, &begin));
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, k.pipeline);
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, k.layout, 0, 1, &set, 0, nullptr);
    const uint32_t push[2] = {d.op, d.count};
    vkCmdPushConstants(commands, k.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, push);
    vkCmdDispatch(commands, (d.count + 63) / 64, 1, 1);  // local_size_x = 64 in every shader
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT,
                            VK_ACCESS_HOST_READ_BIT};
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
    CHECK(vkEndCommandBuffer(commands));
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands;
    CHECK(vkQueueSubmit(queue, 1, &submit, fence));
    CHECK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    CHECK(vkResetFences(device, 1, &fence));
    CHECK(vkResetCommandBuffer(commands, 0));
    CHECK(vkResetDescriptorPool(device, descriptor_pool, 0));

    for (size_t i = 0; i < buffers.size(); ++i) {
      if (!d.buffers[i].input) {
        results.write(static_cast<const char*>(mapped[i]), static_cast<std::streamsize>(d.buffers[i].size));
      }
      vkUnmapMemory(device, memories[i]);
      vkDestroyBuffer(device, buffers[i], nullptr);
      vkFreeMemory(device, memories[i], nullptr);
    }
  }
  std::printf("%zu dispatches run\n", dispatches.size());

  for (auto& [name, k] : kernels) {
    vkDestroyPipeline(device, k.pipeline, nullptr);
    vkDestroyPipelineLayout(device, k.layout, nullptr);
    vkDestroyDescriptorSetLayout(device, k.set_layout, nullptr);
    vkDestroyShaderModule(device, k.module, nullptr);
  }
  vkDestroyFence(device, fence, nullptr);
  vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
  vkDestroyCommandPool(device, command_pool, nullptr);
  vkDestroyDevice(device, nullptr);
  vkDestroyInstance(instance, nullptr);
  return results ? 0 : 1;
}
