// Pipeline layouts, compute pipelines and pipeline caches (graphics pipelines:
// graphics_pipeline.cpp) (Vulkan spec, "Pipelines",
// "Pipeline Cache"). vkCreateComputePipelines applies specialization constants and the required
// subgroup size, decodes the module once into an immutable spirv_exec::Program, and checks what
// the Program uses against the pipeline layout and the device limits. Any failure prints a
// "vksim: " message (stderr and the debug messengers) naming the module, entry point and reason,
// and returns VK_ERROR_UNKNOWN. VkPipelineCreationFeedbackCreateInfo, when chained, gets the
// build's wall time for the pipeline and its one stage; the cache is never a hit (programs are
// always rebuilt), so no cache-hit bit is set.
//
// Pipeline creation cache control (Vulkan 1.3, pipelineCreationCacheControl): vksim keeps no
// built programs in its caches, so every pipeline needs building; one created with
// VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT is therefore not built: its handle is
// VK_NULL_HANDLE and the call returns VK_PIPELINE_COMPILE_REQUIRED (the spec lets an
// implementation answer so for any pipeline). A pipeline with
// VK_PIPELINE_CREATE_EARLY_RETURN_ON_FAILURE_BIT that is not created ends the call: the later
// create infos are not looked at and their handles are VK_NULL_HANDLE. Errors take precedence
// over VK_PIPELINE_COMPILE_REQUIRED in the call's result. A cache created with
// VK_PIPELINE_CACHE_CREATE_EXTERNALLY_SYNCHRONIZED_BIT keeps its own lock all the same.
//
// Pipeline cache data: VkPipelineCacheHeaderVersionOne (32 bytes; vendorID, deviceID and
// pipelineCacheUUID of this vksim build) followed by a uint64 count and that many uint64
// pipeline keys. Data whose header or length does not match is ignored, as the spec requires:
// the cache starts empty.
#include "vulkan/pipeline.h"

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "simt/machine_config.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/physical_device.h"
#include "vulkan/ptx_pipeline.h"
#include "vulkan/shader_module.h"

namespace vksim::icd {

// --- Pipeline cache -----------------------------------------------------------------------

PipelineCache::PipelineCache(const VkPhysicalDeviceProperties& properties, const void* data,
                             size_t size)
    : vendor_id_(properties.vendorID), device_id_(properties.deviceID) {
  std::memcpy(uuid_, properties.pipelineCacheUUID, VK_UUID_SIZE);
  // The header is read word by word: application bytes are not a valid enum value in general.
  struct RawHeader {
    uint32_t header_size, header_version, vendor_id, device_id;
    uint8_t uuid[VK_UUID_SIZE];
  } header;
  static_assert(sizeof(RawHeader) == sizeof(VkPipelineCacheHeaderVersionOne));
  if (data == nullptr || size < sizeof(header) + sizeof(uint64_t)) return;
  std::memcpy(&header, data, sizeof(header));
  if (header.header_size != sizeof(header) ||
      header.header_version != static_cast<uint32_t>(VK_PIPELINE_CACHE_HEADER_VERSION_ONE) ||
      header.vendor_id != vendor_id_ || header.device_id != device_id_ ||
      std::memcmp(header.uuid, uuid_, VK_UUID_SIZE) != 0) {
    return;  // foreign or stale data
  }
  const auto* bytes = static_cast<const std::byte*>(data);
  uint64_t count;
  std::memcpy(&count, bytes + sizeof(header), sizeof(count));
  if (count > (size - sizeof(header) - sizeof(count)) / sizeof(uint64_t)) return;
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t key;
    std::memcpy(&key, bytes + sizeof(header) + sizeof(count) + i * sizeof(key), sizeof(key));
    keys_.insert(key);
  }
}

void PipelineCache::Remember(uint64_t key) {
  std::lock_guard lock(mutex_);
  keys_.insert(key);
}

size_t PipelineCache::key_count() const {
  std::lock_guard lock(mutex_);
  return keys_.size();
}

