// Line segments (Vulkan spec, "Rasterization": "Lines", "Basic Line Segment Rasterization"),
// rasterized as rectangles.
//
// A segment from p_a to p_b (window coordinates, after clipping) of width w covers the samples
// inside the rectangle centred on the segment: its corners are p_a +- n w/2 and p_b +- n w/2 with
// n the unit normal of the segment. vksim rasterizes the rectangle as two triangles sharing a
// diagonal, so samples on its border follow the polygon rules (top-left), and a sample on the
// diagonal belongs to exactly one of them (strictLines: rectangular lines). Attributes follow the
// spec's line interpolation: t = ((p - p_a) . (p_b - p_a)) / |p_b - p_a|^2, perspective-corrected
// with w_a and w_b. The rectangle's pieces carry exactly that function: corners at the p_a end
// weigh vertex a, corners at the p_b end vertex b, and screen-space barycentrics over the
// rectangle are linear and constant across the width, so they give t. Depth is interpolated
// the same way (z_a + t (z_b - z_a)). Lines are front-facing (the stencil's front state);
// depth bias never applies to line primitives (it does to polygons drawn in line mode).
//
// Clipping: the segment is clipped against the same planes as triangles (near/far unless depth
// clamp, w > 0, guard band, user clip distances), by clipping the degenerate triangle
// (a, b, b) and keeping the two extreme corners along the segment. Zero-length segments, zero or
// non-finite widths and non-finite positions produce nothing.
// Bresenham lines (VK_EXT_line_rasterization) and line stipple are not offered.
#pragma once

#include <span>
#include <vector>

#include "graphics/triangle_setup.h"

namespace vksim::graphics {

// The line widths vksim accepts (lineWidthRange; widths are clamped into it).
inline constexpr float kLineWidthRange[2] = {1.0f, 64.0f};

// One segment between two clipped polygon corners (their weights refer to the primitive's
// original vertices `primitive.vertex`, whose clip w are `original_w`).
struct LineEnd {
  const PolygonVertex* corner = nullptr;
  WindowVertex window;
};

// Appends the two pieces of the rectangle of segment (a, b) of width `width`.
// `front_facing` and `kind`/`biased` are those of the piece's primitive.
void AppendLineRectangle(const RasterState& state, const LineEnd& a, const LineEnd& b, double width,
                         const std::array<double, 3>& original_w, const Primitive& primitive,
                         bool front_facing, bool biased, std::vector<RasterTriangle>& out,
                         SetupCounters& counters);

// Clips and sets up one line primitive (vertex_count == 2).
void SetUpLine(const RasterState& state, std::span<const ClipVertex> vertices,
               const Primitive& primitive, std::vector<RasterTriangle>& out,
               SetupCounters& counters);

}  // namespace vksim::graphics
