// Command pools, command buffers and every vkCmd* recording command (Vulkan spec, "Command
// Buffers"). Recording resolves Vulkan handles into the objects a command needs and snapshots
// what Vulkan fixes at record time (bound pipeline, bound sets and dynamic offsets, push
// constants, vkCmdUpdateBuffer data); execution happens later on a queue thread. Command
// buffers come from their pool's allocator. Binds themselves record no command: they only
// change the state that the next dispatch captures.
#include "vulkan/command_buffer.h"

#include <cstring>

#include "vulkan/buffer.h"
#include "vulkan/debug.h"
#include "vulkan/descriptor.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/pipeline.h"
#include "vulkan/query.h"
#include "vulkan/sync.h"
#include "vulkan/transfer_commands.h"

namespace vksim::icd {

void CommandBuffer::Begin() { Reset(); }

void CommandBuffer::Reset() {
  commands_.clear();
  compute_ = ComputeBinding{};
  graphics_ = GraphicsBinding{};
  unimplemented_command_.clear();
}

void CommandBuffer::Execute(ExecutionContext& context) const {
  for (const auto& command : commands_) command->Execute(context);
}

std::vector<std::string> CommandBuffer::Describe() const {
  std::vector<std::string> lines;
  for (const auto& command : commands_) lines.push_back(command->Describe());
  return lines;
}

CommandPool::CommandPool(Device* device, const VkAllocationCallbacks* allocator)
    : device_(device), has_allocator_(allocator != nullptr) {
  if (allocator != nullptr) allocator_ = *allocator;
}

CommandPool::~CommandPool() {
  for (CommandBuffer* cb : command_buffers_) DeleteObject(has_allocator_ ? &allocator_ : nullptr, cb);
}

VkResult CommandPool::Allocate(VkCommandBufferLevel level, CommandBuffer** out) {
  auto* cb = NewObject<CommandBuffer>(has_allocator_ ? &allocator_ : nullptr,
                                      VK_SYSTEM_ALLOCATION_SCOPE_OBJECT, device_, this, level);
  if (cb == nullptr) return VK_ERROR_OUT_OF_HOST_MEMORY;
  command_buffers_.insert(cb);
  *out = cb;
  return VK_SUCCESS;
}

void CommandPool::Free(CommandBuffer* command_buffer) {
  if (command_buffers_.erase(command_buffer) != 0) {
    DeleteObject(has_allocator_ ? &allocator_ : nullptr, command_buffer);
  }
}

void CommandPool::Reset() {
  for (CommandBuffer* cb : command_buffers_) cb->Reset();
}

// --- Pools and buffers --------------------------------------------------------------------

VkResult vkCreateCommandPool(VkDevice device, const VkCommandPoolCreateInfo*,
                             const VkAllocationCallbacks* pAllocator, VkCommandPool* pCommandPool) {
  return CreateObject<CommandPool>(pAllocator, pCommandPool, FromHandle<Device>(device), pAllocator);
}

void vkDestroyCommandPool(VkDevice, VkCommandPool commandPool,
                          const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<CommandPool>(commandPool));
}

VkResult vkResetCommandPool(VkDevice, VkCommandPool commandPool, VkCommandPoolResetFlags) {
  FromHandle<CommandPool>(commandPool)->Reset();
  return VK_SUCCESS;
}

void vkTrimCommandPool(VkDevice, VkCommandPool, VkCommandPoolTrimFlags) {
  // Nothing is pooled: freed command buffers return their memory at once.
}

VkResult vkAllocateCommandBuffers(VkDevice device, const VkCommandBufferAllocateInfo* pAllocateInfo,
                                  VkCommandBuffer* pCommandBuffers) {
  auto* pool = FromHandle<CommandPool>(pAllocateInfo->commandPool);
  for (uint32_t i = 0; i < pAllocateInfo->commandBufferCount; ++i) {
    CommandBuffer* cb = nullptr;
    VkResult result = pool->Allocate(pAllocateInfo->level, &cb);
    if (result != VK_SUCCESS) {
      vkFreeCommandBuffers(device, pAllocateInfo->commandPool, i, pCommandBuffers);
      for (uint32_t j = 0; j < pAllocateInfo->commandBufferCount; ++j) pCommandBuffers[j] = VK_NULL_HANDLE;
      return result;
    }
    pCommandBuffers[i] = ToHandle(cb);
  }
  return VK_SUCCESS;
}

