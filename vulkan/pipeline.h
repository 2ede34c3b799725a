// Pipeline layouts, compute pipelines and pipeline caches.
#pragma once

#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "spirv_exec/program.h"
#include "vulkan/descriptor.h"
#include "vulkan/object.h"

namespace vksim::icd {

struct PtxPipelineProgram;      // vulkan/ptx_pipeline.h
struct GraphicsPipelineState;   // vulkan/graphics_pipeline.h

class PipelineLayout {
 public:
  using VkHandle = VkPipelineLayout;
  PipelineLayout(std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>> sets,
                 uint32_t push_constant_bytes, uint32_t graphics_push_constant_bytes = 0)
      : sets_(std::move(sets)),
        push_constant_bytes_(push_constant_bytes),
        graphics_push_constant_bytes_(graphics_push_constant_bytes) {}

  // Null entries: VK_NULL_HANDLE set layouts (allowed with graphicsPipelineLibrary only).
  const std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>>& sets() const { return sets_; }
  // End of the highest push-constant range visible to the compute stage.
  uint32_t push_constant_bytes() const { return push_constant_bytes_; }
  // End of the highest push-constant range visible to the vertex or fragment stage.
  uint32_t graphics_push_constant_bytes() const { return graphics_push_constant_bytes_; }

 private:
  std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>> sets_;
  uint32_t push_constant_bytes_;
  uint32_t graphics_push_constant_bytes_;
};

class Pipeline {
 public:
  using VkHandle = VkPipeline;
  Pipeline(std::shared_ptr<const spirv_exec::Program> program, std::string name)
      : program_(std::move(program)), name_(std::move(name)) {}

  // A PTX pipeline (vulkan/ptx_pipeline.h): program() is null, ptx() is set.
  Pipeline(std::shared_ptr<const PtxPipelineProgram> ptx, std::string name)
      : ptx_(std::move(ptx)), name_(std::move(name)) {}

  // A SPIR-V pipeline that also runs on the PTX path (VKSIM_EXECUTOR=ptx or both).
  Pipeline(std::shared_ptr<const spirv_exec::Program> program, std::shared_ptr<const PtxPipelineProgram> ptx,
           std::string name)
      : program_(std::move(program)), ptx_(std::move(ptx)), name_(std::move(name)) {}

  // A graphics pipeline (vulkan/graphics_pipeline.h): program() and ptx() are null.
  Pipeline(std::shared_ptr<const GraphicsPipelineState> graphics, std::string name)
      : graphics_(std::move(graphics)), name_(std::move(name)) {}

  const std::shared_ptr<const GraphicsPipelineState>& graphics() const { return graphics_; }
  const std::shared_ptr<const spirv_exec::Program>& program() const { return program_; }
  const std::shared_ptr<const PtxPipelineProgram>& ptx() const { return ptx_; }
  const spirv_exec::ProgramInfo& info() const { return spirv_exec::GetProgramInfo(*program_); }
  const std::string& name() const { return name_; }  // "module 0x...:main" for reports

 private:
  std::shared_ptr<const spirv_exec::Program> program_;
  std::shared_ptr<const PtxPipelineProgram> ptx_;
  std::shared_ptr<const GraphicsPipelineState> graphics_;
  std::string name_;
};

// Empty when every descriptor `info` declares exists in `layout` with a matching type and
// count; otherwise why not.
std::string CheckResourcesAgainstLayout(const spirv_exec::ProgramInfo& info,
                                        const PipelineLayout& layout);

// The vkCreate*Pipelines protocol over `create_one(info, &pipeline)`: every create info in turn;
// an error outranks VK_PIPELINE_COMPILE_REQUIRED in the result; a failed pipeline with
// VK_PIPELINE_CREATE_EARLY_RETURN_ON_FAILURE_BIT ends the call, leaving the later handles null.
template <typename Info, typename CreateOne>
VkResult CreatePipelines(uint32_t count, const Info* infos, VkPipeline* pipelines, CreateOne&& create_one) {
  VkResult result = VK_SUCCESS;
  for (uint32_t i = 0; i < count; ++i) {
    const VkResult r = create_one(infos[i], &pipelines[i]);
    if (r == VK_SUCCESS) continue;
    if (r < 0 || result == VK_SUCCESS) result = r;
    if (infos[i].flags & VK_PIPELINE_CREATE_EARLY_RETURN_ON_FAILURE_BIT) {
      for (uint32_t j = i + 1; j < count; ++j) pipelines[j] = VK_NULL_HANDLE;
      break;
    }
  }
  return result;
}

// The specialization constants of a shader stage.
std::vector<spirv_exec::SpecializationConstant> SpecializationConstants(
    const VkSpecializationInfo* spec);

// A pipeline cache remembers which pipelines it has built (by key) and round-trips that list
// through vkGetPipelineCacheData behind the standard header. Programs are rebuilt every time,
// so the list is bookkeeping, not a speed-up yet.
class PipelineCache {
 public:
  using VkHandle = VkPipelineCache;
  PipelineCache(const VkPhysicalDeviceProperties& properties, const void* data, size_t size);

  void Remember(uint64_t key);
  // The vkGetPipelineCacheData protocol.
  VkResult GetData(size_t* size, void* data) const;
  void MergeFrom(const PipelineCache& other);
  size_t key_count() const;

 private:
  uint8_t uuid_[VK_UUID_SIZE];
  uint32_t vendor_id_, device_id_;
  mutable std::mutex mutex_;
  std::set<uint64_t> keys_;
};

}  // namespace vksim::icd
