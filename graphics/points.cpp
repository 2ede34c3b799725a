// Points as squares (see points.h).
#include "graphics/points.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

void AppendPointSquare(const RasterState& state, const PolygonVertex& corner,
                       const WindowVertex& centre, double size,
                       const std::array<double, 3>& original_w, const Primitive& primitive,
                       bool front_facing, bool biased, std::vector<RasterTriangle>& out,
                       SetupCounters& counters) {
  if (!std::isfinite(size)) {
    ++counters.non_finite;
    return;
  }
  size = std::clamp(size, static_cast<double>(kPointSizeRange[0]),
                    static_cast<double>(kPointSizeRange[1]));
  const double h = size / 2;
  auto at = [&](double ox, double oy) {
    WindowVertex v = centre;
    v.x += ox;
    v.y += oy;
    return v;
  };
  const std::array<WindowVertex, 4> window{at(-h, -h), at(h, -h), at(h, h), at(-h, h)};
  const size_t first = out.size();
  AppendQuadrilateral(state, {&corner, &corner, &corner, &corner}, window, original_w, primitive,
                      front_facing, PieceKind::kPoint, biased, out, counters);
  for (size_t i = first; i < out.size(); ++i) {
    out[i].point_x = centre.x;
    out[i].point_y = centre.y;
    out[i].point_size = size;
  }
}

void SetUpPoint(const RasterState& state, std::span<const ClipVertex> vertices,
                const Primitive& primitive, std::vector<RasterTriangle>& out,
                SetupCounters& counters) {
  ++counters.primitives_in;
  const ClipVertex& v = vertices[primitive.vertex[0]];
  bool finite = std::isfinite(v.point_size);
  for (float c : v.position) finite &= std::isfinite(c);
  for (uint32_t i = 0; i < state.clip_distance_count; ++i) finite &= std::isfinite(v.clip_distance[i]);
  if (!finite) {
    ++counters.non_finite;
    return;
  }
  const double x = v.position[0], y = v.position[1], z = v.position[2], w = v.position[3];
  bool inside = w > 0 && -w <= x && x <= w && -w <= y && y <= w;
  if (state.depth_clip) inside &= 0 <= z && z <= w;
  for (uint32_t i = 0; i < state.clip_distance_count; ++i) inside &= v.clip_distance[i] >= 0;
  for (uint32_t i = 0; i < state.cull_distance_count; ++i) {
    if (v.cull_distance[i] < 0) {
      ++counters.cull_distance_culled;
      return;
    }
  }
  if (!inside) {
    ++counters.clipped_away;
    return;
  }
  PolygonVertex corner;
  for (size_t c = 0; c < 4; ++c) corner.clip[c] = v.position[c];
  corner.weight = {1, 0, 0};
  Primitive point = primitive;
  point.vertex = {primitive.vertex[0], primitive.vertex[0], primitive.vertex[0]};
  point.provoking = 0;
  const std::array<double, 3> original_w{w, w, w};
  AppendPointSquare(state, corner, ToWindow(state.viewport, corner.clip), v.point_size, original_w,
                    point, true, false, out, counters);
}

std::array<float, 2> PointCoordAt(const RasterTriangle& piece, double x, double y) {
  return {static_cast<float>(0.5 + (x - piece.point_x) / piece.point_size),
          static_cast<float>(0.5 + (y - piece.point_y) / piece.point_size)};
}

}  // namespace vksim::graphics