VkResult PipelineCache::GetData(size_t* size, void* data) const {
  std::lock_guard lock(mutex_);
  VkPipelineCacheHeaderVersionOne header{};
  const size_t fixed = sizeof(header) + sizeof(uint64_t);
  const size_t full = fixed + keys_.size() * sizeof(uint64_t);
  if (data == nullptr) {
    *size = full;
    return VK_SUCCESS;
  }
  if (*size < fixed) {
    *size = 0;
    return VK_INCOMPLETE;
  }
  // Write the header and as many whole keys as fit; the result is itself valid cache data.
  uint64_t count = std::min<uint64_t>(keys_.size(), (*size - fixed) / sizeof(uint64_t));
  header.headerSize = sizeof(header);
  header.headerVersion = VK_PIPELINE_CACHE_HEADER_VERSION_ONE;
  header.vendorID = vendor_id_;
  header.deviceID = device_id_;
  std::memcpy(header.pipelineCacheUUID, uuid_, VK_UUID_SIZE);
  auto* out = static_cast<std::byte*>(data);
  std::memcpy(out, &header, sizeof(header));
  std::memcpy(out + sizeof(header), &count, sizeof(count));
  auto it = keys_.begin();
  for (uint64_t i = 0; i < count; ++i, ++it) {
    std::memcpy(out + fixed + i * sizeof(uint64_t), &*it, sizeof(uint64_t));
  }
  *size = fixed + count * sizeof(uint64_t);
  return count < keys_.size() ? VK_INCOMPLETE : VK_SUCCESS;
}

void PipelineCache::MergeFrom(const PipelineCache& other) {
  std::set<uint64_t> keys;
  {
    std::lock_guard lock(other.mutex_);
    keys = other.keys_;
  }
  std::lock_guard lock(mutex_);
  keys_.insert(keys.begin(), keys.end());
}

VkResult vkCreatePipelineCache(VkDevice device, const VkPipelineCacheCreateInfo* pCreateInfo,
                               const VkAllocationCallbacks* pAllocator,
                               VkPipelineCache* pPipelineCache) {
  return CreateObject<PipelineCache>(pAllocator, pPipelineCache,
                                     FromHandle<Device>(device)->physical_device()->properties(),
                                     pCreateInfo->pInitialData, pCreateInfo->initialDataSize);
}

void vkDestroyPipelineCache(VkDevice, VkPipelineCache pipelineCache,
                            const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<PipelineCache>(pipelineCache));
}

VkResult vkGetPipelineCacheData(VkDevice, VkPipelineCache pipelineCache, size_t* pDataSize,
                                void* pData) {
  return FromHandle<PipelineCache>(pipelineCache)->GetData(pDataSize, pData);
}

VkResult vkMergePipelineCaches(VkDevice, VkPipelineCache dstCache, uint32_t srcCacheCount,
                               const VkPipelineCache* pSrcCaches) {
  for (uint32_t i = 0; i < srcCacheCount; ++i) {
    FromHandle<PipelineCache>(dstCache)->MergeFrom(*FromHandle<PipelineCache>(pSrcCaches[i]));
  }
  return VK_SUCCESS;
}

// --- Pipeline layouts ---------------------------------------------------------------------

VkResult vkCreatePipelineLayout(VkDevice, const VkPipelineLayoutCreateInfo* pCreateInfo,
                                const VkAllocationCallbacks* pAllocator,
                                VkPipelineLayout* pPipelineLayout) {
  std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>> sets;
  for (uint32_t i = 0; i < pCreateInfo->setLayoutCount; ++i) {
    auto* layout = FromHandle<DescriptorSetLayout>(pCreateInfo->pSetLayouts[i]);
    sets.push_back(layout != nullptr ? layout->info() : nullptr);
  }
  uint32_t push_bytes = 0, graphics_push_bytes = 0;
  for (uint32_t i = 0; i < pCreateInfo->pushConstantRangeCount; ++i) {
    const VkPushConstantRange& r = pCreateInfo->pPushConstantRanges[i];
    if (r.stageFlags & VK_SHADER_STAGE_COMPUTE_BIT) push_bytes = std::max(push_bytes, r.offset + r.size);
    if (r.stageFlags & (VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT)) {
      graphics_push_bytes = std::max(graphics_push_bytes, r.offset + r.size);
    }
  }
  return CreateObject<PipelineLayout>(pAllocator, pPipelineLayout, std::move(sets), push_bytes,
                                      graphics_push_bytes);
}

void vkDestroyPipelineLayout(VkDevice, VkPipelineLayout pipelineLayout,
                             const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<PipelineLayout>(pipelineLayout));
}

// --- Compute pipelines --------------------------------------------------------------------

std::vector<spirv_exec::SpecializationConstant> SpecializationConstants(
    const VkSpecializationInfo* spec) {
  std::vector<spirv_exec::SpecializationConstant> constants;
  if (spec == nullptr) return constants;
  const auto* data = static_cast<const std::byte*>(spec->pData);
  for (uint32_t i = 0; i < spec->mapEntryCount; ++i) {
    const VkSpecializationMapEntry& e = spec->pMapEntries[i];
    constants.push_back({e.constantID, std::vector<std::byte>(data + e.offset, data + e.offset + e.size)});
  }
  return constants;
}

