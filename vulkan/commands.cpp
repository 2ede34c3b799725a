// Execution and description of every recorded command (see commands.h). Transfers clamp to
// the buffers' extents so that an invalid region can never write outside the application's
// memory; dispatches resolve dynamic offsets into a per-execution copy of the set contents and
// turn an executor fault into device loss with the fault's report. Every dispatch also gets the
// device's allocation map (buffer device addresses) and adds its counts to the process totals
// that VKSIM_STATS_FILE reports (stats.h).
#include "vulkan/commands.h"

#include <algorithm>
#include <cstring>

#include "spirv_exec/compute_runner.h"
#include "vulkan/buffer.h"
#include "vulkan/capture.h"
#include "vulkan/command_buffer.h"
#include "vulkan/descriptor.h"
#include "vulkan/ptx_pipeline.h"
#include "vulkan/device.h"
#include "vulkan/query.h"
#include "vulkan/stats.h"
#include "vulkan/sync.h"

namespace vksim::icd {

namespace {

std::string Dim(simt::Dim3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

// The bytes [offset, offset + size) of `buffer`, clamped to it.
std::pair<std::byte*, VkDeviceSize> Range(const Buffer* buffer, VkDeviceSize offset,
                                          VkDeviceSize size) {
  if (buffer == nullptr || buffer->data() == nullptr || offset >= buffer->size()) return {nullptr, 0};
  return {buffer->data() + offset, std::min(size, buffer->size() - offset)};
}

}  // namespace

const DescriptorStore* BoundSet::store() const {
  if (set != nullptr) return &set->store();
  return pushed.get();
}

spirv_exec::BoundResources ResolveBoundSets(
    const std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets>& sets,
    std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets>& scratch) {
  spirv_exec::BoundResources resources;
  for (uint32_t i = 0; i < spirv_exec::kMaxBoundDescriptorSets; ++i) {
    const BoundSet& bound = sets[i];
    const DescriptorStore* store = bound.store();
    if (store == nullptr) continue;
    if (bound.dynamic_offsets.empty()) {
      resources.sets[i] = &store->contents();
    } else {
      store->Resolve(bound.dynamic_offsets, &scratch[i]);
      resources.sets[i] = &scratch[i];
    }
  }
  return resources;
}

void DrawStatistics::Add(const graphics::DrawCounters& counters) {
  const graphics::SetupCounters& s = counters.setup;
  clipping_invocations += s.primitives_in;
  clipping_primitives += s.primitives_in - s.clipped_away - s.cull_distance_culled - s.non_finite;
  fragment_invocations += counters.fragment_invocations;
}

void DrawStatistics::Add(const DrawStatistics& o) {
  input_vertices += o.input_vertices;
  input_primitives += o.input_primitives;
  vertex_invocations += o.vertex_invocations;
  clipping_invocations += o.clipping_invocations;
  clipping_primitives += o.clipping_primitives;
  fragment_invocations += o.fragment_invocations;
}

void DispatchCommand::Run(ExecutionContext& context, const ComputeBinding& binding,
                          simt::Dim3 base, simt::Dim3 count) {
  if (count.Volume() == 0) return;
  if (binding.ptx != nullptr && (binding.program == nullptr || binding.ptx->mode == ExecutorMode::kPtx)) {
    return RunPtxDispatch(context, binding, base, count);  // a PTX module, or VKSIM_EXECUTOR=ptx
  }
  if (binding.ptx != nullptr) {
    return RunDispatchBothWays(context, binding, base, count, [&] { RunSpirv(context, binding, base, count); });
  }
  RunSpirv(context, binding, base, count);
}

void DispatchCommand::RunSpirv(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                               simt::Dim3 count) {
  spirv_exec::DispatchRequest request;
  request.program = binding.program.get();
  std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets> resolved;
  request.resources = ResolveBoundSets(binding.sets, resolved);
  request.resources.push_constants = binding.push_constants;
  request.resources.addresses = &context.device->allocations();
  request.base_group = base;
  request.group_count = count;
  // VKSIM_CAPTURE (capture.h): chosen dispatches run observed; results are the same.
  const std::unique_ptr<DispatchCapture> capture = StartCapture(*binding.program, binding.pipeline_name, count);
  if (capture) request.observer = capture->observer();
  spirv_exec::DispatchResult result = spirv_exec::RunCompute(request);
  if (capture) capture->Finish(result.fault ? result.fault.Describe() : "");
  AddDispatchStats(result.stats);
  for (ActiveQuery& query : context.active_queries) {
    query.compute_invocations += result.stats.invocations;
  }
  if (result.fault) {
    context.device->Lose("vkCmdDispatch " + Dim(count) + " of " + binding.pipeline_name + ": " +
                         result.fault.Describe());
  }
}

void DispatchCommand::Execute(ExecutionContext& context) const {
  Run(context, binding_, base_, count_);
}

std::string DispatchCommand::Describe() const {
  return "vkCmdDispatch " + Dim(count_) + " workgroups from " + Dim(base_) + ", " +
         binding_.pipeline_name;
}

void DispatchIndirectCommand::Execute(ExecutionContext& context) const {
  auto [bytes, size] = Range(buffer_, offset_, sizeof(VkDispatchIndirectCommand));
  if (size < sizeof(VkDispatchIndirectCommand)) {
    context.device->Lose("vkCmdDispatchIndirect: the indirect buffer has no command at offset " +
                         std::to_string(offset_));
    return;
  }
  VkDispatchIndirectCommand groups;
  std::memcpy(&groups, bytes, sizeof(groups));
  DispatchCommand::Run(context, binding_, {0, 0, 0}, {groups.x, groups.y, groups.z});
}

std::string DispatchIndirectCommand::Describe() const {
  return "vkCmdDispatchIndirect at offset " + std::to_string(offset_) + ", " +
         binding_.pipeline_name;
}

void CopyBufferCommand::Execute(ExecutionContext&) const {
  for (const VkBufferCopy& region : regions_) {
    auto [src, src_size] = Range(src_, region.srcOffset, region.size);
    auto [dst, dst_size] = Range(dst_, region.dstOffset, region.size);
    if (src == nullptr || dst == nullptr) continue;
    std::memmove(dst, src, std::min(src_size, dst_size));
  }
}

std::string CopyBufferCommand::Describe() const {
  VkDeviceSize total = 0;
  for (const VkBufferCopy& r : regions_) total += r.size;
  return "vkCmdCopyBuffer " + std::to_string(regions_.size()) + " regions, " +
         std::to_string(total) + " bytes";
}

void FillBufferCommand::Execute(ExecutionContext&) const {
  VkDeviceSize size = size_ == VK_WHOLE_SIZE && dst_->size() > offset_
                          ? (dst_->size() - offset_) & ~VkDeviceSize{3}
                          : size_;
  auto [dst, n] = Range(dst_, offset_, size);
  for (VkDeviceSize i = 0; i + 4 <= n; i += 4) std::memcpy(dst + i, &data_, 4);
}

std::string FillBufferCommand::Describe() const {
  return "vkCmdFillBuffer offset " + std::to_string(offset_) + " size " +
         (size_ == VK_WHOLE_SIZE ? std::string("whole") : std::to_string(size_)) + " with 0x" +
         [this] {
           char hex[9];
           std::snprintf(hex, sizeof(hex), "%08x", data_);
           return std::string(hex);
         }();
}

void UpdateBufferCommand::Execute(ExecutionContext&) const {
  auto [dst, n] = Range(dst_, offset_, data_.size());
  if (dst != nullptr) std::memcpy(dst, data_.data(), n);
}

std::string UpdateBufferCommand::Describe() const {
  return "vkCmdUpdateBuffer offset " + std::to_string(offset_) + " size " +
         std::to_string(data_.size());
}

void SetEventCommand::Execute(ExecutionContext& context) const {
  context.device->ChangeSyncState([this] { event_->set_ = set_; });
}

std::string SetEventCommand::Describe() const {
  return set_ ? "vkCmdSetEvent" : "vkCmdResetEvent";
}

void WaitEventsCommand::Execute(ExecutionContext& context) const {
  context.device->WaitFor(
      [this] {
        return std::all_of(events_.begin(), events_.end(), [](const Event* e) { return e->set_; });
      },
      UINT64_MAX);
}

std::string WaitEventsCommand::Describe() const {
  return "vkCmdWaitEvents on " + std::to_string(events_.size()) + " events";
}

void WriteTimestampCommand::Execute(ExecutionContext& context) const {
  uint64_t now = TimestampNow();
  context.device->ChangeSyncState([&] { pool_->Write(query_, &now); });
}

std::string WriteTimestampCommand::Describe() const {
  return "vkCmdWriteTimestamp query " + std::to_string(query_);
}

void ResetQueryPoolCommand::Execute(ExecutionContext& context) const {
  context.device->ChangeSyncState([this] { pool_->Reset(first_, count_); });
}

std::string ResetQueryPoolCommand::Describe() const {
  return "vkCmdResetQueryPool queries " + std::to_string(first_) + ".." +
         std::to_string(first_ + count_);
}

void BeginQueryCommand::Execute(ExecutionContext& context) const {
  context.active_queries.push_back({pool_, query_, 0, {}});
}

std::string BeginQueryCommand::Describe() const {
  return "vkCmdBeginQuery query " + std::to_string(query_);
}

void EndQueryCommand::Execute(ExecutionContext& context) const {
  auto& active = context.active_queries;
  auto it = std::find_if(active.begin(), active.end(), [this](const ActiveQuery& q) {
    return q.pool == pool_ && q.query == query_;
  });
  if (it == active.end()) return;
  // One value per statistic bit, lowest bit first; stages vksim does not have count 0.
  std::vector<uint64_t> values;
  const DrawStatistics& g = it->graphics;
  for (uint32_t bit = 0; bit < 32; ++bit) {
    const VkQueryPipelineStatisticFlags flag = 1u << bit;
    if ((pool_->statistics() & flag) == 0) continue;
    switch (flag) {
      case VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT: values.push_back(g.input_vertices); break;
      case VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT: values.push_back(g.input_primitives); break;
      case VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT: values.push_back(g.vertex_invocations); break;
      case VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT: values.push_back(g.clipping_invocations); break;
      case VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT: values.push_back(g.clipping_primitives); break;
      case VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT: values.push_back(g.fragment_invocations); break;
      case VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT: values.push_back(it->compute_invocations); break;
      default: values.push_back(0); break;  // geometry and tessellation stages do not exist
    }
  }
  values.resize(pool_->values_per_query(), 0);
  context.device->ChangeSyncState([&] { pool_->Write(query_, values.data()); });
  active.erase(it);
}

std::string EndQueryCommand::Describe() const {
  return "vkCmdEndQuery query " + std::to_string(query_);
}

void CopyQueryPoolResultsCommand::Execute(ExecutionContext& context) const {
  if (flags_ & VK_QUERY_RESULT_WAIT_BIT) {
    context.device->WaitFor(
        [this] {
          for (uint32_t q = first_; q < first_ + count_; ++q) {
            if (!pool_->available(q)) return false;
          }
          return true;
        },
        UINT64_MAX);
  }
  const VkDeviceSize per_query =
      (pool_->values_per_query() + 1) * ((flags_ & VK_QUERY_RESULT_64_BIT) ? 8 : 4);
  std::vector<std::byte> scratch(per_query);
  std::lock_guard lock(context.device->sync_mutex());
  for (uint32_t i = 0; i < count_; ++i) {
    auto [dst, n] = Range(dst_, offset_ + i * stride_, per_query);
    if (dst == nullptr) return;
    // Through scratch: values of an unavailable query are left untouched unless PARTIAL.
    std::memcpy(scratch.data(), dst, n);
    pool_->WriteResult(first_ + i, flags_, scratch.data());
    std::memcpy(dst, scratch.data(), n);
  }
}

std::string CopyQueryPoolResultsCommand::Describe() const {
  return "vkCmdCopyQueryPoolResults queries " + std::to_string(first_) + ".." +
         std::to_string(first_ + count_);
}

void ExecuteCommandsCommand::Execute(ExecutionContext& context) const {
  for (const CommandBuffer* secondary : secondaries_) secondary->Execute(context);
}

std::string ExecuteCommandsCommand::Describe() const {
  return "vkCmdExecuteCommands " + std::to_string(secondaries_.size()) + " secondary buffers";
}

}  // namespace vksim::icd
