// Recording of the graphics commands (Vulkan spec, "Render Pass", "Dynamic Rendering", "Drawing
// Commands", "Vertex Input Description", the dynamic-state commands of "Fixed-Function Vertex
// Post-Processing", "Rasterization" and "Fragment Operations", "Clear Commands"). Binds and
// vkCmdSet* only change the command buffer's GraphicsBinding; draws snapshot it
// (draw_commands.h). vkCmdBeginRenderPass and vkCmdBeginRendering resolve their attachments into
// a RenderingInstance when recorded, and the instance becomes current when the command executes.
#include <algorithm>

#include "vulkan/buffer.h"
#include "vulkan/command_buffer.h"
#include "vulkan/debug.h"
#include "vulkan/draw_commands.h"
#include "vulkan/entry_points.h"
#include "vulkan/image.h"
#include "vulkan/pipeline.h"

namespace vksim::icd {

namespace {

GraphicsBinding& Graphics(VkCommandBuffer command_buffer) {
  return FromHandle<CommandBuffer>(command_buffer)->graphics();
}

DynamicValues& Recorded(VkCommandBuffer command_buffer) { return Graphics(command_buffer).recorded; }

// --- Render passes ------------------------------------------------------------------------

void BeginRenderPass(VkCommandBuffer commandBuffer, const VkRenderPassBeginInfo& begin,
                     const char* name) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const RenderPass* pass = FromHandle<RenderPass>(begin.renderPass);
  const Framebuffer* framebuffer = FromHandle<Framebuffer>(begin.framebuffer);
  std::vector<const ImageView*> views = framebuffer->views();
  if (const auto* attachments = FindInChain<VkRenderPassAttachmentBeginInfo>(
          begin.pNext, VK_STRUCTURE_TYPE_RENDER_PASS_ATTACHMENT_BEGIN_INFO)) {
    views.assign(attachments->attachmentCount, nullptr);
    for (uint32_t i = 0; i < attachments->attachmentCount; ++i) {
      views[i] = FromHandle<ImageView>(attachments->pAttachments[i]);
    }
  }
  views.resize(pass->attachments().size(), nullptr);
  auto instance = std::make_shared<RenderingInstance>();
  for (const SubpassDescription& subpass : pass->subpasses()) {
    SubpassTargets targets;
    for (uint32_t a : subpass.color) targets.color.push_back(a == VK_ATTACHMENT_UNUSED ? nullptr : views[a]);
    for (uint32_t a : subpass.resolve) targets.resolve.push_back(a == VK_ATTACHMENT_UNUSED ? nullptr : views[a]);
    if (subpass.depth_stencil != VK_ATTACHMENT_UNUSED) targets.depth_stencil = views[subpass.depth_stencil];
    if (subpass.depth_stencil_resolve != VK_ATTACHMENT_UNUSED) {
      targets.depth_stencil_resolve = views[subpass.depth_stencil_resolve];
      targets.depth_resolve_mode = subpass.depth_resolve_mode;
      targets.stencil_resolve_mode = subpass.stencil_resolve_mode;
    }
    targets.render_area = begin.renderArea;
    targets.layer_count = framebuffer->layers();
    instance->subpasses.push_back(std::move(targets));
  }
  std::vector<AttachmentLoad> loads;
  for (uint32_t i = 0; i < pass->attachments().size(); ++i) {
    const AttachmentDescription& a = pass->attachments()[i];
    AttachmentLoad load{views[i], a.load_op, a.stencil_load_op, {}};
    if (i < begin.clearValueCount && begin.pClearValues != nullptr) load.clear = begin.pClearValues[i];
    loads.push_back(load);
  }
  cb->Record<BeginRenderingCommand>(std::move(instance), std::move(loads),
                                    std::string(name) + " " + std::to_string(pass->subpasses().size()) +
                                        " subpasses, " + std::to_string(views.size()) + " attachments");
}

}  // namespace

void vkCmdBeginRenderPass(VkCommandBuffer commandBuffer, const VkRenderPassBeginInfo* pRenderPassBegin,
                          VkSubpassContents) {
  BeginRenderPass(commandBuffer, *pRenderPassBegin, "vkCmdBeginRenderPass");
}

