// Recorded commands: small typed objects, each knowing how to execute itself on a queue thread
// and how to describe itself in one line (for traces and error reports). A command buffer is a
// list of these, recorded once and executed any number of times, so Execute is const and
// captures at record time everything Vulkan fixes at record time (pipeline, bound sets, push
// constants), while descriptor contents are read at execution time.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "graphics/draw.h"
#include "spirv_exec/resources.h"
#include "spirv_exec/program.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Buffer;
class CommandBuffer;
class DescriptorSet;
class DescriptorStore;
class Device;
class Event;
class Queue;
class QueryPool;

struct RenderingInstance;  // vulkan/draw_commands.h

// What draws add to the graphics counters of pipeline-statistics queries.
struct DrawStatistics {
  uint64_t input_vertices = 0, input_primitives = 0, vertex_invocations = 0;
  uint64_t clipping_invocations = 0, clipping_primitives = 0, fragment_invocations = 0;
  void Add(const graphics::DrawCounters& counters);
  void Add(const DrawStatistics& other);
};

struct ActiveQuery {
  QueryPool* pool;
  uint32_t query;
  uint64_t compute_invocations = 0;
  DrawStatistics graphics;
};

// What a command may touch while it executes.
struct ExecutionContext {
  Device* device;
  Queue* queue;
  std::vector<ActiveQuery> active_queries;  // pipeline-statistics queries begun, not ended
  // The render pass or dynamic rendering instance in progress (null outside one), and its
  // current subpass.
  std::shared_ptr<const RenderingInstance> rendering;
  uint32_t subpass = 0;
  // VKSIM_GRAPHICS_SKIPS (draw_commands.h): whether draws may skip work a scene does not need.
  bool graphics_skips = true;
};

class Command {
 public:
  virtual ~Command() = default;
  virtual void Execute(ExecutionContext& context) const = 0;
  virtual std::string Describe() const = 0;
};

// A descriptor set as bound for a dispatch: a set (contents read when the dispatch executes),
// or a push-descriptor snapshot, plus its dynamic offsets.
struct BoundSet {
  const DescriptorSet* set = nullptr;
  std::shared_ptr<const DescriptorStore> pushed;
  std::vector<uint32_t> dynamic_offsets;
  const DescriptorStore* store() const;
};

// The resources of `sets` for a shader launch; sets with dynamic offsets are resolved into
// `scratch`, which must outlive the launch.
spirv_exec::BoundResources ResolveBoundSets(
    const std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets>& sets,
    std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets>& scratch);

// The compute state a dispatch captures.
struct PtxPipelineProgram;  // vulkan/ptx_pipeline.h

struct ComputeBinding {
  std::shared_ptr<const spirv_exec::Program> program;
  std::shared_ptr<const PtxPipelineProgram> ptx;  // a PTX pipeline instead (program is null)
  std::string pipeline_name;
  std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets> sets;
  std::vector<std::byte> push_constants;
};

class DispatchCommand final : public Command {
 public:
  DispatchCommand(ComputeBinding binding, simt::Dim3 base, simt::Dim3 count)
      : binding_(std::move(binding)), base_(base), count_(count) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  friend class DispatchIndirectCommand;
  static void Run(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                  simt::Dim3 count);
  static void RunSpirv(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                       simt::Dim3 count);
  ComputeBinding binding_;
  simt::Dim3 base_, count_;
};

class DispatchIndirectCommand final : public Command {
 public:
  DispatchIndirectCommand(ComputeBinding binding, const Buffer* buffer, VkDeviceSize offset)
      : binding_(std::move(binding)), buffer_(buffer), offset_(offset) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  ComputeBinding binding_;
  const Buffer* buffer_;
  VkDeviceSize offset_;
};

class CopyBufferCommand final : public Command {
 public:
  CopyBufferCommand(const Buffer* src, const Buffer* dst, std::vector<VkBufferCopy> regions)
      : src_(src), dst_(dst), regions_(std::move(regions)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Buffer* src_;
  const Buffer* dst_;
  std::vector<VkBufferCopy> regions_;
};

class FillBufferCommand final : public Command {
 public:
  FillBufferCommand(const Buffer* dst, VkDeviceSize offset, VkDeviceSize size, uint32_t data)
      : dst_(dst), offset_(offset), size_(size), data_(data) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Buffer* dst_;
  VkDeviceSize offset_, size_;
  uint32_t data_;
};

class UpdateBufferCommand final : public Command {
 public:
  UpdateBufferCommand(const Buffer* dst, VkDeviceSize offset, std::vector<std::byte> data)
      : dst_(dst), offset_(offset), data_(std::move(data)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Buffer* dst_;
  VkDeviceSize offset_;
  std::vector<std::byte> data_;
};

// Commands of one queue execute one after another, each complete before the next starts, so
// every barrier is already satisfied; the command is kept so that traces show it.
class BarrierCommand final : public Command {
 public:
  explicit BarrierCommand(std::string what) : what_(std::move(what)) {}
  void Execute(ExecutionContext&) const override {}
  std::string Describe() const override { return what_; }

 private:
  std::string what_;
};

class SetEventCommand final : public Command {
 public:
  SetEventCommand(Event* event, bool set) : event_(event), set_(set) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  Event* event_;
  bool set_;
};

class WaitEventsCommand final : public Command {
 public:
  explicit WaitEventsCommand(std::vector<Event*> events) : events_(std::move(events)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  std::vector<Event*> events_;
};

class WriteTimestampCommand final : public Command {
 public:
  WriteTimestampCommand(QueryPool* pool, uint32_t query) : pool_(pool), query_(query) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  QueryPool* pool_;
  uint32_t query_;
};

class ResetQueryPoolCommand final : public Command {
 public:
  ResetQueryPoolCommand(QueryPool* pool, uint32_t first, uint32_t count)
      : pool_(pool), first_(first), count_(count) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  QueryPool* pool_;
  uint32_t first_, count_;
};

class BeginQueryCommand final : public Command {
 public:
  BeginQueryCommand(QueryPool* pool, uint32_t query) : pool_(pool), query_(query) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  QueryPool* pool_;
  uint32_t query_;
};

class EndQueryCommand final : public Command {
 public:
  EndQueryCommand(QueryPool* pool, uint32_t query) : pool_(pool), query_(query) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  QueryPool* pool_;
  uint32_t query_;
};

class CopyQueryPoolResultsCommand final : public Command {
 public:
  CopyQueryPoolResultsCommand(QueryPool* pool, uint32_t first, uint32_t count, const Buffer* dst,
                              VkDeviceSize offset, VkDeviceSize stride, VkQueryResultFlags flags)
      : pool_(pool), first_(first), count_(count), dst_(dst), offset_(offset), stride_(stride),
        flags_(flags) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  QueryPool* pool_;
  uint32_t first_, count_;
  const Buffer* dst_;
  VkDeviceSize offset_, stride_;
  VkQueryResultFlags flags_;
};

class ExecuteCommandsCommand final : public Command {
 public:
  explicit ExecuteCommandsCommand(std::vector<const CommandBuffer*> secondaries)
      : secondaries_(std::move(secondaries)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  std::vector<const CommandBuffer*> secondaries_;
};

}  // namespace vksim::icd
