// One draw's rasterization and fragment processing over the fixed-function stages: setup
// (triangle_setup.h), binning and the parallel tile loop (tiles.h), fragment shading in warps of
// 2x2 quads, then the per-fragment operations (attachments.h) in API order.
//
// Within a tile, the quads of its triangles are gathered in API order into batches of up to
// kQuadsPerBatch quads (one warp: lanes 4q..4q+3 are the pixels (x, y), (x+1, y), (x, y+1),
// (x+1, y+1) of quad q, so derivatives are differences inside a quad); uncovered pixels of a
// quad run as helper lanes, which may not store and never reach the attachments. The fragment
// stage (an interface: the ICD runs the shader on the stage-runner seam, tests use CPU shaders)
// shades a batch, then the batch's fragments pass the depth test and are blended and written
// in batch order, which is API order. Shading order cannot change the image, as fragment
// shaders here have no side effects (fragmentStoresAndAtomics is not offered); every test is a
// late test.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "graphics/attachments.h"
#include "graphics/interpolation.h"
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
  std::array<float, 4> frag_coord{};  // (x + 0.5, y + 0.5, z_f, 1 / w_c)
  bool front_facing = false;
  bool helper = false;  // not covered: runs for derivatives only
  uint32_t primitive_id = 0;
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
  uint32_t kept = 0;                               // lanes whose fragments go on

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

struct DrawTargets {
  std::vector<ColorTarget> color;
  std::optional<DepthTarget> depth;
  Color blend_constants{};
};

struct DrawInput {
  RasterState raster;
  std::span<const ClipVertex> vertices;    // one per shaded vertex slot
  std::span<const uint32_t> vertex_words;  // vertex v's outputs at v * words_per_vertex
  uint32_t words_per_vertex = 0;
  std::span<const Primitive> primitives;
  std::span<const VaryingSource> varyings;
};

struct DrawCounters {
  SetupCounters setup;
  TileCounters tiles;
  uint64_t fragment_batches = 0;
  uint64_t fragment_invocations = 0;  // covered lanes shaded
  uint64_t helper_invocations = 0;
  uint64_t depth_failed = 0;
  uint64_t discarded = 0;
};

struct DrawOptions {
  uint32_t max_threads = 0;  // 0: all TBB offers
  bool skip_whole_tiles = true;
};

// Rasterizes and shades the draw into `targets`. Returns false if the fragment stage faulted.
bool RasterizeDraw(const DrawInput& input, const DrawTargets& targets, FragmentStage& stage,
                   const DrawOptions& options, DrawCounters& counters);

}  // namespace vksim::graphics
