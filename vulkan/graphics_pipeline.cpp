// vkCreateGraphicsPipelines (see graphics_pipeline.h): the shader stages built on the seam, each
// fixed-function state structure translated into graphics/'s state, and everything vksim cannot
// render refused by name. Creation fails with VK_ERROR_FEATURE_NOT_PRESENT for a feature vksim
// lacks, VK_ERROR_UNKNOWN for a shader that cannot be built or does not fit its layout, each
// with a "vksim: vkCreateGraphicsPipelines: ..." message on stderr and to the debug messengers.
// Pipeline creation flags behave as for compute pipelines (pipeline.cpp): nothing is cached
// ready-built, so FAIL_ON_PIPELINE_COMPILE_REQUIRED gets VK_PIPELINE_COMPILE_REQUIRED.
#include "vulkan/graphics_pipeline.h"

#include <algorithm>
#include <bit>

#include "graphics/shader_stages.h"
#include "simt/machine_config.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/format_map.h"
#include "vulkan/format_properties.h"
#include "vulkan/pipeline.h"
#include "vulkan/render_pass.h"
#include "vulkan/shader_module.h"

namespace vksim::icd {

bool DynamicStateOf(VkDynamicState state, DynamicState* out) {
  switch (state) {
    case VK_DYNAMIC_STATE_VIEWPORT: *out = DynamicState::kViewport; return true;
    case VK_DYNAMIC_STATE_SCISSOR: *out = DynamicState::kScissor; return true;
    case VK_DYNAMIC_STATE_LINE_WIDTH: *out = DynamicState::kLineWidth; return true;
    case VK_DYNAMIC_STATE_DEPTH_BIAS: *out = DynamicState::kDepthBias; return true;
    case VK_DYNAMIC_STATE_BLEND_CONSTANTS: *out = DynamicState::kBlendConstants; return true;
    case VK_DYNAMIC_STATE_DEPTH_BOUNDS: *out = DynamicState::kDepthBounds; return true;
    case VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK: *out = DynamicState::kStencilCompareMask; return true;
    case VK_DYNAMIC_STATE_STENCIL_WRITE_MASK: *out = DynamicState::kStencilWriteMask; return true;
    case VK_DYNAMIC_STATE_STENCIL_REFERENCE: *out = DynamicState::kStencilReference; return true;
    case VK_DYNAMIC_STATE_CULL_MODE: *out = DynamicState::kCullMode; return true;
    case VK_DYNAMIC_STATE_FRONT_FACE: *out = DynamicState::kFrontFace; return true;
    case VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY: *out = DynamicState::kPrimitiveTopology; return true;
    case VK_DYNAMIC_STATE_VIEWPORT_WITH_COUNT: *out = DynamicState::kViewportWithCount; return true;
    case VK_DYNAMIC_STATE_SCISSOR_WITH_COUNT: *out = DynamicState::kScissorWithCount; return true;
    case VK_DYNAMIC_STATE_VERTEX_INPUT_BINDING_STRIDE:
      *out = DynamicState::kVertexInputBindingStride;
      return true;
    case VK_DYNAMIC_STATE_DEPTH_TEST_ENABLE: *out = DynamicState::kDepthTestEnable; return true;
    case VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE: *out = DynamicState::kDepthWriteEnable; return true;
    case VK_DYNAMIC_STATE_DEPTH_COMPARE_OP: *out = DynamicState::kDepthCompareOp; return true;
    case VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE: *out = DynamicState::kDepthBoundsTestEnable; return true;
    case VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE: *out = DynamicState::kStencilTestEnable; return true;
    case VK_DYNAMIC_STATE_STENCIL_OP: *out = DynamicState::kStencilOp; return true;
    case VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE: *out = DynamicState::kRasterizerDiscardEnable; return true;
    case VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE: *out = DynamicState::kDepthBiasEnable; return true;
    case VK_DYNAMIC_STATE_PRIMITIVE_RESTART_ENABLE: *out = DynamicState::kPrimitiveRestartEnable; return true;
    default: return false;  // a Vulkan enum: extension states are not offered
  }
}

DynamicValues EffectiveValues(const DynamicValues& pipeline, const DynamicValues& recorded,
                              const DynamicStateSet& dynamic) {
  DynamicValues v = pipeline;
  auto is = [&](DynamicState s) { return dynamic.test(static_cast<size_t>(s)); };
  for (uint32_t s = 0; s < static_cast<uint32_t>(DynamicState::kCount); ++s) {
    if (!dynamic.test(s)) continue;
    switch (static_cast<DynamicState>(s)) {
      case DynamicState::kViewport:
        // Without the count being dynamic too, the pipeline's viewportCount applies.
        v.viewports = recorded.viewports;
        if (!is(DynamicState::kViewportWithCount)) v.viewports.resize(pipeline.viewports.size());
        break;
      case DynamicState::kViewportWithCount: v.viewports = recorded.viewports; break;
      case DynamicState::kScissor:
        v.scissors = recorded.scissors;
        if (!is(DynamicState::kScissorWithCount)) v.scissors.resize(pipeline.scissors.size());
        break;
      case DynamicState::kScissorWithCount: v.scissors = recorded.scissors; break;
      case DynamicState::kLineWidth: v.line_width = recorded.line_width; break;
      case DynamicState::kDepthBias:
        v.depth_bias_constant = recorded.depth_bias_constant;
        v.depth_bias_clamp = recorded.depth_bias_clamp;
        v.depth_bias_slope = recorded.depth_bias_slope;
        break;
      case DynamicState::kBlendConstants: v.blend_constants = recorded.blend_constants; break;
      case DynamicState::kDepthBounds:
        v.min_depth_bounds = recorded.min_depth_bounds;
        v.max_depth_bounds = recorded.max_depth_bounds;
        break;
      case DynamicState::kStencilCompareMask:
        v.stencil_front.compare_mask = recorded.stencil_front.compare_mask;
        v.stencil_back.compare_mask = recorded.stencil_back.compare_mask;
        break;
      case DynamicState::kStencilWriteMask:
        v.stencil_front.write_mask = recorded.stencil_front.write_mask;
        v.stencil_back.write_mask = recorded.stencil_back.write_mask;
        break;
      case DynamicState::kStencilReference:
        v.stencil_front.reference = recorded.stencil_front.reference;
        v.stencil_back.reference = recorded.stencil_back.reference;
        break;
      case DynamicState::kCullMode: v.cull_mode = recorded.cull_mode; break;
      case DynamicState::kFrontFace: v.front_face = recorded.front_face; break;
      case DynamicState::kPrimitiveTopology: v.topology = recorded.topology; break;
      case DynamicState::kVertexInputBindingStride: v.binding_strides = recorded.binding_strides; break;
      case DynamicState::kDepthTestEnable: v.depth_test = recorded.depth_test; break;
      case DynamicState::kDepthWriteEnable: v.depth_write = recorded.depth_write; break;
      case DynamicState::kDepthCompareOp: v.depth_compare = recorded.depth_compare; break;
      case DynamicState::kDepthBoundsTestEnable: v.depth_bounds_test = recorded.depth_bounds_test; break;
      case DynamicState::kStencilTestEnable: v.stencil_test = recorded.stencil_test; break;
      case DynamicState::kStencilOp:
        for (auto [to, from] : {std::pair{&v.stencil_front, &recorded.stencil_front},
                                std::pair{&v.stencil_back, &recorded.stencil_back}}) {
          to->fail = from->fail;
          to->pass = from->pass;
          to->depth_fail = from->depth_fail;
          to->compare = from->compare;
        }
        break;
      case DynamicState::kRasterizerDiscardEnable: v.rasterizer_discard = recorded.rasterizer_discard; break;
      case DynamicState::kDepthBiasEnable: v.depth_bias = recorded.depth_bias; break;
      case DynamicState::kPrimitiveRestartEnable: v.primitive_restart = recorded.primitive_restart; break;
      case DynamicState::kCount: break;
    }
  }
  return v;
}

graphics::FragmentShaderInfo FragmentShaderInfoOf(const spirv_exec::Program* fragment) {
  graphics::FragmentShaderInfo info;
  if (fragment == nullptr) {  // fragments go straight to the tests: nothing to wait for
    info.may_discard = false;
    info.has_side_effects = false;
    return info;
  }
  const spirv_exec::FragmentTraits& traits = spirv_exec::GetProgramInfo(*fragment).fragment;
  info.early_fragment_tests = traits.early_fragment_tests;
  info.may_discard = traits.may_discard;
  info.has_side_effects = traits.has_side_effects;
  info.writes_sample_mask = traits.writes_sample_mask;
  info.per_sample = traits.per_sample;
  return info;
}

graphics::Topology TopologyOf(VkPrimitiveTopology topology) {
  switch (topology) {
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: return graphics::Topology::kPointList;
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST: return graphics::Topology::kLineList;
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP: return graphics::Topology::kLineStrip;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP: return graphics::Topology::kTriangleStrip;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN: return graphics::Topology::kTriangleFan;
    default: return graphics::Topology::kTriangleList;  // adjacency and patches are refused
  }
}

graphics::CullMode CullModeOf(VkCullModeFlags cull) {
  switch (cull & VK_CULL_MODE_FRONT_AND_BACK) {
    case VK_CULL_MODE_FRONT_BIT: return graphics::CullMode::kFront;
    case VK_CULL_MODE_BACK_BIT: return graphics::CullMode::kBack;
    case VK_CULL_MODE_FRONT_AND_BACK: return graphics::CullMode::kFrontAndBack;
    default: return graphics::CullMode::kNone;
  }
}

graphics::CompareOp CompareOpOf(VkCompareOp op) {
  // VkCompareOp and graphics::CompareOp list the same operations in the same order.
  return static_cast<graphics::CompareOp>(std::min<uint32_t>(op, VK_COMPARE_OP_ALWAYS));
}

graphics::StencilState StencilStateOf(const DynamicValues& values) {
  auto face = [](const StencilFaceValues& f) {
    graphics::StencilFaceState out;
    // VkStencilOp and graphics::StencilOp list the same operations in the same order.
    auto op = [](VkStencilOp o) {
      return static_cast<graphics::StencilOp>(std::min<uint32_t>(o, VK_STENCIL_OP_DECREMENT_AND_WRAP));
    };
    out.fail_op = op(f.fail);
    out.pass_op = op(f.pass);
    out.depth_fail_op = op(f.depth_fail);
    out.compare_op = CompareOpOf(f.compare);
    out.compare_mask = f.compare_mask;
    out.write_mask = f.write_mask;
    out.reference = f.reference;
    return out;
  };
  graphics::StencilState state;
  state.test_enable = values.stencil_test;
  state.front = face(values.stencil_front);
  state.back = face(values.stencil_back);
  return state;
}

namespace {

const char* TopologyName(VkPrimitiveTopology topology) {
  switch (topology) {
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST_WITH_ADJACENCY: return "line lists with adjacency";
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP_WITH_ADJACENCY: return "line strips with adjacency";
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY: return "triangle lists with adjacency";
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP_WITH_ADJACENCY: return "triangle strips with adjacency";
    case VK_PRIMITIVE_TOPOLOGY_PATCH_LIST: return "patch lists";
    default: return nullptr;  // points, lines and triangles render
  }
}

}  // namespace

std::string UnsupportedDrawState(const DynamicValues& values) {
  if (const char* name = TopologyName(values.topology)) {
    return std::string(name) + " are not rasterized (no geometry or tessellation shaders)";
  }
  if (values.viewports.size() > 1 || values.scissors.size() > 1) {
    return "more than one viewport or scissor (multiViewport is not offered)";
  }
  return {};
}

namespace {

// A pipeline being built; `Refuse` and `Fail` record why it cannot be.
struct Builder {
  Device* device;
  const VkGraphicsPipelineCreateInfo& info;
  GraphicsPipelineState state;
  VkResult result = VK_SUCCESS;
  std::string why;

