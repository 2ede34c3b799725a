// One draw's rasterization and fragment processing over the fixed-function stages: setup
// (triangle_setup.h), binning and the parallel tile loop (tiles.h), fragment shading in warps of
// 2x2 quads, then the per-fragment operations (fragment_tests.h, attachments.h) in API order.
//
// Within a tile, the quads of its triangles are gathered in API order into batches of up to
// kQuadsPerBatch quads (one warp: lanes 4q..4q+3 are the pixels (x, y), (x+1, y), (x, y+1),
// (x+1, y+1) of quad q, so derivatives are differences inside a quad); uncovered pixels of a
// quad run as helper lanes, which may not store and never reach the attachments. The fragment
// stage (an interface: the ICD runs the shader on the stage-runner seam, tests use CPU shaders)
// shades a batch, then the batch's fragments are tested, blended and written in batch order,
// which is API order.
//
// Per quad, in order (spec "Fragment Operations"; multisample.h for the coverage rules):
//   1. coverage per sample (1, 2 or 4 samples) AND the pipeline's sample mask;
//   2. hierarchical depth (hierarchical_depth.h): a quad all of whose covered samples must fail
//      the depth test is dropped unshaded, when that cannot change anything (no FragDepth, no
//      side effects, stencil failures that keep the value);
//   3. early fragment tests (fragment_tests.h, before shading) when the shader declares
//      EarlyFragmentTests, or when they are inferred: the shader writes no FragDepth and no
//      SampleMask, cannot discard, has no side effects, and alpha-to-coverage is off, so testing
//      before or after shading gives the same attachments. Samples that fail are dropped, pixels
//      left with none run as helpers (or not at all), quads left with none are not shaded;
//   4. shading, once per pixel or, with sample shading, once per sample (multisample.h);
//   5. discard, the SampleMask output and alpha-to-coverage reduce coverage; alpha-to-one;
//   6. late fragment tests per sample (when not early), with FragDepth if written;
//   7. blend and write per covered sample, per color target.
// Skips (whole tiles, hierarchical depth, inferred early tests) are counted; DrawOptions::skips
// = false turns every one off, and the images are bit-identical (tests/graphics/draw_test.cpp,
// early_tests_test.cpp). Declared early tests are semantics, not a skip: they stay on.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "graphics/attachments.h"
#include "graphics/depth_bias.h"
#include "graphics/fragment_tests.h"
#include "graphics/interpolation.h"
#include "graphics/logic_op.h"
#include "graphics/multisample.h"
#include "graphics/tiles.h"
#include "graphics/triangle_setup.h"

namespace vksim::graphics {

inline constexpr uint32_t kQuadsPerBatch = 8;
inline constexpr uint32_t kLanesPerBatch = 4 * kQuadsPerBatch;

// Where a fragment shader input component comes from: word `vertex_word` of each vertex's
// outputs, interpolated by `mode`.
struct VaryingSource {
  uint32_t vertex_word = 0;
  InterpolationMode mode = InterpolationMode::kSmooth;
};

struct FragmentLane {
  // (x + 0.5, y + 0.5, z_f, 1 / w_c); with sample shading x and y are the sample's position and
  // z_f the depth there (spec, FragCoord).
  std::array<float, 4> frag_coord{};
  bool front_facing = false;
  bool helper = false;  // not covered: runs for derivatives only
  uint32_t primitive_id = 0;
  uint32_t sample_id = 0;                         // SampleId (sample shading; else 0)
  std::array<float, 2> sample_position{0.5f, 0.5f};  // SamplePosition (within the pixel)
  uint32_t sample_mask_in = 0;  // SampleMaskIn: rasterized coverage AND the sample mask
                                // (with sample shading, only this invocation's sample)
  std::array<float, 2> point_coord{};  // PointCoord (point primitives; points.h)
};

// What a fragment stage keeps with a batch from one use to the next (SeamFragmentStage: its
// machine session). A batch belongs to one tile, whose batches are shaded one after another on
// one thread, so the state needs no locking.
class FragmentStageState {
 public:
  virtual ~FragmentStageState() = default;
};

// One warp of fragment work. The draw fills the quads, lanes and varyings; the fragment stage
// fills the outputs and clears `kept` bits of lanes it discards.
struct FragmentBatch {
  uint32_t quad_count = 0;
  std::array<Quad, kQuadsPerBatch> quad{};
  std::array<const RasterTriangle*, kQuadsPerBatch> triangle{};
  std::array<FragmentLane, kLanesPerBatch> lane{};
  uint32_t varying_count = 0;
  std::vector<uint32_t> varyings;  // lane l's component c at l * varying_count + c
  uint32_t color_count = 0;
  std::vector<std::array<uint32_t, 4>>
      color;  // lane l's output for target t at l * color_count + t
  std::vector<std::array<uint32_t, 4>> color1;     // second outputs (dual-source blending)
  std::array<float, kLanesPerBatch> frag_depth{};  // when the shader writes FragDepth
  // The shader's SampleMask output (word 0), read when FragmentShaderInfo::writes_sample_mask;
  // the draw fills it with all ones before shading.
  std::array<uint32_t, kLanesPerBatch> sample_mask{};
  uint32_t kept = 0;                               // lanes whose fragments go on
  bool per_sample = false;  // every lane is one sample's invocation (sample shading)
  std::unique_ptr<FragmentStageState> stage_state;  // the stage's own, null until it sets it

