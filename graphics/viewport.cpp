// Viewport transform, guard band and viewport pixel rectangle (see viewport.h).
#include "graphics/viewport.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

PixelRect Intersect(const PixelRect& a, const PixelRect& b) {
  return PixelRect{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                   std::min(a.y1, b.y1)};
}

WindowVertex ToWindow(const Viewport& viewport, const std::array<double, 4>& clip) {
  const double inv_w = 1.0 / clip[3];
  const double px = viewport.width, py = viewport.height;
  const double ox = viewport.x + px / 2, oy = viewport.y + py / 2;
  const double pz = static_cast<double>(viewport.max_depth) - viewport.min_depth;
  WindowVertex v;
  v.x = ox + px / 2 * (clip[0] * inv_w);
  v.y = oy + py / 2 * (clip[1] * inv_w);
  v.z = viewport.min_depth + pz * (clip[2] * inv_w);
  v.inv_w = inv_w;
  return v;
}

namespace {

// The two half-spaces -G <= o + p / 2 * c / w <= G, i.e. (G - o) w - p / 2 c >= 0 and
// (G + o) w + p / 2 c >= 0, for the clip coordinate at `axis` (0 = x, 1 = y).
void AxisPlanes(double o, double p, int axis, ClipPlane& upper, ClipPlane& lower) {
  upper = ClipPlane{};
  lower = ClipPlane{};
  double& upper_axis = axis == 0 ? upper.a : upper.b;
  double& lower_axis = axis == 0 ? lower.a : lower.b;
  upper_axis = -p / 2;
  upper.d = kGuardBandPixels - o;
  lower_axis = p / 2;
  lower.d = kGuardBandPixels + o;
}

// Index of the first pixel whose centre is >= edge: ceil(edge - 0.5), clamped to int32 range.
int32_t FirstCentreAtOrAfter(double edge) {
  const double first = std::ceil(edge - 0.5);
  return static_cast<int32_t>(std::clamp(first, -kGuardBandPixels, kGuardBandPixels));
}

}  // namespace

std::array<ClipPlane, 4> GuardBandPlanes(const Viewport& viewport) {
  std::array<ClipPlane, 4> planes;
  AxisPlanes(static_cast<double>(viewport.x) + viewport.width / 2.0, viewport.width, 0, planes[0],
             planes[1]);
  AxisPlanes(static_cast<double>(viewport.y) + viewport.height / 2.0, viewport.height, 1, planes[2],
             planes[3]);
  return planes;
}

PixelRect ViewportPixels(const Viewport& viewport) {
  const double x_lo =
      std::min<double>(viewport.x, static_cast<double>(viewport.x) + viewport.width);
  const double x_hi =
      std::max<double>(viewport.x, static_cast<double>(viewport.x) + viewport.width);
  const double y_lo =
      std::min<double>(viewport.y, static_cast<double>(viewport.y) + viewport.height);
  const double y_hi =
      std::max<double>(viewport.y, static_cast<double>(viewport.y) + viewport.height);
  if (!(x_hi > x_lo) || !(y_hi > y_lo)) return PixelRect{};
  // Pixel x is inside when x_lo <= x + 0.5 < x_hi.
  return PixelRect{FirstCentreAtOrAfter(x_lo), FirstCentreAtOrAfter(y_lo),
                   FirstCentreAtOrAfter(x_hi), FirstCentreAtOrAfter(y_hi)};
}

}  // namespace vksim::graphics
