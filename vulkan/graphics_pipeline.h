// Graphics pipelines (Vulkan spec, "Graphics Pipelines", "Fixed-Function Vertex Processing",
// "Rasterization", "Fragment Operations", "The Framebuffer"): every fixed-function state
// structure of VkGraphicsPipelineCreateInfo translated once into plain data, and the vertex and
// fragment programs built through the stage-runner seam's BuildProgram.
//
// State that Vulkan lets a pipeline leave dynamic lives in one struct, DynamicValues, both in the
// pipeline (its static values) and in the command buffer (what vkCmdSet* recorded); a draw takes
// each value from the command buffer where the pipeline names it dynamic, else from the pipeline
// (DynamicState, EffectiveValues).
//
// Fixed-function state the graphics/ layer renders is passed on: stencil (front and back),
// depth bounds, depth bias and its clamp, depth clamp, points, lines of any width in
// lines.h's range, polygon modes fill/line/point, 1, 2 or 4 samples with the sample mask, sample
// shading, alpha to coverage and alpha to one, logic ops. What it cannot render is refused when
// the pipeline is created, with VK_ERROR_FEATURE_NOT_PRESENT and a message naming the feature:
// topologies with adjacency and patch lists, tessellation and geometry stages, more than one
// viewport, dual-source blending, Centroid-decorated fragment inputs at more than one sample. A
// topology only dynamic state chooses is checked at the draw (skipped, with the message).
#pragma once

#include <array>
#include <bitset>
#include <memory>
#include <string>
#include <vector>

#include "graphics/blend.h"
#include "graphics/depth.h"
#include "graphics/draw.h"
#include "graphics/primitive_assembly.h"
#include "graphics/rasterizer.h"
#include "graphics/vertex_input.h"
#include "graphics/viewport.h"
#include "spirv_exec/program.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Device;

// The core Vulkan 1.3 dynamic states vksim records (VkDynamicState, by meaning).
enum class DynamicState : uint8_t {
  kViewport,
  kScissor,
  kLineWidth,
  kDepthBias,
  kBlendConstants,
  kDepthBounds,
  kStencilCompareMask,
  kStencilWriteMask,
  kStencilReference,
  kCullMode,
  kFrontFace,
  kPrimitiveTopology,
  kViewportWithCount,
  kScissorWithCount,
  kVertexInputBindingStride,
  kDepthTestEnable,
  kDepthWriteEnable,
  kDepthCompareOp,
  kDepthBoundsTestEnable,
  kStencilTestEnable,
  kStencilOp,
  kRasterizerDiscardEnable,
  kDepthBiasEnable,
  kPrimitiveRestartEnable,
  kCount,
};
using DynamicStateSet = std::bitset<static_cast<size_t>(DynamicState::kCount)>;

// The dynamic state of VkDynamicState `state`, or false when vksim does not know it.
bool DynamicStateOf(VkDynamicState state, DynamicState* out);

inline constexpr uint32_t kMaxVertexBindings = 32;

struct StencilFaceValues {
  VkStencilOp fail = VK_STENCIL_OP_KEEP, pass = VK_STENCIL_OP_KEEP, depth_fail = VK_STENCIL_OP_KEEP;
  VkCompareOp compare = VK_COMPARE_OP_ALWAYS;
  uint32_t compare_mask = 0, write_mask = 0, reference = 0;
};

// Every value a pipeline may take from dynamic state.
struct DynamicValues {
  std::vector<VkViewport> viewports;
  std::vector<VkRect2D> scissors;
  float line_width = 1;
  float depth_bias_constant = 0, depth_bias_clamp = 0, depth_bias_slope = 0;
  std::array<float, 4> blend_constants{};
  float min_depth_bounds = 0, max_depth_bounds = 1;
  StencilFaceValues stencil_front, stencil_back;
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  std::array<uint32_t, kMaxVertexBindings> binding_strides{};
  bool depth_test = false, depth_write = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_NEVER;
  bool depth_bounds_test = false, stencil_test = false, rasterizer_discard = false;
  bool depth_bias = false, primitive_restart = false;
};

// Values of `pipeline` for its static states and of `recorded` for its dynamic ones.
DynamicValues EffectiveValues(const DynamicValues& pipeline, const DynamicValues& recorded,
                              const DynamicStateSet& dynamic);

struct VertexBindingDescription {
  uint32_t binding = 0;
  uint32_t stride = 0;
  bool per_instance = false;
  uint32_t divisor = 1;
};

struct GraphicsPipelineState {
  std::shared_ptr<const spirv_exec::Program> vertex;
  std::shared_ptr<const spirv_exec::Program> fragment;  // null: no fragment shader
  std::string name;                                     // "module 0x...:main + module 0x...:main"
  std::vector<VertexBindingDescription> bindings;
  std::vector<graphics::VertexAttribute> attributes;    // `binding` is the Vulkan binding number
  graphics::ProvokingVertexMode provoking = graphics::ProvokingVertexMode::kFirst;
  bool depth_clamp = false;
  graphics::PolygonMode polygon_mode = graphics::PolygonMode::kFill;
  graphics::MultisampleState multisample;  // samples, sample mask, sample shading, alpha to coverage/one
  std::vector<graphics::AttachmentBlendState> blend;    // per color attachment
  bool logic_op_enable = false;  // logicOpEnable: blending off, the logic op on integer formats
  graphics::LogicOp logic_op = graphics::LogicOp::kCopy;
  uint32_t color_attachment_count = 0;
  uint32_t fragment_output_mask = 0;  // Locations the fragment shader writes
  uint32_t clip_distance_count = 0, cull_distance_count = 0;
  // What the fragment shader may do (from its module: FragmentShaderInfoOf), which decides
  // whether the draw may test fragments before shading them.
  graphics::FragmentShaderInfo fragment_info;
  DynamicValues values;
  DynamicStateSet dynamic;
};

// What `fragment` (null: no fragment shader) may do, as graphics/draw.h needs to know it.
graphics::FragmentShaderInfo FragmentShaderInfoOf(const spirv_exec::Program* fragment);

// Translations of Vulkan enums into graphics/'s.
graphics::Topology TopologyOf(VkPrimitiveTopology topology);
graphics::CullMode CullModeOf(VkCullModeFlags cull);
graphics::CompareOp CompareOpOf(VkCompareOp op);
// The stencil test of a draw with these effective values (front and back faces).
graphics::StencilState StencilStateOf(const DynamicValues& values);

// Why a draw with these effective values cannot be rendered (empty: it can): state only
// dynamic state can turn on (stencil test, depth bias, depth bounds test, point and line
// topologies).
std::string UnsupportedDrawState(const DynamicValues& values);

}  // namespace vksim::icd
