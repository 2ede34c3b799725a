// Execution and description of draws, rendering-instance boundaries and attachment clears (see
// draw_commands.h). Out-of-range reads never touch memory outside the application's buffers:
// indices past the bound index buffer read 0, vertex attributes past their binding read
// (0, 0, 0, 1) (graphics/vertex_input.h), indirect commands past their buffer lose the device
// as vkCmdDispatchIndirect does.
#include "vulkan/draw_commands.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>

#include "graphics/shader_stages.h"
#include "simt/machine_config.h"
#include "vulkan/buffer.h"
#include "vulkan/capture.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/image.h"
#include "vulkan/query.h"

namespace vksim::icd {

namespace {

// A pipeline without a fragment shader: fragments go on to the depth test; color attachments
// are not written (their write masks are cleared).
class NoFragmentShader final : public graphics::FragmentStage {
 public:
  bool Shade(graphics::FragmentBatch&) override { return true; }
  bool WritesDepth() const override { return false; }
};

uint32_t IndexBytes(VkIndexType type) {
  switch (type) {
    case VK_INDEX_TYPE_UINT32: return 4;
    case VK_INDEX_TYPE_UINT8_EXT: return 1;
    default: return 2;
  }
}

uint32_t RestartValue(VkIndexType type) {
  switch (type) {
    case VK_INDEX_TYPE_UINT32: return 0xFFFFFFFFu;
    case VK_INDEX_TYPE_UINT8_EXT: return 0xFFu;
    default: return 0xFFFFu;
  }
}

// The draw's indices, read from the index buffer; those past its end read 0.
std::vector<uint32_t> ReadIndices(const IndexBufferBinding& index, uint32_t first, uint32_t count) {
  std::vector<uint32_t> indices(count, 0);
  if (index.buffer == nullptr || index.buffer->data() == nullptr) return indices;
  const uint32_t bytes = IndexBytes(index.type);
  const VkDeviceSize size = index.buffer->size();
  for (uint32_t i = 0; i < count; ++i) {
    const VkDeviceSize at = index.offset + (VkDeviceSize{first} + i) * bytes;
    if (at + bytes > size) break;
    uint32_t value = 0;
    std::memcpy(&value, index.buffer->data() + at, bytes);  // little-endian host
    indices[i] = value;
  }
  return indices;
}

graphics::PixelRect RectOf(const VkRect2D& r) {
  const int64_t x1 = int64_t{r.offset.x} + r.extent.width, y1 = int64_t{r.offset.y} + r.extent.height;
  return {r.offset.x, r.offset.y, static_cast<int32_t>(std::min<int64_t>(x1, INT32_MAX)),
          static_cast<int32_t>(std::min<int64_t>(y1, INT32_MAX))};
}

std::string Count(uint32_t n, const char* what) { return std::to_string(n) + " " + what; }

}  // namespace

bool GraphicsSkipsFromEnvironment() {
  const char* value = std::getenv("VKSIM_GRAPHICS_SKIPS");
  if (value == nullptr || *value == '\0' || std::strcmp(value, "on") == 0) return true;
  if (std::strcmp(value, "off") == 0) return false;
  static std::once_flag warned;
  std::call_once(warned, [value] {
    std::fprintf(stderr, "vksim: ignoring VKSIM_GRAPHICS_SKIPS=%s (use on or off)\n", value);
  });
  return true;
}

const char* DrawCommand::IndirectName() const {
  if (count_ != nullptr) return parameters_.indexed ? "vkCmdDrawIndexedIndirectCount" : "vkCmdDrawIndirectCount";
  return parameters_.indexed ? "vkCmdDrawIndexedIndirect" : "vkCmdDrawIndirect";
}

void DrawCommand::Execute(ExecutionContext& context) const {
  if (indirect_ == nullptr) return Run(context, parameters_);
  const bool indexed = parameters_.indexed;
  const VkDeviceSize bytes = indexed ? sizeof(VkDrawIndexedIndirectCommand) : sizeof(VkDrawIndirectCommand);
  uint32_t draw_count = draw_count_;
  if (count_ != nullptr) {
    // The count is read when the draw executes (spec: "the actual number of executed draw calls
    // is the minimum of the count specified in countBuffer and maxDrawCount").
    if (count_->data() == nullptr || count_offset_ > count_->size() || count_->size() - count_offset_ < 4) {
      context.device->Lose(std::string(IndirectName()) + ": the count buffer has no draw count at offset " +
                           std::to_string(count_offset_));
      return;
    }
    uint32_t count = 0;
    std::memcpy(&count, count_->data() + count_offset_, sizeof(count));
    draw_count = std::min(count, draw_count_);
  }
  for (uint32_t i = 0; i < draw_count && !context.device->lost(); ++i) {
    const VkDeviceSize at = offset_ + VkDeviceSize{i} * stride_;
    if (indirect_->data() == nullptr || at + bytes > indirect_->size()) {
      context.device->Lose(std::string(IndirectName()) + ": the indirect buffer has no command " +
                           std::to_string(i) + " at offset " + std::to_string(at));
      return;
    }
    DrawParameters p;
    p.indexed = indexed;
    if (indexed) {
      VkDrawIndexedIndirectCommand c;
      std::memcpy(&c, indirect_->data() + at, sizeof(c));
      p = {true, c.indexCount, c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance};
    } else {
      VkDrawIndirectCommand c;
      std::memcpy(&c, indirect_->data() + at, sizeof(c));
      p = {false, c.vertexCount, c.instanceCount, c.firstVertex, 0, c.firstInstance};
    }
    Run(context, p);
  }
}

void DrawCommand::Run(ExecutionContext& context, const DrawParameters& p) const {
  Device* device = context.device;
  const char* command = p.indexed ? "vkCmdDrawIndexed" : "vkCmdDraw";
  if (device->lost() || p.count == 0 || p.instance_count == 0) return;
  if (context.rendering == nullptr || state_.pipeline == nullptr) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-vkCmdDraw-renderpass: a draw needs a render pass instance "
                                  "and a bound graphics pipeline; the draw is skipped");
    return;
  }
  const GraphicsPipelineState& pipeline = *state_.pipeline;
  const DynamicValues& values = state_.values;
  if (std::string why = UnsupportedDrawState(values); !why.empty()) {
    Report(device, MessageKind::kUnsupported, std::string(command) + ": " + why + "; the draw is skipped");
    return;
  }
  if (!values.rasterizer_discard && (values.viewports.empty() || values.scissors.empty())) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-vkCmdDraw-viewportCount-03417: no viewport or scissor is set; "
                                  "the draw is skipped");
    return;
  }
  const SubpassTargets& targets = context.rendering->subpasses[context.subpass];
  for (const ImageView* view : targets.color) {
    if (view == nullptr || view->image().samples() == pipeline.multisample.samples) continue;
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-vkCmdDraw-multisampledRenderToSingleSampled-07284: a color "
                                  "attachment has " + std::to_string(view->image().samples()) +
               " samples, the pipeline rasterizes " + std::to_string(pipeline.multisample.samples) +
               "; the draw is skipped");
    return;
  }
  if (targets.depth_stencil != nullptr && targets.depth_stencil->image().samples() != pipeline.multisample.samples) {
    Report(device, MessageKind::kInvalidUsage,
           std::string(command) + ": VUID-vkCmdDraw-multisampledRenderToSingleSampled-07285: the depth/stencil "
                                  "attachment's sample count is not the pipeline's rasterizationSamples; the draw "
                                  "is skipped");
    return;
  }

  std::array<spirv_exec::DescriptorSetContents, spirv_exec::kMaxBoundDescriptorSets> scratch;
  spirv_exec::BoundResources resources = ResolveBoundSets(state_.sets, scratch);
  resources.push_constants = state_.push_constants;
  resources.addresses = &device->allocations();

  graphics::VertexStream stream =
      p.indexed ? graphics::IndexedStream(ReadIndices(state_.index, p.first, p.count), p.vertex_offset,
                                          values.primitive_restart, RestartValue(state_.index.type))
                : graphics::SequentialStream(p.first, p.count);

  std::array<graphics::VertexBinding, kMaxVertexBindings> bindings{};
  for (const VertexBindingDescription& d : pipeline.bindings) {
    const VertexBufferBinding& bound = state_.vertex_buffers[d.binding];
    graphics::VertexBinding& b = bindings[d.binding];
    if (bound.buffer != nullptr && bound.buffer->data() != nullptr && bound.offset < bound.buffer->size()) {
      b.data = bound.buffer->data() + bound.offset;
      b.size = std::min(bound.size, bound.buffer->size() - bound.offset);
    }
    b.stride = values.binding_strides[d.binding];
    b.per_instance = d.per_instance;
    b.divisor = d.divisor;
  }
  std::array<const graphics::VertexAttribute*, 32> by_location{};
  for (const graphics::VertexAttribute& a : pipeline.attributes) {
    if (a.location < by_location.size()) by_location[a.location] = &a;
  }

  graphics::DrawTargets draw_targets;
  for (uint32_t t = 0; t < pipeline.color_attachment_count; ++t) {
    const ImageView* view = t < targets.color.size() ? targets.color[t] : nullptr;
    graphics::ColorTarget target;
    target.blend = t < pipeline.blend.size() ? pipeline.blend[t] : graphics::AttachmentBlendState{};
    if (view != nullptr) {
      target.view = AttachmentView(*view);
    } else {
      target.view.format = &graphics::LookUpFormat(graphics::FormatId::kR8G8B8A8_UNORM);
    }
    // Attachments the fragment shader does not write keep their contents.
    if (view == nullptr || ((pipeline.fragment_output_mask >> t) & 1) == 0) target.blend.write_mask = 0;
    draw_targets.color.push_back(target);
  }
  if (targets.depth_stencil != nullptr && targets.depth_stencil->format().has_depth()) {
    graphics::DepthTarget depth;
    depth.view = AttachmentView(*targets.depth_stencil);
    depth.state.test_enable = values.depth_test;
    depth.state.write_enable = values.depth_write;
    depth.state.compare_op = CompareOpOf(values.depth_compare);
    depth.state.clamp_enable = pipeline.depth_clamp;
    depth.state.bounds_test_enable = values.depth_bounds_test;
    depth.state.bounds_min = values.min_depth_bounds;
    depth.state.bounds_max = values.max_depth_bounds;
    draw_targets.depth = depth;
  }
  if (targets.depth_stencil != nullptr && targets.depth_stencil->format().has_stencil()) {
    graphics::StencilTarget stencil;
    stencil.view = AttachmentView(*targets.depth_stencil);
    stencil.state = StencilStateOf(values);
    draw_targets.stencil = stencil;
  }
  draw_targets.blend_constants = values.blend_constants;
  draw_targets.logic_op_enable = pipeline.logic_op_enable;
  draw_targets.logic_op = pipeline.logic_op;

  graphics::DrawInput input;
  if (!values.viewports.empty()) {
    const VkViewport& v = values.viewports[0];
    input.raster.viewport = {v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth};
    if (draw_targets.depth) {
      draw_targets.depth->state.range_min = std::min(v.minDepth, v.maxDepth);
      draw_targets.depth->state.range_max = std::max(v.minDepth, v.maxDepth);
    }
  }
  if (!values.scissors.empty()) input.raster.scissor = RectOf(values.scissors[0]);
  // The render area, kept inside every attachment whatever the application asked (graphics/
  // writes only inside it).
  input.raster.render_area = RectOf(targets.render_area);
  for (const graphics::ColorTarget& t : draw_targets.color) {
    if (t.view.data == nullptr) continue;
    input.raster.render_area = graphics::Intersect(
        input.raster.render_area, {0, 0, static_cast<int32_t>(t.view.width), static_cast<int32_t>(t.view.height)});
  }
  if (draw_targets.depth) {
    const graphics::SubresourceView& d = draw_targets.depth->view;
    input.raster.render_area = graphics::Intersect(
        input.raster.render_area, {0, 0, static_cast<int32_t>(d.width), static_cast<int32_t>(d.height)});
  }
  input.raster.cull = CullModeOf(values.cull_mode);
  input.raster.front_face = values.front_face == VK_FRONT_FACE_CLOCKWISE ? graphics::FrontFace::kClockwise
                                                                         : graphics::FrontFace::kCounterClockwise;
  input.raster.depth_clip = !pipeline.depth_clamp;
  input.raster.polygon_mode = pipeline.polygon_mode;
  input.raster.line_width = values.line_width;
  input.raster.clip_distance_count = pipeline.clip_distance_count;
  input.raster.cull_distance_count = pipeline.cull_distance_count;
  const std::vector<graphics::VaryingSource> varyings =
      pipeline.fragment != nullptr ? graphics::FragmentVaryings(*pipeline.fragment)
                                   : std::vector<graphics::VaryingSource>{};
  input.varyings = varyings;
  input.fragment_shader = pipeline.fragment_info;
  input.multisample = pipeline.multisample;
  input.depth_bias = {values.depth_bias, values.depth_bias_constant, values.depth_bias_clamp,
                      values.depth_bias_slope};

  // VKSIM_CAPTURE (capture.h): a chosen draw runs its shader stages observed; the image is the same.
  const std::unique_ptr<DrawCapture> capture =
      StartDrawCapture(*pipeline.vertex, pipeline.fragment.get(), state_.pipeline_name);
  const auto lose = [&](const std::string& why) {
    if (capture) capture->Finish(why);
    device->Lose(std::string(command) + " of " + state_.pipeline_name + ": " + why);
  };
  std::optional<graphics::SeamFragmentStage> seam;
  NoFragmentShader no_shader;
  if (pipeline.fragment != nullptr) {
    seam.emplace(*pipeline.fragment, resources, nullptr, capture ? capture->fragment_observer() : nullptr);
  }
  graphics::FragmentStage& stage = seam ? static_cast<graphics::FragmentStage&>(*seam) : no_shader;
  graphics::DrawOptions options;
  options.max_threads = simt::DefaultMachineConfig().worker_threads;
  options.skips = context.graphics_skips;

  DrawStatistics statistics;
  std::vector<graphics::Primitive> primitives;
  graphics::ShadedVertices shaded;
  for (uint32_t instance = 0; instance < p.instance_count; ++instance) {
    graphics::VertexStageLaunch launch;
    launch.program = pipeline.vertex.get();
    launch.resources = resources;
    launch.vertex_index = stream.vertex_index;
    launch.instance_index = p.first_instance + instance;
    launch.observer = capture ? capture->vertex_observer() : nullptr;
    launch.fetch = [&](uint32_t v, const spirv_exec::InterfaceSlot& slot, std::byte* out) {
      std::array<uint32_t, 4> words{0, 0, 0, 0x3f800000u};  // (0, 0, 0, 1.0f)
      const graphics::VertexAttribute* a = slot.location < by_location.size() ? by_location[slot.location] : nullptr;
      if (a != nullptr && a->binding < bindings.size()) {
        const graphics::VertexBinding& b = bindings[a->binding];
        words = graphics::FetchAttribute(
            *a, b, graphics::AttributeElement(b, stream.vertex_index[v], instance, p.first_instance));
      }
      const uint32_t component = std::min(slot.component, 3u);
      std::memcpy(out, words.data() + component, std::min<size_t>(slot.bytes, (4 - component) * 4));
    };
    const spirv_exec::DispatchResult result = graphics::RunVertexStage(launch, shaded);
    statistics.vertex_invocations += stream.vertex_index.size();
    if (result.fault) {
      lose("vertex shader: " + result.fault.Describe());
      return;
    }
    primitives.clear();
    graphics::AssemblePrimitives(TopologyOf(values.topology), pipeline.provoking, stream.slots, primitives);
    statistics.input_vertices += stream.slots.size();
    statistics.input_primitives += primitives.size();
    if (values.rasterizer_discard) continue;
    input.vertices = shaded.clip;
    input.vertex_words = shaded.words;
    input.words_per_vertex = shaded.words_per_vertex;
    input.primitives = primitives;
    graphics::DrawCounters counters;
    const bool ok = graphics::RasterizeDraw(input, draw_targets, stage, options, counters);
    statistics.Add(counters);
    if (!ok) {
      lose("fragment shader: " + (seam ? seam->FaultReport() : std::string()));
      return;
    }
  }
  if (capture) capture->Finish("");
  for (ActiveQuery& query : context.active_queries) query.graphics.Add(statistics);
}

