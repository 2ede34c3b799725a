// From assembled triangles to rasterizable ones: clip and cull (clipping.h), perspective divide
// and viewport transform (viewport.h), face determination, culling and fixed-point setup
// (rasterizer.h), and the interpolants of each piece (interpolation.h). A clipped primitive
// becomes a fan of pieces over its polygon (corner 0 with each later pair); every piece keeps
// the primitive's original vertices, provoking vertex, primitive id and facing, and pieces reach
// the tiles in primitive order.
//
// Facing of a clipped polygon comes from its whole snapped outline (the spec: "the sign of the
// (clipped or unclipped) polygon's area"), not from its pieces, so all pieces of one primitive
// share it; a piece that snapping reduced to zero area is dropped (it covers no pixel centre).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "graphics/clipping.h"
#include "graphics/interpolation.h"
#include "graphics/primitive_assembly.h"
#include "graphics/rasterizer.h"
#include "graphics/viewport.h"

namespace vksim::graphics {

struct RasterState {
  Viewport viewport;
  PixelRect scissor;      // the scissor rectangle
  PixelRect render_area;  // render area within the attachments
  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;
  bool depth_clip = true;
  uint32_t clip_distance_count = 0;
  uint32_t cull_distance_count = 0;
};

// One piece of a primitive, ready for the tiles.
struct RasterTriangle {
  SetupTriangle setup;
  TriangleInterpolants interpolants;
  std::array<uint32_t, 3> vertex{};  // the primitive's original vertices (shaded-vertex slots)
  uint8_t provoking = 0;             // position of the provoking vertex in `vertex`
  uint32_t primitive_id = 0;
  double depth_bias = 0;  // added to the rasterized depth of every fragment (depth_bias.h)
};

// What setup removed, by reason (primitives, not pieces; kept_pieces counts pieces).
struct SetupCounters {
  uint64_t primitives_in = 0;
  uint64_t clipped = 0;       // primitives that needed clipping (and kept something)
  uint64_t clipped_away = 0;  // entirely outside the clip volume or the guard band
  uint64_t cull_distance_culled = 0;
  uint64_t non_finite = 0;  // NaN or infinite positions or clip distances
  uint64_t face_culled = 0;
  uint64_t degenerate = 0;         // zero area after snapping
  uint64_t outside_clip_rect = 0;  // no pixel centre of the viewport, scissor and render area
  uint64_t kept_pieces = 0;
};

// The pixels fragments may land on.
PixelRect ClipRectangle(const RasterState& state);

// Sets up the triangle primitives of `primitives` (other primitives are skipped) whose vertices
// index `vertices`, appending pieces to `out` in order.
void SetUpTriangles(const RasterState& state, std::span<const ClipVertex> vertices,
                    std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                    SetupCounters& counters);

}  // namespace vksim::graphics