void vkFreeCommandBuffers(VkDevice, VkCommandPool commandPool, uint32_t commandBufferCount,
                          const VkCommandBuffer* pCommandBuffers) {
  auto* pool = FromHandle<CommandPool>(commandPool);
  for (uint32_t i = 0; i < commandBufferCount; ++i) {
    if (CommandBuffer* cb = FromHandle<CommandBuffer>(pCommandBuffers[i])) pool->Free(cb);
  }
}

VkResult vkBeginCommandBuffer(VkCommandBuffer commandBuffer, const VkCommandBufferBeginInfo*) {
  FromHandle<CommandBuffer>(commandBuffer)->Begin();
  return VK_SUCCESS;
}

VkResult vkEndCommandBuffer(VkCommandBuffer commandBuffer) {
  const CommandBuffer* cb = FromHandle<CommandBuffer>(commandBuffer);
  if (!cb->unimplemented_command().empty()) {
    Report(cb->device(), MessageKind::kUnsupported,
           "vkEndCommandBuffer: the command buffer recorded " + cb->unimplemented_command() +
               ", which vksim does not implement",
           ObjectOf(VK_OBJECT_TYPE_COMMAND_BUFFER, commandBuffer));
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  return VK_SUCCESS;
}

VkResult vkResetCommandBuffer(VkCommandBuffer commandBuffer, VkCommandBufferResetFlags) {
  FromHandle<CommandBuffer>(commandBuffer)->Reset();
  return VK_SUCCESS;
}

// --- State --------------------------------------------------------------------------------

namespace {

// The descriptor sets bound for `bind_point`, or null for a bind point vksim does not have.
std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets>* BoundSetsOf(CommandBuffer* cb,
                                                                      VkPipelineBindPoint bind_point) {
  if (bind_point == VK_PIPELINE_BIND_POINT_COMPUTE) return &cb->compute().sets;
  if (bind_point == VK_PIPELINE_BIND_POINT_GRAPHICS) return &cb->graphics().sets;
  return nullptr;
}

}  // namespace

void vkCmdBindPipeline(VkCommandBuffer commandBuffer, VkPipelineBindPoint pipelineBindPoint,
                       VkPipeline pipeline) {
  const Pipeline* p = FromHandle<Pipeline>(pipeline);
  if (p == nullptr) {  // e.g. the handle a failed vkCreate*Pipelines left: the binding stays as it was
    Report(FromHandle<CommandBuffer>(commandBuffer)->device(), MessageKind::kInvalidUsage,
           "vkCmdBindPipeline: pipeline is VK_NULL_HANDLE (VUID-vkCmdBindPipeline-pipeline-parameter); ignored");
    return;
  }
  if (pipelineBindPoint == VK_PIPELINE_BIND_POINT_GRAPHICS) {
    GraphicsBinding& graphics = FromHandle<CommandBuffer>(commandBuffer)->graphics();
    graphics.pipeline = p->graphics();
    graphics.pipeline_name = p->name();
    return;
  }
  if (pipelineBindPoint != VK_PIPELINE_BIND_POINT_COMPUTE) return;
  ComputeBinding& compute = FromHandle<CommandBuffer>(commandBuffer)->compute();
  compute.program = p->program();
  compute.ptx = p->ptx();
  compute.pipeline_name = p->name();
}

void vkCmdBindDescriptorSets(VkCommandBuffer commandBuffer, VkPipelineBindPoint pipelineBindPoint,
                             VkPipelineLayout, uint32_t firstSet, uint32_t descriptorSetCount,
                             const VkDescriptorSet* pDescriptorSets, uint32_t dynamicOffsetCount,
                             const uint32_t* pDynamicOffsets) {
  auto* sets = BoundSetsOf(FromHandle<CommandBuffer>(commandBuffer), pipelineBindPoint);
  if (sets == nullptr) return;
  uint32_t next_offset = 0;
  for (uint32_t i = 0; i < descriptorSetCount && firstSet + i < spirv_exec::kMaxBoundDescriptorSets; ++i) {
    BoundSet& bound = (*sets)[firstSet + i];
    bound = BoundSet{};
    bound.set = FromHandle<DescriptorSet>(pDescriptorSets[i]);
    if (bound.set == nullptr) continue;
    uint32_t dynamic = bound.set->store().layout().dynamic_count;
    for (uint32_t d = 0; d < dynamic && next_offset < dynamicOffsetCount; ++d) {
      bound.dynamic_offsets.push_back(pDynamicOffsets[next_offset++]);
    }
  }
}

void vkCmdPushConstants(VkCommandBuffer commandBuffer, VkPipelineLayout, VkShaderStageFlags,
                        uint32_t offset, uint32_t size, const void* pValues) {
  std::vector<std::byte>& push = FromHandle<CommandBuffer>(commandBuffer)->compute().push_constants;
  if (offset + size > spirv_exec::kMaxPushConstantsSize) return;
  if (push.size() < offset + size) push.resize(offset + size);
  std::memcpy(push.data() + offset, pValues, size);
}

namespace {

// The push-descriptor set `set` of `layout` after `update`, as a new snapshot: dispatches
// recorded earlier keep the snapshot they captured.
template <typename Update>
void PushDescriptors(VkCommandBuffer commandBuffer, VkPipelineBindPoint bind_point,
                     VkPipelineLayout layout, uint32_t set, Update&& update) {
  auto* sets = BoundSetsOf(FromHandle<CommandBuffer>(commandBuffer), bind_point);
  if (sets == nullptr || set >= spirv_exec::kMaxBoundDescriptorSets) return;
  const PipelineLayout* pipeline_layout = FromHandle<PipelineLayout>(layout);
  if (set >= pipeline_layout->sets().size() || pipeline_layout->sets()[set] == nullptr) return;
  BoundSet& bound = (*sets)[set];
  const auto& layout_info = pipeline_layout->sets()[set];
  std::shared_ptr<DescriptorStore> store;
  if (bound.pushed != nullptr && &bound.pushed->layout() == layout_info.get()) {
    store = std::make_shared<DescriptorStore>(*bound.pushed);
  } else {
    store = std::make_shared<DescriptorStore>(layout_info);
  }
  update(*store);
  bound = BoundSet{};
  bound.pushed = std::move(store);
}

}  // namespace

void vkCmdPushDescriptorSetKHR(VkCommandBuffer commandBuffer, VkPipelineBindPoint pipelineBindPoint,
                               VkPipelineLayout layout, uint32_t set, uint32_t descriptorWriteCount,
                               const VkWriteDescriptorSet* pDescriptorWrites) {
  PushDescriptors(commandBuffer, pipelineBindPoint, layout, set, [&](DescriptorStore& store) {
    for (uint32_t i = 0; i < descriptorWriteCount; ++i) ApplyWrite(store, pDescriptorWrites[i]);
  });
}

void vkCmdPushDescriptorSetWithTemplateKHR(VkCommandBuffer commandBuffer,
                                           VkDescriptorUpdateTemplate descriptorUpdateTemplate,
                                           VkPipelineLayout layout, uint32_t set,
                                           const void* pData) {
  PushDescriptors(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout, set,
                  [&](DescriptorStore& store) {
                    FromHandle<DescriptorUpdateTemplate>(descriptorUpdateTemplate)->Apply(store, pData);
                  });
}

// --- Work ---------------------------------------------------------------------------------

namespace {

// The binding a dispatch captures: the current state, push constants sized to what the
// program reads.
ComputeBinding Capture(CommandBuffer* cb) {
  ComputeBinding binding = cb->compute();
  if (binding.program != nullptr) {
    size_t bytes = spirv_exec::GetProgramInfo(*binding.program).push_constant_bytes;
    binding.push_constants.resize(std::max(binding.push_constants.size(), bytes));
  }
  return binding;
}

}  // namespace

void vkCmdDispatch(VkCommandBuffer commandBuffer, uint32_t groupCountX, uint32_t groupCountY,
                   uint32_t groupCountZ) {
  vkCmdDispatchBase(commandBuffer, 0, 0, 0, groupCountX, groupCountY, groupCountZ);
}

void vkCmdDispatchBase(VkCommandBuffer commandBuffer, uint32_t baseGroupX, uint32_t baseGroupY,
                       uint32_t baseGroupZ, uint32_t groupCountX, uint32_t groupCountY,
                       uint32_t groupCountZ) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  cb->Record<DispatchCommand>(Capture(cb), simt::Dim3{baseGroupX, baseGroupY, baseGroupZ},
                              simt::Dim3{groupCountX, groupCountY, groupCountZ});
}

