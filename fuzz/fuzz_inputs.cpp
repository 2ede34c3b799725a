// See fuzz_inputs.h. The SPIR-V path mirrors what vkCreateShaderModule and
// vkCreateComputePipelines do (vulkan/shader_module.cpp, vulkan/pipeline.cpp): only modules the
// validator accepts are built, and only programs within the advertised device limits run, so
// every failure found here is reachable by an application through the ICD. The dispatch binds
// small buffers to every descriptor the program declares and caps the watchdog at a few
// thousand warp instructions, so endless loops cost microseconds.
#include "fuzz/fuzz_inputs.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "simt/machine_config.h"
#include "spirv_exec/compute_runner.h"
#include "spirv_exec/module_validation.h"
#include "spirv_exec/program.h"
#include "vulkan/physical_device.h"
#include "vulkan/pipeline.h"

namespace vksim::fuzz {
namespace {

// One simulated physical device for its properties and limits, made once per process.
const icd::PhysicalDevice& Device() {
  static const icd::PhysicalDevice* device = new icd::PhysicalDevice(nullptr);
  return *device;
}

uint32_t Mix(const uint8_t* data, size_t size) {
  uint32_t h = 2166136261u;  // FNV-1a: picks the machine shape from the input, reproducibly
  for (size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return h;
}

constexpr uint64_t kBudget = 20000;           // warp instructions per dispatch
constexpr size_t kBufferBytes = 256;          // per bound buffer
constexpr uint32_t kMaxBoundArrayElements = 8;  // the rest of an array stays a null descriptor

}  // namespace

Outcome RunSpirvInput(const uint8_t* data, size_t size) {
  std::vector<uint32_t> words(size / 4);
  if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
  if (!spirv_exec::ValidateModule(words).empty()) return Outcome::kRejectedByValidator;

  const uint32_t h = Mix(data, size);
  spirv_exec::ProgramOptions options;
  options.warp_width = 4u << (h % 5);  // 4..64
  options.optimize = (h >> 3) & 1;
  options.name = "fuzz";
  spirv_exec::BuildResult built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  if (built.program == nullptr) return Outcome::kRejectedByBuilder;

  const spirv_exec::ProgramInfo& info = spirv_exec::GetProgramInfo(*built.program);
  const VkPhysicalDeviceLimits& limits = Device().properties().limits;
  const simt::Dim3& wg = info.workgroup_size;
  if (wg.x > limits.maxComputeWorkGroupSize[0] || wg.y > limits.maxComputeWorkGroupSize[1] ||
      wg.z > limits.maxComputeWorkGroupSize[2] || wg.Volume() > limits.maxComputeWorkGroupInvocations ||
      info.workgroup_memory_bytes > limits.maxComputeSharedMemorySize ||
      info.push_constant_bytes > limits.maxPushConstantsSize) {
    return Outcome::kRejectedByLimits;
  }

  // Every declared descriptor gets a small zeroed buffer of its own (up to a few per array).
  std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets> sets;
  std::vector<std::vector<std::byte>> storage;
  storage.reserve(64);
  for (const spirv_exec::ResourceUse& use : info.resources) {
    if (use.set >= spirv_exec::kMaxBoundDescriptorSets || use.binding > 64) continue;
    auto& bindings = sets[use.set].bindings;
    if (bindings.size() <= use.binding) bindings.resize(use.binding + 1);
    const uint32_t count = std::min(use.array_size == 0 ? 2u : use.array_size, kMaxBoundArrayElements);
    bindings[use.binding].assign(count, spirv_exec::Descriptor{});
    for (uint32_t e = 0; e < count && storage.size() < storage.capacity(); ++e) {
      storage.emplace_back(kBufferBytes, std::byte{0});
      bindings[use.binding][e] = spirv_exec::Descriptor{use.kind, {storage.back().data(), kBufferBytes}};
    }
  }
  std::array<std::byte, spirv_exec::kMaxPushConstantsSize> push{};

  simt::MachineConfig machine;
  machine.warp_width = options.warp_width;
  machine.worker_threads = 1;
  machine.instruction_budget = kBudget;
  spirv_exec::DispatchRequest request;
  request.program = built.program.get();
  for (uint32_t s = 0; s < spirv_exec::kMaxBoundDescriptorSets; ++s) request.resources.sets[s] = &sets[s];
  request.resources.push_constants = push;
  request.group_count = {2, 1, 1};
  request.machine = &machine;
  spirv_exec::RunCompute(request);
  return Outcome::kDispatched;
}

void RunPipelineCacheInput(const uint8_t* data, size_t size) {
  const VkPhysicalDeviceProperties& properties = Device().properties();
  icd::PipelineCache cache(properties, size == 0 ? nullptr : data, size);
  icd::PipelineCache other(properties, nullptr, 0);
  other.Remember(0x1234);
  cache.MergeFrom(other);
  size_t full = 0;
  cache.GetData(&full, nullptr);
  std::vector<uint8_t> out(full);
  size_t written = full;
  cache.GetData(&written, out.data());
  // What it wrote is itself valid cache data and reads back to the same keys.
  icd::PipelineCache again(properties, out.data(), written);
  if (again.key_count() != cache.key_count()) __builtin_trap();
  // A short destination gets a prefix (VK_INCOMPLETE), never an overrun.
  size_t shorter = full > 0 ? full - 1 : 0;
  cache.GetData(&shorter, out.data());
}

std::vector<uint8_t> ValidPipelineCacheData() {
  icd::PipelineCache cache(Device().properties(), nullptr, 0);
  for (uint64_t key : {uint64_t{1}, uint64_t{0x9e3779b97f4a7c15}, ~uint64_t{0}}) cache.Remember(key);
  size_t size = 0;
  cache.GetData(&size, nullptr);
  std::vector<uint8_t> data(size);
  cache.GetData(&size, data.data());
  return data;
}

}  // namespace vksim::fuzz