  void Refuse(const std::string& what) {
    if (result != VK_SUCCESS) return;
    result = VK_ERROR_FEATURE_NOT_PRESENT;
    why = what;
  }
  void Fail(const std::string& what) {
    if (result != VK_SUCCESS) return;
    result = VK_ERROR_UNKNOWN;
    why = what;
  }
  bool Dynamic(DynamicState s) const { return state.dynamic.test(static_cast<size_t>(s)); }

  void ReadDynamicStates() {
    if (info.pDynamicState == nullptr) return;
    for (uint32_t i = 0; i < info.pDynamicState->dynamicStateCount; ++i) {
      DynamicState s;
      if (!DynamicStateOf(info.pDynamicState->pDynamicStates[i], &s)) {
        Refuse("dynamic state " + std::to_string(info.pDynamicState->pDynamicStates[i]) +
               " is not offered (only the core Vulkan 1.3 dynamic states are)");
        return;
      }
      state.dynamic.set(static_cast<size_t>(s));
    }
  }

  std::shared_ptr<const spirv_exec::Program> BuildStage(const VkPipelineShaderStageCreateInfo& stage,
                                                        spirv_exec::ShaderStage kind) {
    const ShaderModule* module = FromHandle<ShaderModule>(stage.module);
    if (module == nullptr) {
      Fail("a shader stage has no shader module");
      return nullptr;
    }
    if (module->is_ptx()) {
      Refuse("PTX shader modules run as compute kernels only");
      return nullptr;
    }
    spirv_exec::ProgramOptions options;
    options.warp_width = simt::DefaultMachineConfig().warp_width;
    options.name = module->name();
    const std::string name = module->name() + ":" + stage.pName;
    spirv_exec::BuildResult built = spirv_exec::BuildProgram(
        module->words(), stage.pName, kind, SpecializationConstants(stage.pSpecializationInfo), options);
    if (built.program == nullptr) {
      Fail("cannot build " + name + ": " + built.error);
      return nullptr;
    }
    const auto* layout = FromHandle<PipelineLayout>(info.layout);
    const spirv_exec::ProgramInfo& program = spirv_exec::GetProgramInfo(*built.program);
    std::string mismatch = layout != nullptr ? CheckResourcesAgainstLayout(program, *layout)
                                             : std::string("no pipeline layout");
    if (mismatch.empty() && layout != nullptr &&
        program.push_constant_bytes > layout->graphics_push_constant_bytes()) {
      mismatch = "the shader reads " + std::to_string(program.push_constant_bytes) +
                 " bytes of push constants; the layout's vertex and fragment ranges cover " +
                 std::to_string(layout->graphics_push_constant_bytes());
    }
    if (!mismatch.empty()) {
      Fail(name + " does not fit its layout: " + mismatch);
      return nullptr;
    }
    state.name += (state.name.empty() ? "" : " + ") + name;
    return built.program;
  }