namespace {

const char* KindName(spirv_exec::DescriptorKind kind) {
  switch (kind) {
    case spirv_exec::DescriptorKind::kNone: return "unsupported resource";
    case spirv_exec::DescriptorKind::kStorageBuffer: return "storage buffer";
    case spirv_exec::DescriptorKind::kUniformBuffer: return "uniform buffer";
    case spirv_exec::DescriptorKind::kSampler: return "sampler";
    case spirv_exec::DescriptorKind::kSampledImage: return "sampled image";
    case spirv_exec::DescriptorKind::kCombinedImageSampler: return "combined image sampler";
    case spirv_exec::DescriptorKind::kStorageImage: return "storage image";
    case spirv_exec::DescriptorKind::kUniformTexelBuffer: return "uniform texel buffer";
    case spirv_exec::DescriptorKind::kStorageTexelBuffer: return "storage texel buffer";
    case spirv_exec::DescriptorKind::kInputAttachment: return "input attachment";
  }
  return "?";
}

}  // namespace

std::string CheckResourcesAgainstLayout(const spirv_exec::ProgramInfo& info,
                                        const PipelineLayout& layout) {
  char message[256];
  for (const spirv_exec::ResourceUse& use : info.resources) {
    const DescriptorSetLayoutInfo* set =
        use.set < layout.sets().size() ? layout.sets()[use.set].get() : nullptr;
    const DescriptorBinding* binding = set != nullptr ? set->Find(use.binding) : nullptr;
    if (binding == nullptr) {
      std::snprintf(message, sizeof(message),
                    "the shader uses set %u binding %u (%s), which the pipeline layout does not "
                    "have",
                    use.set, use.binding, KindName(use.kind));
      return message;
    }
    // A combined image sampler may also be read as its image or its sampler alone (Vulkan spec,
    // "Shader Resource and Descriptor Type Correspondence").
    const bool part_of_combined = binding->type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER &&
                                  (use.kind == spirv_exec::DescriptorKind::kSampledImage ||
                                   use.kind == spirv_exec::DescriptorKind::kSampler);
    if (KindOf(binding->type) != use.kind && !part_of_combined) {
      std::snprintf(message, sizeof(message),
                    "set %u binding %u is a %s in the shader but a %s in the pipeline layout",
                    use.set, use.binding, KindName(use.kind), DescriptorTypeName(binding->type));
      return message;
    }
    if (use.array_size > binding->count) {
      std::snprintf(message, sizeof(message),
                    "set %u binding %u has %u descriptors in the shader but %u in the layout",
                    use.set, use.binding, use.array_size, binding->count);
      return message;
    }
  }
  return {};
}

