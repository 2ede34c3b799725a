// Draws and the rendering instances they draw in (Vulkan spec, "Drawing Commands", "Render
// Pass", "Dynamic Rendering", "Clear Commands").
//
// Recording: GraphicsBinding is the graphics state vkCmdBind*/vkCmdSet* build in a command
// buffer; a draw snapshots it (pipeline, effective dynamic values, vertex and index buffers,
// descriptor sets, push constants). Where a draw renders is execution-time state: the rendering
// instance that vkCmdBeginRenderPass/vkCmdBeginRendering began (ExecutionContext::rendering), so
// secondary command buffers that continue a render pass draw into the primary's attachments.
//
// Execution of one draw: the vertex stream (sequential, or the index buffer read at execution
// time with primitive restart), per instance the vertex shader in warps over the distinct
// vertices (graphics/shader_stages.h; attributes fetched through graphics/vertex_input.h),
// primitive assembly, and RasterizeDraw (graphics/draw.h) into the subpass's attachments with
// the fragment shader on the seam. A shader fault loses the device with its report.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "vulkan/commands.h"
#include "vulkan/graphics_pipeline.h"
#include "vulkan/render_pass.h"

namespace vksim::icd {

// VKSIM_GRAPHICS_SKIPS: "on" (the default) lets draws skip work a scene does not need
// (graphics::DrawOptions::skips); "off" turns every such skip off, which must not change a single
// pixel. Read at each submission.
bool GraphicsSkipsFromEnvironment();

struct VertexBufferBinding {
  const Buffer* buffer = nullptr;
  VkDeviceSize offset = 0;
  VkDeviceSize size = VK_WHOLE_SIZE;
};

struct IndexBufferBinding {
  const Buffer* buffer = nullptr;
  VkDeviceSize offset = 0;
  VkIndexType type = VK_INDEX_TYPE_UINT16;
};

// The graphics state of a command buffer while it records.
struct GraphicsBinding {
  std::shared_ptr<const GraphicsPipelineState> pipeline;
  std::string pipeline_name;
  DynamicValues recorded;  // what vkCmdSet* set
  std::array<VertexBufferBinding, kMaxVertexBindings> vertex_buffers{};
  IndexBufferBinding index;
  std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets> sets;
};

// One rendering instance as executing commands see it: the targets of each subpass (the
// current subpass is ExecutionContext::subpass).
struct RenderingInstance {
  std::vector<SubpassTargets> subpasses;
  bool suspending = false;  // VK_RENDERING_SUSPENDING_BIT: resolves wait for the resumed end
};

// What a draw captures when recorded.
struct DrawState {
  std::shared_ptr<const GraphicsPipelineState> pipeline;
  std::string pipeline_name;
  DynamicValues values;  // effective: pipeline values where static, recorded where dynamic
  std::array<VertexBufferBinding, kMaxVertexBindings> vertex_buffers{};
  IndexBufferBinding index;
  std::array<BoundSet, spirv_exec::kMaxBoundDescriptorSets> sets;
  std::vector<std::byte> push_constants;
};

struct DrawParameters {
  bool indexed = false;
  uint32_t count = 0;  // vertices or indices
  uint32_t instance_count = 0;
  uint32_t first = 0;  // first vertex or first index
  int32_t vertex_offset = 0;
  uint32_t first_instance = 0;
};

// vkCmdDraw, vkCmdDrawIndexed, and their indirect forms (parameters read from a buffer when the
// command executes).
class DrawCommand final : public Command {
 public:
  DrawCommand(DrawState state, DrawParameters parameters)
      : state_(std::move(state)), parameters_(parameters) {}
  // vkCmdDraw(Indexed)Indirect; with `count` also vkCmdDraw(Indexed)IndirectCount, whose draw
  // count is read from `count` at `count_offset` when the command executes, at most
  // `draw_count` (maxDrawCount).
  DrawCommand(DrawState state, bool indexed, const Buffer* indirect, VkDeviceSize offset,
              uint32_t draw_count, uint32_t stride, const Buffer* count = nullptr,
              VkDeviceSize count_offset = 0)
      : state_(std::move(state)), indirect_(indirect), offset_(offset), draw_count_(draw_count),
        stride_(stride), count_(count), count_offset_(count_offset) {
    parameters_.indexed = indexed;
  }
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  void Run(ExecutionContext& context, const DrawParameters& parameters) const;
  DrawState state_;
  DrawParameters parameters_;
  const Buffer* indirect_ = nullptr;
  VkDeviceSize offset_ = 0;
  uint32_t draw_count_ = 0, stride_ = 0;
  const Buffer* count_ = nullptr;  // the count buffer of an IndirectCount draw
  VkDeviceSize count_offset_ = 0;
  const char* IndirectName() const;
};

// The start of a rendering instance: load operations, then its subpasses' targets become the
// context's.
class BeginRenderingCommand final : public Command {
 public:
  BeginRenderingCommand(std::shared_ptr<const RenderingInstance> instance,
                        std::vector<AttachmentLoad> loads, std::string what)
      : instance_(std::move(instance)), loads_(std::move(loads)), what_(std::move(what)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override { return what_; }

 private:
  std::shared_ptr<const RenderingInstance> instance_;
  std::vector<AttachmentLoad> loads_;
  std::string what_;
};

// vkCmdNextSubpass (next = true) and vkCmdEndRenderPass / vkCmdEndRendering.
class AdvanceRenderingCommand final : public Command {
 public:
  AdvanceRenderingCommand(bool next, const char* what) : next_(next), what_(what) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override { return what_; }

 private:
  bool next_;
  const char* what_;
};

// vkCmdClearAttachments: clears inside the current subpass's attachments.
struct AttachmentClear {
  bool depth_stencil = false;  // else color attachment `color_attachment`
  uint32_t color_attachment = 0;
  uint32_t aspects = 0;        // graphics::kAspect* bits
  VkClearValue value{};
};

class ClearAttachmentsCommand final : public Command {
 public:
  ClearAttachmentsCommand(std::vector<AttachmentClear> clears, std::vector<VkClearRect> rects)
      : clears_(std::move(clears)), rects_(std::move(rects)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  std::vector<AttachmentClear> clears_;
  std::vector<VkClearRect> rects_;
};

}  // namespace vksim::icd