void vkCmdBeginRenderPass2(VkCommandBuffer commandBuffer, const VkRenderPassBeginInfo* pRenderPassBegin,
                           const VkSubpassBeginInfo*) {
  BeginRenderPass(commandBuffer, *pRenderPassBegin, "vkCmdBeginRenderPass2");
}

void vkCmdNextSubpass(VkCommandBuffer commandBuffer, VkSubpassContents) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<AdvanceRenderingCommand>(true, "vkCmdNextSubpass");
}

void vkCmdNextSubpass2(VkCommandBuffer commandBuffer, const VkSubpassBeginInfo*, const VkSubpassEndInfo*) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<AdvanceRenderingCommand>(true, "vkCmdNextSubpass2");
}

void vkCmdEndRenderPass(VkCommandBuffer commandBuffer) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<AdvanceRenderingCommand>(false, "vkCmdEndRenderPass");
}

void vkCmdEndRenderPass2(VkCommandBuffer commandBuffer, const VkSubpassEndInfo*) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<AdvanceRenderingCommand>(false, "vkCmdEndRenderPass2");
}

void vkCmdBeginRendering(VkCommandBuffer commandBuffer, const VkRenderingInfo* pRenderingInfo) {
  auto* cb = FromHandle<CommandBuffer>(commandBuffer);
  const VkRenderingInfo& info = *pRenderingInfo;
  if (info.viewMask != 0) {
    Report(cb->device(), MessageKind::kUnsupported,
           "vkCmdBeginRendering: a view mask needs multiview, which vksim does not offer; nothing is "
           "rendered in this instance");
  }
  // A resumed instance continues a suspended one: its load operations are not performed.
  const bool resuming = (info.flags & VK_RENDERING_RESUMING_BIT) != 0;
  auto instance = std::make_shared<RenderingInstance>();
  SubpassTargets targets;
  targets.render_area = info.renderArea;
  targets.layer_count = info.layerCount;
  std::vector<AttachmentLoad> loads;
  instance->suspending = (info.flags & VK_RENDERING_SUSPENDING_BIT) != 0;
  auto add = [&](const VkRenderingAttachmentInfo& a, bool stencil) {
    const ImageView* view = FromHandle<ImageView>(a.imageView);
    if (view == nullptr || resuming) return view;
    AttachmentLoad load{view, VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_LOAD_OP_LOAD, a.clearValue};
    (stencil ? load.stencil_load_op : load.load_op) = a.loadOp;
    if (stencil && view->format().has_depth()) load.load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
    loads.push_back(load);
    return view;
  };
  for (uint32_t i = 0; i < info.colorAttachmentCount; ++i) {
    const VkRenderingAttachmentInfo& a = info.pColorAttachments[i];
    targets.color.push_back(add(a, false));
    // Color resolves: the mode is AVERAGE for float formats and SAMPLE_ZERO for integer ones
    // (the only valid choices), which is what graphics::ResolveRegion does.
    targets.resolve.push_back(a.resolveMode != VK_RESOLVE_MODE_NONE ? FromHandle<ImageView>(a.resolveImageView)
                                                                    : nullptr);
  }
  // Depth/stencil resolves: the depth attachment's mode resolves the depth aspect, the stencil
  // attachment's the stencil aspect, into their resolve view (one view when both resolve).
  for (const VkRenderingAttachmentInfo* a : {info.pDepthAttachment, info.pStencilAttachment}) {
    if (a == nullptr || a->imageView == VK_NULL_HANDLE || a->resolveMode == VK_RESOLVE_MODE_NONE) continue;
    if ((a->resolveMode & (a == info.pDepthAttachment ? kDepthResolveModes : kStencilResolveModes)) == 0) {
      Report(cb->device(), MessageKind::kUnsupported,
             "vkCmdBeginRendering: depth/stencil resolve mode " + std::to_string(static_cast<uint32_t>(a->resolveMode)) +
                 " is not one of VkPhysicalDeviceDepthStencilResolveProperties' modes; the aspect is not resolved");
      continue;
    }
    if (const ImageView* resolve = FromHandle<ImageView>(a->resolveImageView)) targets.depth_stencil_resolve = resolve;
    (a == info.pDepthAttachment ? targets.depth_resolve_mode : targets.stencil_resolve_mode) = a->resolveMode;
  }
  if (info.pDepthAttachment != nullptr) targets.depth_stencil = add(*info.pDepthAttachment, false);
  if (info.pStencilAttachment != nullptr) {
    const ImageView* stencil = add(*info.pStencilAttachment, true);
    if (targets.depth_stencil == nullptr) targets.depth_stencil = stencil;
  }
  if (info.viewMask == 0) instance->subpasses.push_back(std::move(targets));
  cb->Record<BeginRenderingCommand>(std::move(instance), std::move(loads),
                                    "vkCmdBeginRendering " + std::to_string(info.colorAttachmentCount) +
                                        " color attachments");
}