  uint32_t LaneCount() const { return 4 * quad_count; }
  uint32_t LaunchedMask() const {
    return quad_count == kQuadsPerBatch ? ~0u : (1u << LaneCount()) - 1;
  }
  uint32_t CoveredMask() const;  // lanes that are not helpers
};

class FragmentStage {
 public:
  virtual ~FragmentStage() = default;
  // Shades one batch; may be called concurrently for batches of different tiles. Returns false
  // when the shader faulted (the draw stops; the caller reports the fault).
  virtual bool Shade(FragmentBatch& batch) = 0;
  virtual bool WritesDepth() const = 0;
};

// What the fragment shader may do, as the caller (the ICD, from the SPIR-V module) knows it.
// The defaults are the cautious answers: they never let the draw infer early tests.
struct FragmentShaderInfo {
  bool early_fragment_tests = false;  // OpExecutionMode EarlyFragmentTests
  bool may_discard = true;            // OpKill, OpTerminateInvocation or OpDemoteToHelperInvocation
  bool has_side_effects = true;       // stores or atomics on buffers or images
  bool writes_sample_mask = false;    // writes the SampleMask builtin (FragmentBatch::sample_mask)
  // Reads SampleId or SamplePosition or has Sample-decorated inputs: shades once per sample.
  bool per_sample = false;
};

// Targets of a multisampled draw have MultisampleState::samples planes each
// (SubresourceView::sample_pitch). A combined depth/stencil attachment is both `depth` and
// `stencil`, with the same view.
struct DrawTargets {
  std::vector<ColorTarget> color;
  std::optional<DepthTarget> depth;
  Color blend_constants{};
  std::optional<StencilTarget> stencil;
  bool logic_op_enable = false;  // logicOpEnable: blending off, logic_op on integer formats
  LogicOp logic_op = LogicOp::kCopy;
};

struct DrawInput {
  RasterState raster;
  std::span<const ClipVertex> vertices;    // one per shaded vertex slot
  std::span<const uint32_t> vertex_words;  // vertex v's outputs at v * words_per_vertex
  uint32_t words_per_vertex = 0;
  // Points, lines and triangles (triangles by raster.polygon_mode); lines are rectangular
  // (lines.h), points squares of their PointSize (points.h).
  std::span<const Primitive> primitives;
  std::span<const VaryingSource> varyings;
  MultisampleState multisample;
  DepthBiasState depth_bias;  // applies to triangles, in every polygon mode
  FragmentShaderInfo fragment_shader;
};

struct DrawCounters {
  SetupCounters setup;
  TileCounters tiles;
  uint64_t fragment_batches = 0;
  uint64_t fragment_invocations = 0;  // covered lanes shaded
  uint64_t helper_invocations = 0;
  uint64_t depth_failed = 0;  // samples that failed the depth test
  uint64_t discarded = 0;     // covered lanes the shader discarded
  uint64_t depth_bounds_failed = 0;  // samples
  uint64_t stencil_failed = 0;       // samples
  uint64_t coverage_removed = 0;     // lanes whose SampleMask / alpha-to-coverage left no sample
  uint64_t quads_sample_masked = 0;  // quads the pipeline's sample mask left empty
  // Skips (0 with DrawOptions::skips off):
  uint64_t quads_hiz_rejected = 0;    // dropped by hierarchical depth before shading
  uint64_t quads_early_rejected = 0;  // every sample failed the early tests: not shaded
  uint64_t lanes_early_rejected = 0;  // pixels made helpers by the early tests
  uint64_t early_tested_quads = 0;    // quads tested early (declared or inferred)
  uint64_t hiz_block_reads = 0;       // depth blocks read to build the tile bounds
};

struct DrawOptions {
  uint32_t max_threads = 0;  // 0: all TBB offers
  // Every skip of work that cannot change the image: whole-tile coverage and rejection,
  // hierarchical depth, inferred early fragment tests. false turns them all off (the images are
  // the same: that is what the switch is for).
  bool skips = true;
};

// Rasterizes and shades the draw into `targets`. Returns false if the fragment stage faulted.
// input.multisample.samples must be 1, 2 or 4 (StandardSamplePattern).
bool RasterizeDraw(const DrawInput& input, const DrawTargets& targets, FragmentStage& stage,
                   const DrawOptions& options, DrawCounters& counters);

}  // namespace vksim::graphics
