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

struct PtxPipelineProgram;  // vulkan/ptx_pipeline.h

class PipelineLayout {
 public:
  using VkHandle = VkPipelineLayout;
  PipelineLayout(std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>> sets,
                 uint32_t push_constant_bytes)
      : sets_(std::move(sets)), push_constant_bytes_(push_constant_bytes) {}

  // Null entries: VK_NULL_HANDLE set layouts (allowed with graphicsPipelineLibrary only).
  const std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>>& sets() const { return sets_; }
  // End of the highest push-constant range visible to the compute stage.
  uint32_t push_constant_bytes() const { return push_constant_bytes_; }

 private:
  std::vector<std::shared_ptr<const DescriptorSetLayoutInfo>> sets_;
  uint32_t push_constant_bytes_;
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

  const std::shared_ptr<const spirv_exec::Program>& program() const { return program_; }
  const std::shared_ptr<const PtxPipelineProgram>& ptx() const { return ptx_; }
  const spirv_exec::ProgramInfo& info() const { return spirv_exec::GetProgramInfo(*program_); }
  const std::string& name() const { return name_; }  // "module 0x...:main" for reports

 private:
  std::shared_ptr<const spirv_exec::Program> program_;
  std::shared_ptr<const PtxPipelineProgram> ptx_;
  std::string name_;
};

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