void vkCmdEndRendering(VkCommandBuffer commandBuffer) {
  FromHandle<CommandBuffer>(commandBuffer)->Record<AdvanceRenderingCommand>(false, "vkCmdEndRendering");
}

void vkCmdClearAttachments(VkCommandBuffer commandBuffer, uint32_t attachmentCount,
                           const VkClearAttachment* pAttachments, uint32_t rectCount,
                           const VkClearRect* pRects) {
  std::vector<AttachmentClear> clears;
  for (uint32_t i = 0; i < attachmentCount; ++i) {
    const VkClearAttachment& a = pAttachments[i];
    AttachmentClear clear;
    clear.depth_stencil = (a.aspectMask & VK_IMAGE_ASPECT_COLOR_BIT) == 0;
    clear.color_attachment = a.colorAttachment;
    clear.aspects = a.aspectMask & (VK_IMAGE_ASPECT_COLOR_BIT | VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
    clear.value = a.clearValue;
    clears.push_back(clear);
  }
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<ClearAttachmentsCommand>(std::move(clears), std::vector<VkClearRect>(pRects, pRects + rectCount));
}

// --- Vertex input -------------------------------------------------------------------------

void vkCmdBindVertexBuffers(VkCommandBuffer commandBuffer, uint32_t firstBinding, uint32_t bindingCount,
                            const VkBuffer* pBuffers, const VkDeviceSize* pOffsets) {
  vkCmdBindVertexBuffers2(commandBuffer, firstBinding, bindingCount, pBuffers, pOffsets, nullptr, nullptr);
}

void vkCmdBindVertexBuffers2(VkCommandBuffer commandBuffer, uint32_t firstBinding, uint32_t bindingCount,
                             const VkBuffer* pBuffers, const VkDeviceSize* pOffsets,
                             const VkDeviceSize* pSizes, const VkDeviceSize* pStrides) {
  GraphicsBinding& graphics = Graphics(commandBuffer);
  for (uint32_t i = 0; i < bindingCount && firstBinding + i < kMaxVertexBindings; ++i) {
    VertexBufferBinding& b = graphics.vertex_buffers[firstBinding + i];
    b.buffer = FromHandle<Buffer>(pBuffers[i]);
    b.offset = pOffsets[i];
    b.size = pSizes != nullptr ? pSizes[i] : VK_WHOLE_SIZE;
    if (pStrides != nullptr) {
      graphics.recorded.binding_strides[firstBinding + i] = static_cast<uint32_t>(pStrides[i]);
    }
  }
}

void vkCmdBindIndexBuffer(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset,
                          VkIndexType indexType) {
  Graphics(commandBuffer).index = {FromHandle<Buffer>(buffer), offset, indexType};
}

// --- Draws --------------------------------------------------------------------------------

namespace {

DrawState Capture(VkCommandBuffer commandBuffer) {
  CommandBuffer* cb = FromHandle<CommandBuffer>(commandBuffer);
  const GraphicsBinding& graphics = cb->graphics();
  DrawState state;
  state.pipeline = graphics.pipeline;
  state.pipeline_name = graphics.pipeline_name;
  if (graphics.pipeline != nullptr) {
    state.values = EffectiveValues(graphics.pipeline->values, graphics.recorded, graphics.pipeline->dynamic);
  }
  state.vertex_buffers = graphics.vertex_buffers;
  state.index = graphics.index;
  state.sets = graphics.sets;
  state.push_constants = cb->compute().push_constants;  // push constants are not per bind point
  size_t bytes = 0;
  if (graphics.pipeline != nullptr) {
    for (const auto* program : {graphics.pipeline->vertex.get(), graphics.pipeline->fragment.get()}) {
      if (program != nullptr) bytes = std::max<size_t>(bytes, spirv_exec::GetProgramInfo(*program).push_constant_bytes);
    }
  }
  state.push_constants.resize(std::max(state.push_constants.size(), bytes));
  return state;
}

}  // namespace

void vkCmdDraw(VkCommandBuffer commandBuffer, uint32_t vertexCount, uint32_t instanceCount,
               uint32_t firstVertex, uint32_t firstInstance) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer),
                            DrawParameters{false, vertexCount, instanceCount, firstVertex, 0, firstInstance});
}