  void ReadStages() {
    for (uint32_t i = 0; i < info.stageCount; ++i) {
      const VkPipelineShaderStageCreateInfo& stage = info.pStages[i];
      switch (stage.stage) {
        case VK_SHADER_STAGE_VERTEX_BIT:
          state.vertex = BuildStage(stage, spirv_exec::ShaderStage::kVertex);
          break;
        case VK_SHADER_STAGE_FRAGMENT_BIT:
          state.fragment = BuildStage(stage, spirv_exec::ShaderStage::kFragment);
          break;
        default:
          Refuse("shader stage " + std::to_string(stage.stage) +
                 " is not implemented (vksim has vertex and fragment shaders only: no "
                 "tessellation, geometry, task or mesh shaders)");
          return;
      }
    }
    if (result != VK_SUCCESS) return;
    if (state.vertex == nullptr) {
      Fail("the pipeline has no vertex shader");
      return;
    }
    const spirv_exec::ProgramInfo& vertex = spirv_exec::GetProgramInfo(*state.vertex);
    for (const spirv_exec::InterfaceSlot& slot : vertex.outputs) {
      if (slot.builtin == spirv_exec::InterfaceBuiltin::kClipDistance) state.clip_distance_count = slot.bytes / 4;
      if (slot.builtin == spirv_exec::InterfaceBuiltin::kCullDistance) state.cull_distance_count = slot.bytes / 4;
    }
    state.fragment_info = FragmentShaderInfoOf(state.fragment.get());
    if (state.fragment != nullptr) {
      const uint32_t words = graphics::VertexOutputWords(*state.vertex);
      for (const graphics::VaryingSource& varying : graphics::FragmentVaryings(*state.fragment)) {
        if (varying.vertex_word >= words) {
          Fail("the fragment shader reads Location " + std::to_string(varying.vertex_word / 4) +
               " component " + std::to_string(varying.vertex_word % 4) +
               ", which the vertex shader does not write");
          return;
        }
      }
      for (const spirv_exec::InterfaceSlot& slot : spirv_exec::GetProgramInfo(*state.fragment).outputs) {
        if (slot.builtin == spirv_exec::InterfaceBuiltin::kNone && slot.location < 32) {
          state.fragment_output_mask |= 1u << slot.location;
        }
      }
    }
  }

