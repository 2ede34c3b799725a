// Coverage by the Vulkan rasterization rules, for the rendering samples' CPU references: window
// coordinates snapped to 1/256 pixel (8 sub-pixel bits, round to nearest even), a sample point
// inside a triangle when its three edge functions are positive, or zero on a top or left edge
// (the top-left rule), in exact integers. Like the samples it knows nothing of vksim.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace samples {

struct SnappedTriangle {
  int64_t x[3], y[3];  // window coordinates in 1/256 pixel
  int64_t sign = 1;    // of the signed area: edge functions are multiplied by it
  bool degenerate = false;
};

// The triangle of clip-space (w = 1) corners (cx[i], cy[i]) over a viewport of width x height
// pixels at the origin.
inline SnappedTriangle SnapTriangle(const double cx[3], const double cy[3], uint32_t width, uint32_t height) {
  SnappedTriangle t;
  for (int i = 0; i < 3; ++i) {
    t.x[i] = static_cast<int64_t>(std::nearbyint((cx[i] + 1.0) * width / 2.0 * 256));
    t.y[i] = static_cast<int64_t>(std::nearbyint((cy[i] + 1.0) * height / 2.0 * 256));
  }
  const int64_t area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
  t.degenerate = area == 0;
  t.sign = area > 0 ? 1 : -1;
  return t;
}

// Whether the point (sx, sy) (1/256 pixel) is covered; e[k] receives the edge function opposite
// corner k (barycentric weight k = e[k] / (e[0] + e[1] + e[2])).
inline bool Covers(const SnappedTriangle& t, int64_t sx, int64_t sy, int64_t e[3]) {
  if (t.degenerate) return false;
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;  // the edge opposite corner k
    const int64_t dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
    e[k] = (dx * (sy - t.y[a]) - dy * (sx - t.x[a])) * t.sign;
    if (e[k] > 0) continue;
    if (e[k] < 0) {
      inside = false;
      continue;
    }
    const bool top = dy == 0 && t.y[k] > t.y[a];
    const bool left = dy != 0 && ((t.x[k] - t.x[a]) * dy - dx * (t.y[k] - t.y[a])) * dy > 0;
    inside = inside && (top || left);
  }
  return inside;
}

// The pixels whose centres or samples the triangle may cover, clamped to [0, size).
inline void PixelBounds(const SnappedTriangle& t, uint32_t width, uint32_t height, int64_t* x0, int64_t* y0,
                        int64_t* x1, int64_t* y1) {
  *x0 = std::max<int64_t>(0, std::min({t.x[0], t.x[1], t.x[2]}) / 256 - 1);
  *x1 = std::min<int64_t>(width - 1, std::max({t.x[0], t.x[1], t.x[2]}) / 256 + 1);
  *y0 = std::max<int64_t>(0, std::min({t.y[0], t.y[1], t.y[2]}) / 256 - 1);
  *y1 = std::min<int64_t>(height - 1, std::max({t.y[0], t.y[1], t.y[2]}) / 256 + 1);
}

}  // namespace samples