void vkCmdSetDeviceMask(VkCommandBuffer, uint32_t) {
  // The only valid mask of a one-device group is 1, which is what every command runs on.
}

void vkCmdDispatchIndirect(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  cb->Record<DispatchIndirectCommand>(Capture(cb), FromHandle<Buffer>(buffer), offset);
}

void vkCmdCopyBuffer(VkCommandBuffer commandBuffer, VkBuffer srcBuffer, VkBuffer dstBuffer,
                     uint32_t regionCount, const VkBufferCopy* pRegions) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<CopyBufferCommand>(FromHandle<Buffer>(srcBuffer), FromHandle<Buffer>(dstBuffer),
                                  std::vector<VkBufferCopy>(pRegions, pRegions + regionCount));
}

void vkCmdCopyBuffer2(VkCommandBuffer commandBuffer, const VkCopyBufferInfo2* pCopyBufferInfo) {
  std::vector<VkBufferCopy> regions;
  for (uint32_t i = 0; i < pCopyBufferInfo->regionCount; ++i) {
    const VkBufferCopy2& r = pCopyBufferInfo->pRegions[i];
    regions.push_back({r.srcOffset, r.dstOffset, r.size});
  }
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<CopyBufferCommand>(FromHandle<Buffer>(pCopyBufferInfo->srcBuffer),
                                  FromHandle<Buffer>(pCopyBufferInfo->dstBuffer), std::move(regions));
}

