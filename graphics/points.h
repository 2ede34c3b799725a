// Points (Vulkan spec, "Rasterization": "Points", "Basic Point Rasterization").
//
// A point primitive is discarded when its vertex lies outside the clip volume (-w <= x, y <= w,
// 0 <= z <= w unless depth clamp, w > 0, every enabled clip distance >= 0) or is not finite.
// Otherwise it covers the samples inside the square of side `size` centred on its window
// position (x_c, y_c): size is the vertex's PointSize clamped to kPointSizeRange. vksim
// rasterizes the square as two triangles, so samples on its border follow the polygon rules
// (left and top edges in, right and bottom out). Every fragment takes the vertex's attributes
// and depth unchanged, and
//   PointCoord = (1/2 + (x_f - x_c) / size, 1/2 + (y_f - y_c) / size)
// with (x_f, y_f) the fragment's centre (its sample's position under sample shading). Points are
// front-facing; depth bias applies only to polygons drawn in point mode, whose points have size
// 1 (PointSize is written for point topologies only).
#pragma once

#include <span>
#include <vector>

#include "graphics/triangle_setup.h"

namespace vksim::graphics {

inline constexpr float kPointSizeRange[2] = {1.0f, 256.0f};

// Appends the two pieces of the square of side `size` centred at `centre` (a polygon corner or
// the point's vertex, with weights as for lines.h).
void AppendPointSquare(const RasterState& state, const PolygonVertex& corner,
                       const WindowVertex& centre, double size,
                       const std::array<double, 3>& original_w, const Primitive& primitive,
                       bool front_facing, bool biased, std::vector<RasterTriangle>& out,
                       SetupCounters& counters);

// Clips and sets up one point primitive (vertex_count == 1).
void SetUpPoint(const RasterState& state, std::span<const ClipVertex> vertices,
                const Primitive& primitive, std::vector<RasterTriangle>& out,
                SetupCounters& counters);

// PointCoord of a fragment at window position (x, y) of point piece `piece`.
std::array<float, 2> PointCoordAt(const RasterTriangle& piece, double x, double y);

}  // namespace vksim::graphics