void vkCmdDrawIndexed(VkCommandBuffer commandBuffer, uint32_t indexCount, uint32_t instanceCount,
                      uint32_t firstIndex, int32_t vertexOffset, uint32_t firstInstance) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer), DrawParameters{true, indexCount, instanceCount, firstIndex,
                                                                   vertexOffset, firstInstance});
}

void vkCmdDrawIndirect(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset,
                       uint32_t drawCount, uint32_t stride) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer), false, FromHandle<Buffer>(buffer), offset, drawCount,
                            stride);
}

void vkCmdDrawIndexedIndirect(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset,
                              uint32_t drawCount, uint32_t stride) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer), true, FromHandle<Buffer>(buffer), offset, drawCount,
                            stride);
}

void vkCmdDrawIndirectCount(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset,
                            VkBuffer countBuffer, VkDeviceSize countBufferOffset, uint32_t maxDrawCount,
                            uint32_t stride) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer), false, FromHandle<Buffer>(buffer), offset, maxDrawCount,
                            stride, FromHandle<Buffer>(countBuffer), countBufferOffset);
}

void vkCmdDrawIndexedIndirectCount(VkCommandBuffer commandBuffer, VkBuffer buffer, VkDeviceSize offset,
                                   VkBuffer countBuffer, VkDeviceSize countBufferOffset,
                                   uint32_t maxDrawCount, uint32_t stride) {
  FromHandle<CommandBuffer>(commandBuffer)
      ->Record<DrawCommand>(Capture(commandBuffer), true, FromHandle<Buffer>(buffer), offset, maxDrawCount,
                            stride, FromHandle<Buffer>(countBuffer), countBufferOffset);
}

// --- Dynamic state ------------------------------------------------------------------------

namespace {

template <typename T>
void Assign(std::vector<T>& to, uint32_t first, uint32_t count, const T* values) {
  if (to.size() < first + count) to.resize(first + count);
  std::copy(values, values + count, to.begin() + first);
}

template <typename F>
void ForFaces(VkCommandBuffer commandBuffer, VkStencilFaceFlags faces, F&& set) {
  DynamicValues& v = Recorded(commandBuffer);
  if (faces & VK_STENCIL_FACE_FRONT_BIT) set(v.stencil_front);
  if (faces & VK_STENCIL_FACE_BACK_BIT) set(v.stencil_back);
}

}  // namespace

void vkCmdSetViewport(VkCommandBuffer commandBuffer, uint32_t firstViewport, uint32_t viewportCount,
                      const VkViewport* pViewports) {
  Assign(Recorded(commandBuffer).viewports, firstViewport, viewportCount, pViewports);
}

void vkCmdSetScissor(VkCommandBuffer commandBuffer, uint32_t firstScissor, uint32_t scissorCount,
                     const VkRect2D* pScissors) {
  Assign(Recorded(commandBuffer).scissors, firstScissor, scissorCount, pScissors);
}

void vkCmdSetViewportWithCount(VkCommandBuffer commandBuffer, uint32_t viewportCount,
                               const VkViewport* pViewports) {
  Recorded(commandBuffer).viewports.assign(pViewports, pViewports + viewportCount);
}

void vkCmdSetScissorWithCount(VkCommandBuffer commandBuffer, uint32_t scissorCount, const VkRect2D* pScissors) {
  Recorded(commandBuffer).scissors.assign(pScissors, pScissors + scissorCount);
}

void vkCmdSetLineWidth(VkCommandBuffer commandBuffer, float lineWidth) {
  Recorded(commandBuffer).line_width = lineWidth;
}

void vkCmdSetDepthBias(VkCommandBuffer commandBuffer, float depthBiasConstantFactor, float depthBiasClamp,
                       float depthBiasSlopeFactor) {
  DynamicValues& v = Recorded(commandBuffer);
  v.depth_bias_constant = depthBiasConstantFactor;
  v.depth_bias_clamp = depthBiasClamp;
  v.depth_bias_slope = depthBiasSlopeFactor;
}