std::string DrawCommand::Describe() const {
  std::string what;
  if (indirect_ != nullptr) {
    what = std::string(IndirectName()) + (count_ != nullptr ? " at most " : " ") + Count(draw_count_, "draws") +
           " at offset " + std::to_string(offset_);
    if (count_ != nullptr) what += ", the count at offset " + std::to_string(count_offset_);
  } else {
    what = std::string(parameters_.indexed ? "vkCmdDrawIndexed " : "vkCmdDraw ") +
           Count(parameters_.count, parameters_.indexed ? "indices" : "vertices") + " x " +
           Count(parameters_.instance_count, "instances");
  }
  return what + ", " + state_.pipeline_name;
}

void BeginRenderingCommand::Execute(ExecutionContext& context) const {
  if (!instance_->subpasses.empty()) {
    ApplyLoadOps(loads_, instance_->subpasses[0].render_area, instance_->subpasses[0].layer_count);
  }
  context.rendering = instance_;
  context.subpass = 0;
}

void AdvanceRenderingCommand::Execute(ExecutionContext& context) const {
  if (context.rendering == nullptr) return;
  // The subpass ends: its multisampled color attachments resolve (a suspended dynamic rendering
  // instance resolves when it ends for good: vkCmdBeginRendering records no resolve then).
  if (context.subpass < context.rendering->subpasses.size() && !context.rendering->suspending) {
    ResolveAttachments(context.rendering->subpasses[context.subpass]);
  }
  if (next_ && context.subpass + 1 < context.rendering->subpasses.size()) {
    ++context.subpass;
  } else if (!next_) {
    context.rendering.reset();
    context.subpass = 0;
  }
}

void ClearAttachmentsCommand::Execute(ExecutionContext& context) const {
  if (context.rendering == nullptr) return;
  const SubpassTargets& targets = context.rendering->subpasses[context.subpass];
  for (const AttachmentClear& clear : clears_) {
    const ImageView* view = clear.depth_stencil
                                ? targets.depth_stencil
                                : (clear.color_attachment < targets.color.size() ? targets.color[clear.color_attachment]
                                                                                 : nullptr);
    if (view == nullptr) continue;
    for (const VkClearRect& rect : rects_) {
      ClearViewRect(*view, clear.aspects, clear.value, rect.rect, rect.baseArrayLayer, rect.layerCount);
    }
  }
}

std::string ClearAttachmentsCommand::Describe() const {
  return "vkCmdClearAttachments " + Count(static_cast<uint32_t>(clears_.size()), "attachments") + ", " +
         Count(static_cast<uint32_t>(rects_.size()), "rectangles");
}

}  // namespace vksim::icd
