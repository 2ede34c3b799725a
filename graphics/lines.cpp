// Line segments as rectangles (see lines.h).
#include "graphics/lines.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

void AppendLineRectangle(const RasterState& state, const LineEnd& a, const LineEnd& b, double width,
                         const std::array<double, 3>& original_w, const Primitive& primitive,
                         bool front_facing, bool biased, std::vector<RasterTriangle>& out,
                         SetupCounters& counters) {
  if (!(width > 0)) {  // zero, negative or NaN
    ++counters.degenerate;
    return;
  }
  width = std::clamp(width, static_cast<double>(kLineWidthRange[0]),
                     static_cast<double>(kLineWidthRange[1]));
  const double dx = b.window.x - a.window.x, dy = b.window.y - a.window.y;
  const double length = std::hypot(dx, dy);
  if (!(length > 0) || !std::isfinite(length)) {
    ++counters.degenerate;
    return;
  }
  const double nx = -dy / length * width / 2, ny = dx / length * width / 2;
  auto corner = [](const WindowVertex& end, double ox, double oy) {
    WindowVertex v = end;
    v.x += ox;
    v.y += oy;
    return v;
  };
  const std::array<WindowVertex, 4> window{corner(a.window, nx, ny), corner(a.window, -nx, -ny),
                                           corner(b.window, -nx, -ny), corner(b.window, nx, ny)};
  AppendQuadrilateral(state, {a.corner, a.corner, b.corner, b.corner}, window, original_w,
                      primitive, front_facing, PieceKind::kLine, biased, out, counters);
}

void SetUpLine(const RasterState& state, std::span<const ClipVertex> vertices,
               const Primitive& primitive, std::vector<RasterTriangle>& out,
               SetupCounters& counters) {
  ++counters.primitives_in;
  const ClipVertex& a = vertices[primitive.vertex[0]];
  const ClipVertex& b = vertices[primitive.vertex[1]];
  // The segment as the degenerate triangle (a, b, b): clipping keeps the part of the segment
  // inside every plane, as corners along it.
  ClippedPolygon polygon;
  if (!CountClipOutcome(ClipTriangle(ClipStateOf(state), {&a, &b, &b}, polygon), counters)) return;
  // The primitive has two vertices: fold the weight of the duplicate into vertex b's.
  for (uint32_t i = 0; i < polygon.count; ++i) {
    std::array<double, 3>& w = polygon.vertex[i].weight;
    w = {w[0], w[1] + w[2], 0};
  }
  uint32_t first = 0, last = 0;  // the corners nearest a and nearest b
  for (uint32_t i = 1; i < polygon.count; ++i) {
    if (polygon.vertex[i].weight[0] > polygon.vertex[first].weight[0]) first = i;
    if (polygon.vertex[i].weight[0] < polygon.vertex[last].weight[0]) last = i;
  }
  Primitive line = primitive;
  line.vertex[2] = line.vertex[1];
  const std::array<double, 3> original_w{a.position[3], b.position[3], b.position[3]};
  AppendLineRectangle(state,
                      LineEnd{&polygon.vertex[first], ToWindow(state.viewport, polygon.vertex[first].clip)},
                      LineEnd{&polygon.vertex[last], ToWindow(state.viewport, polygon.vertex[last].clip)},
                      state.line_width, original_w, line, true, false, out, counters);
}

}  // namespace vksim::graphics