void vkCmdSetBlendConstants(VkCommandBuffer commandBuffer, const float blendConstants[4]) {
  std::copy(blendConstants, blendConstants + 4, Recorded(commandBuffer).blend_constants.begin());
}

void vkCmdSetDepthBounds(VkCommandBuffer commandBuffer, float minDepthBounds, float maxDepthBounds) {
  Recorded(commandBuffer).min_depth_bounds = minDepthBounds;
  Recorded(commandBuffer).max_depth_bounds = maxDepthBounds;
}

void vkCmdSetStencilCompareMask(VkCommandBuffer commandBuffer, VkStencilFaceFlags faceMask, uint32_t compareMask) {
  ForFaces(commandBuffer, faceMask, [&](StencilFaceValues& f) { f.compare_mask = compareMask; });
}

void vkCmdSetStencilWriteMask(VkCommandBuffer commandBuffer, VkStencilFaceFlags faceMask, uint32_t writeMask) {
  ForFaces(commandBuffer, faceMask, [&](StencilFaceValues& f) { f.write_mask = writeMask; });
}

void vkCmdSetStencilReference(VkCommandBuffer commandBuffer, VkStencilFaceFlags faceMask, uint32_t reference) {
  ForFaces(commandBuffer, faceMask, [&](StencilFaceValues& f) { f.reference = reference; });
}

void vkCmdSetStencilOp(VkCommandBuffer commandBuffer, VkStencilFaceFlags faceMask, VkStencilOp failOp,
                       VkStencilOp passOp, VkStencilOp depthFailOp, VkCompareOp compareOp) {
  ForFaces(commandBuffer, faceMask, [&](StencilFaceValues& f) {
    f.fail = failOp;
    f.pass = passOp;
    f.depth_fail = depthFailOp;
    f.compare = compareOp;
  });
}

void vkCmdSetCullMode(VkCommandBuffer commandBuffer, VkCullModeFlags cullMode) {
  Recorded(commandBuffer).cull_mode = cullMode;
}

void vkCmdSetFrontFace(VkCommandBuffer commandBuffer, VkFrontFace frontFace) {
  Recorded(commandBuffer).front_face = frontFace;
}

void vkCmdSetPrimitiveTopology(VkCommandBuffer commandBuffer, VkPrimitiveTopology primitiveTopology) {
  Recorded(commandBuffer).topology = primitiveTopology;
}

void vkCmdSetDepthTestEnable(VkCommandBuffer commandBuffer, VkBool32 depthTestEnable) {
  Recorded(commandBuffer).depth_test = depthTestEnable != VK_FALSE;
}

void vkCmdSetDepthWriteEnable(VkCommandBuffer commandBuffer, VkBool32 depthWriteEnable) {
  Recorded(commandBuffer).depth_write = depthWriteEnable != VK_FALSE;
}

void vkCmdSetDepthCompareOp(VkCommandBuffer commandBuffer, VkCompareOp depthCompareOp) {
  Recorded(commandBuffer).depth_compare = depthCompareOp;
}

void vkCmdSetDepthBoundsTestEnable(VkCommandBuffer commandBuffer, VkBool32 depthBoundsTestEnable) {
  Recorded(commandBuffer).depth_bounds_test = depthBoundsTestEnable != VK_FALSE;
}

void vkCmdSetStencilTestEnable(VkCommandBuffer commandBuffer, VkBool32 stencilTestEnable) {
  Recorded(commandBuffer).stencil_test = stencilTestEnable != VK_FALSE;
}

void vkCmdSetRasterizerDiscardEnable(VkCommandBuffer commandBuffer, VkBool32 rasterizerDiscardEnable) {
  Recorded(commandBuffer).rasterizer_discard = rasterizerDiscardEnable != VK_FALSE;
}

void vkCmdSetDepthBiasEnable(VkCommandBuffer commandBuffer, VkBool32 depthBiasEnable) {
  Recorded(commandBuffer).depth_bias = depthBiasEnable != VK_FALSE;
}

void vkCmdSetPrimitiveRestartEnable(VkCommandBuffer commandBuffer, VkBool32 primitiveRestartEnable) {
  Recorded(commandBuffer).primitive_restart = primitiveRestartEnable != VK_FALSE;
}

}  // namespace vksim::icd
