// The viewport transform (Vulkan spec, "Coordinate Transformations" and "Controlling the
// Viewport"): perspective divide of clip coordinates to normalized device coordinates, then
//   x_f = o_x + p_x / 2 * x_d,  y_f = o_y + p_y / 2 * y_d,  z_f = o_z + p_z * z_d
// with o_x = x + width / 2, o_y = y + height / 2, p_x = width, p_y = height, o_z = minDepth,
// p_z = maxDepth - minDepth. A negative height (VK_KHR_maintenance1, core 1.1) flips y: the
// formula handles it as written. Also here: the guard-band clip planes that bound window
// coordinates (clipping.h), and the pixels whose centres lie inside the viewport.
#pragma once

#include <array>
#include <cstdint>

#include "graphics/clipping.h"

namespace vksim::graphics {

// Window coordinates stay within +-kGuardBandPixels on both axes: with 8 sub-pixel bits that is
// 2^28 in fixed point, so edge functions (products of two coordinate differences) fit int64.
inline constexpr double kGuardBandPixels = 1 << 20;

struct Viewport {
  float x = 0, y = 0, width = 0, height = 0;
  float min_depth = 0, max_depth = 1;
};

// A half-open rectangle of pixels [x0, x1) x [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x0 >= x1 || y0 >= y1; }
  bool Contains(int32_t x, int32_t y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

PixelRect Intersect(const PixelRect& a, const PixelRect& b);

// Framebuffer coordinates of a clip-space point, its depth before any depth clamp, and 1 / w_c.
struct WindowVertex {
  double x = 0, y = 0, z = 0;
  double inv_w = 1;
};

WindowVertex ToWindow(const Viewport& viewport, const std::array<double, 4>& clip);

// The four planes |x_f|, |y_f| <= kGuardBandPixels as half-spaces of clip coordinates.
std::array<ClipPlane, 4> GuardBandPlanes(const Viewport& viewport);

// The pixels whose centres (x + 0.5, y + 0.5) lie in the viewport's rectangle: a centre on its
// left or top edge is inside, one on its right or bottom edge is not (the top-left rule of a
// triangle clipped exactly to those edges). Empty for a zero-area viewport.
PixelRect ViewportPixels(const Viewport& viewport);

}  // namespace vksim::graphics