  void ReadVertexInput() {
    const VkPipelineVertexInputStateCreateInfo* vi = info.pVertexInputState;
    if (vi == nullptr) return;
    for (uint32_t i = 0; i < vi->vertexBindingDescriptionCount; ++i) {
      const VkVertexInputBindingDescription& b = vi->pVertexBindingDescriptions[i];
      if (b.binding >= kMaxVertexBindings) {
        Fail("vertex binding " + std::to_string(b.binding) + " is past maxVertexInputBindings");
        return;
      }
      state.bindings.push_back({b.binding, b.stride, b.inputRate == VK_VERTEX_INPUT_RATE_INSTANCE, 1});
      state.values.binding_strides[b.binding] = b.stride;
    }
    for (uint32_t i = 0; i < vi->vertexAttributeDescriptionCount; ++i) {
      const VkVertexInputAttributeDescription& a = vi->pVertexAttributeDescriptions[i];
      const graphics::FormatInfo* format = FormatOf(a.format);
      if (format == nullptr || !VertexInputCapable(*format)) {
        Refuse("vertex attribute " + std::to_string(a.location) + " has format " +
               FormatName(a.format) + ", which vksim cannot read as vertex input (no "
               "VERTEX_BUFFER feature)");
        return;
      }
      state.attributes.push_back({a.location, a.binding, format, a.offset});
    }
  }