void vkCmdFillBuffer(VkCommandBuffer commandBuffer, VkBuffer dstBuffer, VkDeviceSize dstOffset,
                     VkDeviceSize size, uint32_t data) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<FillBufferCommand>(FromHandle<Buffer>(dstBuffer), dstOffset, size, data);
}

void vkCmdUpdateBuffer(VkCommandBuffer commandBuffer, VkBuffer dstBuffer, VkDeviceSize dstOffset,
                       VkDeviceSize dataSize, const void* pData) {
  const auto* bytes = static_cast<const std::byte*>(pData);
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<UpdateBufferCommand>(FromHandle<Buffer>(dstBuffer), dstOffset,
                                    std::vector<std::byte>(bytes, bytes + dataSize));
}

// --- Synchronization ----------------------------------------------------------------------

void vkCmdPipelineBarrier(VkCommandBuffer commandBuffer, VkPipelineStageFlags, VkPipelineStageFlags,
                          VkDependencyFlags, uint32_t, const VkMemoryBarrier*, uint32_t,
                          const VkBufferMemoryBarrier*, uint32_t imageMemoryBarrierCount,
                          const VkImageMemoryBarrier* pImageMemoryBarriers) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  ValidateImageBarriers(cb->device(), "vkCmdPipelineBarrier", imageMemoryBarrierCount,
                        pImageMemoryBarriers);
  cb->Record<BarrierCommand>("vkCmdPipelineBarrier");
}

void vkCmdPipelineBarrier2(VkCommandBuffer commandBuffer, const VkDependencyInfo* pDependencyInfo) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  ValidateImageBarriers2(cb->device(), "vkCmdPipelineBarrier2", pDependencyInfo);
  cb->Record<BarrierCommand>("vkCmdPipelineBarrier2");
}

void vkCmdSetEvent(VkCommandBuffer commandBuffer, VkEvent event, VkPipelineStageFlags) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<SetEventCommand>(FromHandle<Event>(event), true);
}

