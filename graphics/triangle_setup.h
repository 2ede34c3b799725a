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

// VkPolygonMode (fill, line, point; fillModeNonSolid).
enum class PolygonMode : uint8_t { kFill, kLine, kPoint };

// What a rasterized piece came from: a filled polygon, a line (rectangle of two pieces) or a
// point (square of two pieces). Depth bias applies to polygons in every polygon mode.
enum class PieceKind : uint8_t { kPolygon, kLine, kPoint };

struct RasterState {
  Viewport viewport;
  PixelRect scissor;      // the scissor rectangle
  PixelRect render_area;  // render area within the attachments
  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;
  bool depth_clip = true;
  uint32_t clip_distance_count = 0;
  uint32_t cull_distance_count = 0;
  PolygonMode polygon_mode = PolygonMode::kFill;
  float line_width = 1.0f;  // lineWidth (wideLines: clamped to lines.h's kLineWidthRange)
  // Sample points per pixel (1, 2 or 4): pieces' pixel bounds cover every sample point. The
  // draw sets it from MultisampleState::samples; callers of RasterizeDraw need not.
  uint32_t samples = 1;
};

// One piece of a primitive, ready for the tiles.
struct RasterTriangle {
  SetupTriangle setup;
  TriangleInterpolants interpolants;
  std::array<uint32_t, 3> vertex{};  // the primitive's original vertices (shaded-vertex slots)
  uint8_t provoking = 0;             // position of the provoking vertex in `vertex`
  uint32_t primitive_id = 0;
  double depth_bias = 0;  // added to the rasterized depth of every fragment (depth_bias.h)
  PieceKind kind = PieceKind::kPolygon;
  bool biased = true;  // depth bias applies (polygons, also drawn as lines or points)
  // Points: the centre (window coordinates) and size, for PointCoord.
  double point_x = 0, point_y = 0, point_size = 1;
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
// index `vertices`, appending pieces to `out` in order (filled, whatever the polygon mode).
void SetUpTriangles(const RasterState& state, std::span<const ClipVertex> vertices,
                    std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                    SetupCounters& counters);

// Sets up one piece with corners `corners` (window coordinates `window`) of `primitive` and
// appends it to `out`, with the primitive's vertices, provoking vertex, id and `front_facing`.
// Returns what setup said (kVisible when appended).
SetupOutcome AppendPiece(const RasterState& state, const PixelRect& clip_rect,
                         const std::array<const PolygonVertex*, 3>& corners,
                         const std::array<WindowVertex, 3>& window,
                         const std::array<double, 3>& original_w, const Primitive& primitive,
                         bool front_facing, std::vector<RasterTriangle>& out);

// Sets up the convex quadrilateral `window` (corners in order; `corners` their polygon
// vertices) as the two pieces (0, 1, 2) and (0, 2, 3), of `kind`, counting kept pieces and a
// quadrilateral that reaches no pixel. Returns the number of pieces appended.
uint32_t AppendQuadrilateral(const RasterState& state,
                             const std::array<const PolygonVertex*, 4>& corners,
                             const std::array<WindowVertex, 4>& window,
                             const std::array<double, 3>& original_w, const Primitive& primitive,
                             bool front_facing, PieceKind kind, bool biased,
                             std::vector<RasterTriangle>& out, SetupCounters& counters);

// The clip state `state` asks for.
ClipState ClipStateOf(const RasterState& state);

// Counts a clip outcome; returns whether the primitive goes on (kInside or kClipped).
bool CountClipOutcome(ClipOutcome outcome, SetupCounters& counters);

// Sets up every primitive: triangles (by the polygon mode: filled, or their edges as lines, or
// their corners as points), lines (lines.h) and points (points.h), in primitive order.
void SetUpPrimitives(const RasterState& state, std::span<const ClipVertex> vertices,
                     std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                     SetupCounters& counters);

}  // namespace vksim::graphics