  void ReadFixedFunctions() {
    if (const auto* ia = info.pInputAssemblyState) {
      state.values.topology = ia->topology;
      state.values.primitive_restart = ia->primitiveRestartEnable != VK_FALSE;
      // With a dynamic topology, the one a draw sets is checked at the draw.
      if (!Dynamic(DynamicState::kPrimitiveTopology) && TopologyName(ia->topology) != nullptr) {
        Refuse(std::string(TopologyName(ia->topology)) +
               " are not rasterized (no geometry or tessellation shaders)");
      }
    }
    const VkPipelineRasterizationStateCreateInfo* rs = info.pRasterizationState;
    if (rs == nullptr) {
      Fail("the pipeline has no rasterization state");
      return;
    }
    state.values.rasterizer_discard = rs->rasterizerDiscardEnable != VK_FALSE;
    state.depth_clamp = rs->depthClampEnable != VK_FALSE;
    switch (rs->polygonMode) {
      case VK_POLYGON_MODE_FILL: state.polygon_mode = graphics::PolygonMode::kFill; break;
      case VK_POLYGON_MODE_LINE: state.polygon_mode = graphics::PolygonMode::kLine; break;
      case VK_POLYGON_MODE_POINT: state.polygon_mode = graphics::PolygonMode::kPoint; break;
      default:
        Refuse("polygon mode " + std::to_string(rs->polygonMode) +
               " is not implemented (fill, line and point are; VK_NV_fill_rectangle is not offered)");
        break;
    }
    state.values.cull_mode = rs->cullMode;
    state.values.front_face = rs->frontFace;
    state.values.depth_bias = rs->depthBiasEnable != VK_FALSE;
    state.values.depth_bias_constant = rs->depthBiasConstantFactor;
    state.values.depth_bias_clamp = rs->depthBiasClamp;
    state.values.depth_bias_slope = rs->depthBiasSlopeFactor;
    state.values.line_width = rs->lineWidth;
    // Without rasterizer discard (static or dynamic), the rasterization states must be there.
    const bool may_rasterize = !state.values.rasterizer_discard || Dynamic(DynamicState::kRasterizerDiscardEnable);
    if (!may_rasterize) return;

    if (const auto* vp = info.pViewportState) {
      if ((vp->viewportCount > 1 && !Dynamic(DynamicState::kViewportWithCount)) ||
          (vp->scissorCount > 1 && !Dynamic(DynamicState::kScissorWithCount))) {
        Refuse("more than one viewport or scissor (multiViewport is not offered)");
      }
      if (vp->pViewports != nullptr) {
        state.values.viewports.assign(vp->pViewports, vp->pViewports + vp->viewportCount);
      } else {
        state.values.viewports.resize(vp->viewportCount);
      }
      if (vp->pScissors != nullptr) {
        state.values.scissors.assign(vp->pScissors, vp->pScissors + vp->scissorCount);
      } else {
        state.values.scissors.resize(vp->scissorCount);
      }
    }
    if (const auto* ms = info.pMultisampleState) {
      const auto samples = static_cast<uint32_t>(ms->rasterizationSamples);
      if ((samples & kAttachmentSampleCounts) == 0 || std::popcount(samples) != 1) {
        Refuse("rasterizationSamples " + std::to_string(samples) + ": vksim rasterizes 1, 2 or 4 samples");
      }
      graphics::MultisampleState& m = state.multisample;
      m.samples = samples;
      m.sample_mask = ms->pSampleMask != nullptr ? ms->pSampleMask[0] : ~0u;
      m.sample_shading_enable = ms->sampleShadingEnable != VK_FALSE;
      m.min_sample_shading = ms->minSampleShading;
      m.alpha_to_coverage = ms->alphaToCoverageEnable != VK_FALSE;
      m.alpha_to_one = ms->alphaToOneEnable != VK_FALSE;
      if (samples > 1 && state.fragment != nullptr &&
          spirv_exec::GetProgramInfo(*state.fragment).fragment.centroid_inputs) {
        Refuse("Centroid-decorated fragment inputs with more than one sample are not implemented (vksim "
               "interpolates at the pixel centre)");
      }
    }
    if (const auto* ds = info.pDepthStencilState) {
      state.values.depth_test = ds->depthTestEnable != VK_FALSE;
      state.values.depth_write = ds->depthWriteEnable != VK_FALSE;
      state.values.depth_compare = ds->depthCompareOp;
      state.values.depth_bounds_test = ds->depthBoundsTestEnable != VK_FALSE;
      state.values.stencil_test = ds->stencilTestEnable != VK_FALSE;
      state.values.min_depth_bounds = ds->minDepthBounds;
      state.values.max_depth_bounds = ds->maxDepthBounds;
      for (auto [to, from] : {std::pair{&state.values.stencil_front, &ds->front},
                              std::pair{&state.values.stencil_back, &ds->back}}) {
        *to = {from->failOp, from->passOp, from->depthFailOp, from->compareOp,
               from->compareMask, from->writeMask, from->reference};
      }
    }
  }