void vkCmdSetEvent2(VkCommandBuffer commandBuffer, VkEvent event, const VkDependencyInfo*) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<SetEventCommand>(FromHandle<Event>(event), true);
}

void vkCmdResetEvent(VkCommandBuffer commandBuffer, VkEvent event, VkPipelineStageFlags) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<SetEventCommand>(FromHandle<Event>(event), false);
}

void vkCmdResetEvent2(VkCommandBuffer commandBuffer, VkEvent event, VkPipelineStageFlags2) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<SetEventCommand>(FromHandle<Event>(event), false);
}

void vkCmdWaitEvents(VkCommandBuffer commandBuffer, uint32_t eventCount, const VkEvent* pEvents,
                     VkPipelineStageFlags, VkPipelineStageFlags, uint32_t, const VkMemoryBarrier*,
                     uint32_t, const VkBufferMemoryBarrier*, uint32_t, const VkImageMemoryBarrier*) {
  std::vector<Event*> events;
  for (uint32_t i = 0; i < eventCount; ++i) events.push_back(FromHandle<Event>(pEvents[i]));
  FromHandle<CommandBuffer>(commandBuffer)->Record<WaitEventsCommand>(std::move(events));
}

void vkCmdWaitEvents2(VkCommandBuffer commandBuffer, uint32_t eventCount, const VkEvent* pEvents,
                      const VkDependencyInfo*) {
  std::vector<Event*> events;
  for (uint32_t i = 0; i < eventCount; ++i) events.push_back(FromHandle<Event>(pEvents[i]));
  FromHandle<CommandBuffer>(commandBuffer)->Record<WaitEventsCommand>(std::move(events));
}

// --- Queries ------------------------------------------------------------------------------

void vkCmdWriteTimestamp(VkCommandBuffer commandBuffer, VkPipelineStageFlagBits,
                         VkQueryPool queryPool, uint32_t query) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<WriteTimestampCommand>(FromHandle<QueryPool>(queryPool), query);
}

void vkCmdWriteTimestamp2(VkCommandBuffer commandBuffer, VkPipelineStageFlags2,
                          VkQueryPool queryPool, uint32_t query) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<WriteTimestampCommand>(FromHandle<QueryPool>(queryPool), query);
}

void vkCmdResetQueryPool(VkCommandBuffer commandBuffer, VkQueryPool queryPool, uint32_t firstQuery,
                         uint32_t queryCount) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<ResetQueryPoolCommand>(FromHandle<QueryPool>(queryPool), firstQuery, queryCount);
}

void vkCmdBeginQuery(VkCommandBuffer commandBuffer, VkQueryPool queryPool, uint32_t query,
                     VkQueryControlFlags) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<BeginQueryCommand>(FromHandle<QueryPool>(queryPool), query);
}

void vkCmdEndQuery(VkCommandBuffer commandBuffer, VkQueryPool queryPool, uint32_t query) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<EndQueryCommand>(FromHandle<QueryPool>(queryPool), query);
}

void vkCmdCopyQueryPoolResults(VkCommandBuffer commandBuffer, VkQueryPool queryPool,
                               uint32_t firstQuery, uint32_t queryCount, VkBuffer dstBuffer,
                               VkDeviceSize dstOffset, VkDeviceSize stride,
                               VkQueryResultFlags flags) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<CopyQueryPoolResultsCommand>(FromHandle<QueryPool>(queryPool), firstQuery,
                                            queryCount, FromHandle<Buffer>(dstBuffer), dstOffset,
                                            stride, flags);
}

void vkCmdExecuteCommands(VkCommandBuffer commandBuffer, uint32_t commandBufferCount,
                          const VkCommandBuffer* pCommandBuffers) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  std::vector<const CommandBuffer*> secondaries;
  for (uint32_t i = 0; i < commandBufferCount; ++i) {
    secondaries.push_back(FromHandle<CommandBuffer>(pCommandBuffers[i]));
    const std::string& missing = secondaries.back()->unimplemented_command();
    if (!missing.empty()) cb->MarkUnimplemented(missing.c_str());
  }
  cb->Record<ExecuteCommandsCommand>(std::move(secondaries));
}

}  // namespace vksim::icd