namespace {

// Empty when the Program fits the layout and the device limits; otherwise why not.
std::string CheckAgainstLayout(const spirv_exec::ProgramInfo& info, const PipelineLayout& layout,
                               const VkPhysicalDeviceLimits& limits) {
  char message[256];
  if (std::string resources = CheckResourcesAgainstLayout(info, layout); !resources.empty()) {
    return resources;
  }
  if (info.push_constant_bytes > layout.push_constant_bytes()) {
    std::snprintf(message, sizeof(message),
                  "the shader reads %u bytes of push constants; the layout's compute ranges "
                  "cover %u",
                  info.push_constant_bytes, layout.push_constant_bytes());
    return message;
  }
  const simt::Dim3& size = info.workgroup_size;
  if (size.x > limits.maxComputeWorkGroupSize[0] || size.y > limits.maxComputeWorkGroupSize[1] ||
      size.z > limits.maxComputeWorkGroupSize[2] ||
      size.Volume() > limits.maxComputeWorkGroupInvocations) {
    std::snprintf(message, sizeof(message), "workgroup size %ux%ux%u exceeds the device limits",
                  size.x, size.y, size.z);
    return message;
  }
  if (info.workgroup_memory_bytes > limits.maxComputeSharedMemorySize) {
    std::snprintf(message, sizeof(message),
                  "the shader needs %u bytes of workgroup memory; the limit is %u",
                  info.workgroup_memory_bytes, limits.maxComputeSharedMemorySize);
    return message;
  }
  return {};
}

VkResult CreateComputePipeline(Device* device, PipelineCache* cache,
                               const VkComputePipelineCreateInfo& info,
                               const VkAllocationCallbacks* allocator, VkPipeline* out) {
  *out = VK_NULL_HANDLE;
  if (info.flags & VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT) {
    return VK_PIPELINE_COMPILE_REQUIRED;  // nothing is ever cached ready-built (see the top)
  }
  const auto started = std::chrono::steady_clock::now();
  const VkPipelineShaderStageCreateInfo& stage = info.stage;
  const ShaderModule* module = FromHandle<ShaderModule>(stage.module);
  const char* entry = stage.pName;
  if (module == nullptr) {
    Report(device, MessageKind::kPipelineBuild, "vkCreateComputePipelines: no shader module given");
    return VK_ERROR_UNKNOWN;
  }
  if (module->is_ptx()) return CreatePtxComputePipeline(device, *module, info, allocator, out);
  const std::vector<spirv_exec::SpecializationConstant> constants =
      SpecializationConstants(stage.pSpecializationInfo);
  spirv_exec::ProgramOptions options;
  options.warp_width = simt::DefaultMachineConfig().warp_width;
  if (const auto* required = FindInChain<VkPipelineShaderStageRequiredSubgroupSizeCreateInfo>(
          stage.pNext, VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_REQUIRED_SUBGROUP_SIZE_CREATE_INFO)) {
    options.warp_width = required->requiredSubgroupSize;
  }
  options.name = module->name();
  const std::string name = module->name() + ":" + entry;

  spirv_exec::BuildResult built =
      spirv_exec::BuildComputeProgram(module->words(), entry, constants, options);
  if (built.program == nullptr) {
    Report(device, MessageKind::kPipelineBuild,
           "vkCreateComputePipelines: cannot build " + name + ": " + built.error,
           ObjectOf(VK_OBJECT_TYPE_SHADER_MODULE, stage.module));
    return VK_ERROR_UNKNOWN;
  }
  const auto* layout = FromHandle<PipelineLayout>(info.layout);
  std::string mismatch = CheckAgainstLayout(spirv_exec::GetProgramInfo(*built.program), *layout,
                                            device->physical_device()->properties().limits);
  if (!mismatch.empty()) {
    Report(device, MessageKind::kLayoutMismatch,
           "vkCreateComputePipelines: " + name + " does not fit its layout: " + mismatch,
           ObjectOf(VK_OBJECT_TYPE_PIPELINE_LAYOUT, info.layout));
    return VK_ERROR_UNKNOWN;
  }
  if (cache != nullptr) {
    uint64_t key = module->hash();
    key = HashBytes(entry, std::strlen(entry), key);
    key = HashBytes(&options.warp_width, sizeof(options.warp_width), key);
    for (const auto& c : constants) {
      key = HashBytes(&c.constant_id, sizeof(c.constant_id), key);
      key = HashBytes(c.bytes.data(), c.bytes.size(), key);
    }
    cache->Remember(key);
  }
  // VKSIM_EXECUTOR=ptx/both: the same entry point through SPIR-V -> PTX -> the PTX executor.
  std::shared_ptr<const PtxPipelineProgram> ptx;
  if (const ExecutorMode mode = ExecutorModeFromEnvironment(); mode != ExecutorMode::kSpirv) {
    ptx = CreateTranslatedPtxProgram(device, *module, info, options.warp_width, mode);
    if (ptx == nullptr) return VK_ERROR_UNKNOWN;
  }
  VkResult result = CreateObject<Pipeline>(allocator, out, std::move(built.program), std::move(ptx), name);
  if (result == VK_SUCCESS) {
    const auto* feedback = FindInChain<VkPipelineCreationFeedbackCreateInfo>(
        info.pNext, VK_STRUCTURE_TYPE_PIPELINE_CREATION_FEEDBACK_CREATE_INFO);
    if (feedback != nullptr) {
      const uint64_t ns = static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                    std::chrono::steady_clock::now() - started)
                                                    .count());
      // The one stage is the whole build: it gets the same duration as the pipeline.
      const VkPipelineCreationFeedback done{VK_PIPELINE_CREATION_FEEDBACK_VALID_BIT, ns};
      *feedback->pPipelineCreationFeedback = done;
      for (uint32_t i = 0; i < feedback->pipelineStageCreationFeedbackCount; ++i) {
        feedback->pPipelineStageCreationFeedbacks[i] = done;
      }
    }
  }
  return result;
}

}  // namespace

VkResult vkCreateComputePipelines(VkDevice device, VkPipelineCache pipelineCache,
                                  uint32_t createInfoCount,
                                  const VkComputePipelineCreateInfo* pCreateInfos,
                                  const VkAllocationCallbacks* pAllocator, VkPipeline* pPipelines) {
  return CreatePipelines(createInfoCount, pCreateInfos, pPipelines,
                         [&](const VkComputePipelineCreateInfo& info, VkPipeline* out) {
                           return CreateComputePipeline(FromHandle<Device>(device),
                                                        FromHandle<PipelineCache>(pipelineCache), info,
                                                        pAllocator, out);
                         });
}

void vkDestroyPipeline(VkDevice, VkPipeline pipeline, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Pipeline>(pipeline));
}

}  // namespace vksim::icd