  // The color attachment formats of the subpass or the dynamic rendering the pipeline is for.
  std::vector<VkFormat> ColorFormats() {
    std::vector<VkFormat> formats;
    if (const RenderPass* pass = FromHandle<RenderPass>(info.renderPass)) {
      if (info.subpass >= pass->subpasses().size()) {
        Fail("subpass " + std::to_string(info.subpass) + " does not exist in the render pass");
        return formats;
      }
      for (uint32_t a : pass->subpasses()[info.subpass].color) {
        formats.push_back(a == VK_ATTACHMENT_UNUSED ? VK_FORMAT_UNDEFINED : pass->attachments()[a].format);
      }
      return formats;
    }
    if (const auto* rendering = FindInChain<VkPipelineRenderingCreateInfo>(
            info.pNext, VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO)) {
      if (rendering->viewMask != 0) Refuse("a view mask: multiview is not implemented");
      formats.assign(rendering->pColorAttachmentFormats,
                     rendering->pColorAttachmentFormats + rendering->colorAttachmentCount);
    }
    return formats;
  }

  static graphics::BlendFactor Factor(VkBlendFactor f) {
    return static_cast<graphics::BlendFactor>(f);  // the same order (graphics/blend.h)
  }

  void ReadColorBlend() {
    const std::vector<VkFormat> formats = ColorFormats();
    state.color_attachment_count = static_cast<uint32_t>(formats.size());
    const bool may_rasterize = !state.values.rasterizer_discard || Dynamic(DynamicState::kRasterizerDiscardEnable);
    const VkPipelineColorBlendStateCreateInfo* cb = info.pColorBlendState;
    state.blend.assign(formats.size(), graphics::AttachmentBlendState{});
    if (cb == nullptr || !may_rasterize) return;
    state.logic_op_enable = cb->logicOpEnable != VK_FALSE;
    // VkLogicOp and graphics::LogicOp list the same operations in the same order.
    state.logic_op = static_cast<graphics::LogicOp>(std::min<uint32_t>(cb->logicOp, VK_LOGIC_OP_SET));
    std::copy(cb->blendConstants, cb->blendConstants + 4, state.values.blend_constants.begin());
    for (uint32_t i = 0; i < cb->attachmentCount && i < formats.size(); ++i) {
      const VkPipelineColorBlendAttachmentState& a = cb->pAttachments[i];
      graphics::AttachmentBlendState& b = state.blend[i];
      b.write_mask = static_cast<uint8_t>(a.colorWriteMask & graphics::kWriteAll);
      const graphics::FormatInfo* format = FormatOf(formats[i]);
      b.blend_enable = a.blendEnable != VK_FALSE && format != nullptr &&
                       format->texel_class(graphics::kAspectColor) == graphics::TexelClass::kFloat;
      if (!b.blend_enable) continue;
      for (VkBlendFactor f : {a.srcColorBlendFactor, a.dstColorBlendFactor, a.srcAlphaBlendFactor,
                              a.dstAlphaBlendFactor}) {
        if (f > VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA) Refuse("blend factor " + std::to_string(f) + " is unknown");
        if (graphics::IsDualSourceFactor(Factor(std::min(f, VK_BLEND_FACTOR_ONE_MINUS_SRC1_ALPHA))) && i > 0) {
          Fail("VUID-VkPipelineColorBlendAttachmentState-srcColorBlendFactor-00608: dual-source blend "
               "factors on color attachment " + std::to_string(i) + " (maxFragmentDualSrcAttachments is 1)");
        }
      }
      for (VkBlendOp op : {a.colorBlendOp, a.alphaBlendOp}) {
        if (op > VK_BLEND_OP_MAX) Refuse("advanced blend operations are not offered");
      }
      if (result != VK_SUCCESS) return;
      b.src_color = Factor(a.srcColorBlendFactor);
      b.dst_color = Factor(a.dstColorBlendFactor);
      b.color_op = static_cast<graphics::BlendOp>(a.colorBlendOp);
      b.src_alpha = Factor(a.srcAlphaBlendFactor);
      b.dst_alpha = Factor(a.dstAlphaBlendFactor);
      b.alpha_op = static_cast<graphics::BlendOp>(a.alphaBlendOp);
    }
  }
};

VkResult CreateGraphicsPipeline(Device* device, const VkGraphicsPipelineCreateInfo& info,
                                const VkAllocationCallbacks* allocator, VkPipeline* out) {
  *out = VK_NULL_HANDLE;
  if (info.flags & VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT) {
    return VK_PIPELINE_COMPILE_REQUIRED;
  }
  Builder builder{device, info, {}};
  if (info.flags & VK_PIPELINE_CREATE_LIBRARY_BIT_KHR) {
    builder.Refuse("graphics pipeline libraries are not offered");
  }
  builder.ReadDynamicStates();
  if (builder.result == VK_SUCCESS) builder.ReadStages();
  if (builder.result == VK_SUCCESS) builder.ReadVertexInput();
  if (builder.result == VK_SUCCESS) builder.ReadFixedFunctions();
  if (builder.result == VK_SUCCESS) builder.ReadColorBlend();
  if (builder.result != VK_SUCCESS) {
    Report(device,
           builder.result == VK_ERROR_FEATURE_NOT_PRESENT ? MessageKind::kUnsupported
                                                          : MessageKind::kPipelineBuild,
           "vkCreateGraphicsPipelines: " + builder.why);
    return builder.result;
  }
  std::string name = builder.state.name;
  return CreateObject<Pipeline>(allocator, out,
                                std::make_shared<const GraphicsPipelineState>(std::move(builder.state)),
                                std::move(name));
}

}  // namespace

VkResult vkCreateGraphicsPipelines(VkDevice device, VkPipelineCache,
                                   uint32_t createInfoCount,
                                   const VkGraphicsPipelineCreateInfo* pCreateInfos,
                                   const VkAllocationCallbacks* pAllocator, VkPipeline* pPipelines) {
  return CreatePipelines(createInfoCount, pCreateInfos, pPipelines,
                         [&](const VkGraphicsPipelineCreateInfo& info, VkPipeline* out) {
                           return CreateGraphicsPipeline(FromHandle<Device>(device), info, pAllocator, out);
                         });
}

}  // namespace vksim::icd
