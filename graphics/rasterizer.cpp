// Fixed-point triangle setup and coverage (see rasterizer.h).
#include "graphics/rasterizer.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

bool IsCulled(CullMode cull, bool front_facing) {
  switch (cull) {
    case CullMode::kNone:
      return false;
    case CullMode::kFront:
      return front_facing;
    case CullMode::kBack:
      return !front_facing;
    case CullMode::kFrontAndBack:
      return true;
  }
  return false;
}

int64_t SnapToSubpixel(double window_coordinate) {
  constexpr double kLimit = (kGuardBandPixels + 1) * kSubpixelScale;
  const double scaled = std::clamp(window_coordinate * kSubpixelScale, -kLimit, kLimit);
  return static_cast<int64_t>(std::nearbyint(scaled));
}

int64_t SnappedCrossProduct(const FixedPoint* corners, uint32_t count) {
  int64_t sum = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const FixedPoint& p = corners[i];
    const FixedPoint& q = corners[(i + 1) % count];
    sum += p.x * q.y - q.x * p.y;
  }
  return sum;
}

namespace {

// Floor division for a positive divisor.
int64_t FloorDiv(int64_t value, int64_t divisor) {
  const int64_t q = value / divisor;
  return (value % divisor != 0 && value < 0) ? q - 1 : q;
}

EdgeFunction MakeEdge(const FixedPoint& from, const FixedPoint& to) {
  const int64_t dx = to.x - from.x, dy = to.y - from.y;
  EdgeFunction e;
  e.a = -dy;
  e.b = dx;
  e.c = dy * from.x - dx * from.y;
  const bool top_left = dy < 0 || (dy == 0 && dx > 0);
  e.bias = top_left ? 0 : -1;
  return e;
}

}  // namespace

const SamplePattern& SingleSamplePattern() {
  static const SamplePattern pattern = [] {
    SamplePattern p;
    p.offset[0] = FixedPoint{kSubpixelScale / 2, kSubpixelScale / 2};
    return p;
  }();
  return pattern;
}

SetupOutcome SetupTriangleFromWindow(const std::array<WindowVertex, 3>& vertices, CullMode cull,
                                     FrontFace front_face, const PixelRect& clip_rect,
                                     SetupTriangle& out) {
  return SetupTriangleFromWindow(vertices, cull, front_face, clip_rect, SingleSamplePattern(), out);
}

SetupOutcome SetupTriangleFromWindow(const std::array<WindowVertex, 3>& vertices, CullMode cull,
                                     FrontFace front_face, const PixelRect& clip_rect,
                                     const SamplePattern& pattern, SetupTriangle& out) {
  for (size_t i = 0; i < 3; ++i) {
    out.vertex[i] = FixedPoint{SnapToSubpixel(vertices[i].x), SnapToSubpixel(vertices[i].y)};
  }
  const FixedPoint* v = out.vertex.data();
  // cross = (v1 - v0) x (v2 - v0): positive when clockwise on screen (the spec's a < 0).
  const int64_t cross =
      (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
  if (cross == 0) return SetupOutcome::kDegenerate;
  const bool counter_clockwise = cross < 0;
  out.front_facing = counter_clockwise == (front_face == FrontFace::kCounterClockwise);
  if (IsCulled(cull, out.front_facing)) return SetupOutcome::kCulled;
  // Orient every edge so the interior is positive: walk the corners in the order that makes the
  // cross product positive.
  for (size_t i = 0; i < 3; ++i) {
    const FixedPoint& a = v[(i + 1) % 3];
    const FixedPoint& b = v[(i + 2) % 3];
    out.edge[i] = cross > 0 ? MakeEdge(a, b) : MakeEdge(b, a);
  }
  out.double_area = cross > 0 ? cross : -cross;
  const int64_t min_x = std::min({v[0].x, v[1].x, v[2].x}),
                max_x = std::max({v[0].x, v[1].x, v[2].x});
  const int64_t min_y = std::min({v[0].y, v[1].y, v[2].y}),
                max_y = std::max({v[0].y, v[1].y, v[2].y});
  // Pixel p's sample points p * 256 + offset reach [min, max] for p in
  // [ceil((min - max_offset) / 256), floor((max - min_offset) / 256)].
  PixelRect box;
  box.x0 = static_cast<int32_t>(-FloorDiv(-(min_x - pattern.max_x), kSubpixelScale));
  box.y0 = static_cast<int32_t>(-FloorDiv(-(min_y - pattern.max_y), kSubpixelScale));
  box.x1 = static_cast<int32_t>(FloorDiv(max_x - pattern.min_x, kSubpixelScale) + 1);
  box.y1 = static_cast<int32_t>(FloorDiv(max_y - pattern.min_y, kSubpixelScale) + 1);
  out.bounds = Intersect(box, clip_rect);
  if (out.bounds.Empty()) return SetupOutcome::kNoPixels;
  return SetupOutcome::kVisible;
}

RegionCoverage ClassifyRegion(const SetupTriangle& triangle, const PixelRect& region) {
  return ClassifyRegion(triangle, region, SingleSamplePattern());
}

RegionCoverage ClassifyRegion(const SetupTriangle& triangle, const PixelRect& region,
                              const SamplePattern& pattern) {
  const int64_t xs[2] = {int64_t{region.x0} * kSubpixelScale + pattern.min_x,
                         int64_t{region.x1 - 1} * kSubpixelScale + pattern.max_x};
  const int64_t ys[2] = {int64_t{region.y0} * kSubpixelScale + pattern.min_y,
                         int64_t{region.y1 - 1} * kSubpixelScale + pattern.max_y};
  bool all_inside = true;
  for (const EdgeFunction& e : triangle.edge) {
    int inside_corners = 0;
    for (int64_t y : ys) {
      for (int64_t x : xs) inside_corners += e.Inside(e.Evaluate(x, y)) ? 1 : 0;
    }
    if (inside_corners == 0) return RegionCoverage::kNone;
    if (inside_corners != 4) all_inside = false;
  }
  return all_inside ? RegionCoverage::kFull : RegionCoverage::kPartial;
}

void CoverQuads(const SetupTriangle& triangle, const PixelRect& region, bool region_fully_covered,
                std::vector<Quad>& out) {
  CoverQuads(triangle, region, region_fully_covered, SingleSamplePattern(), out);
}

namespace {

// CoverQuads with one sample at the pixel centre, the common case: a quad's four pixels are one
// edge value per edge plus 0, a, b and a + b steps, tested together into a 4-bit mask; the
// pixels of the region are a row mask AND a column mask. The same integers and the same
// inside rule as the general loop below, so the same quads.
void CoverQuadsAtCentres(const SetupTriangle& triangle, const PixelRect& region,
                         bool region_fully_covered, std::vector<Quad>& out) {
  const int32_t qx0 = region.x0 & ~1, qy0 = region.y0 & ~1;
  const std::array<EdgeFunction, 3>& edge = triangle.edge;
  std::array<int64_t, 3> step_x{}, step_y{};
  for (size_t i = 0; i < 3; ++i) {
    step_x[i] = edge[i].a * kSubpixelScale;
    step_y[i] = edge[i].b * kSubpixelScale;
  }
  // Quad pixel bits: 1 = (x, y), 2 = (x + 1, y), 4 = (x, y + 1), 8 = (x + 1, y + 1); qx0 and qy0
  // lie at most one pixel before the region, so only the first column and row can fall outside
  // on that side, and only the last on the other.
  for (int32_t qy = qy0; qy < region.y1; qy += 2) {
    const uint32_t rows = (qy >= region.y0 ? 0x3u : 0u) | (qy + 1 < region.y1 ? 0xCu : 0u);
    std::array<int64_t, 3> at{};  // edge value + bias at the quad's top-left pixel centre
    for (size_t i = 0; i < 3; ++i) {
      at[i] = edge[i].Evaluate(PixelCentre(qx0), PixelCentre(qy)) + edge[i].bias;
    }
    for (int32_t qx = qx0; qx < region.x1; qx += 2) {
      const uint32_t columns = (qx >= region.x0 ? 0x5u : 0u) | (qx + 1 < region.x1 ? 0xAu : 0u);
      uint32_t coverage = rows & columns;
      if (!region_fully_covered) {
        for (size_t i = 0; i < 3; ++i) {
          const int64_t v = at[i];
          coverage &= (v >= 0 ? 1u : 0u) | (v + step_x[i] >= 0 ? 2u : 0u) |
                      (v + step_y[i] >= 0 ? 4u : 0u) | (v + step_x[i] + step_y[i] >= 0 ? 8u : 0u);
        }
      }
      if (coverage != 0) {
        // Sample 0 of pixel p is bit kMaxSamples * p of Quad::samples.
        const uint32_t samples = (coverage & 1u) | ((coverage & 2u) << (kMaxSamples - 1)) |
                                 ((coverage & 4u) << (2 * kMaxSamples - 2)) |
                                 ((coverage & 8u) << (3 * kMaxSamples - 3));
        out.push_back(Quad{qx, qy, static_cast<uint8_t>(coverage), static_cast<uint16_t>(samples)});
      }
      for (size_t i = 0; i < 3; ++i) at[i] += 2 * step_x[i];
    }
  }
}

}  // namespace

void CoverQuads(const SetupTriangle& triangle, const PixelRect& region, bool region_fully_covered,
                const SamplePattern& pattern, std::vector<Quad>& out) {
  if (pattern.count == 1 && pattern.offset[0].x == kSubpixelScale / 2 &&
      pattern.offset[0].y == kSubpixelScale / 2) {
    CoverQuadsAtCentres(triangle, region, region_fully_covered, out);
    return;
  }
  const int32_t qx0 = region.x0 & ~1, qy0 = region.y0 & ~1;
  const std::array<EdgeFunction, 3>& edge = triangle.edge;
  const uint32_t all_samples = (1u << pattern.count) - 1;
  // Edge values are stepped, not evaluated: E(x + d, y) = E(x, y) + a * d exactly (integers), so
  // at[s][i] is edge i at sample s of the quad's top-left pixel, and a pixel adds its offset.
  std::array<int64_t, 3> step_x{}, step_y{};
  for (size_t i = 0; i < 3; ++i) {
    step_x[i] = edge[i].a * kSubpixelScale;
    step_y[i] = edge[i].b * kSubpixelScale;
  }
  std::array<std::array<int64_t, 3>, kMaxSamples> at{};
  for (int32_t qy = qy0; qy < region.y1; qy += 2) {
    for (uint32_t s = 0; s < pattern.count; ++s) {
      const int64_t x = int64_t{qx0} * kSubpixelScale + pattern.offset[s].x,
                    y = int64_t{qy} * kSubpixelScale + pattern.offset[s].y;
      for (size_t i = 0; i < 3; ++i) at[s][i] = edge[i].Evaluate(x, y);
    }
    for (int32_t qx = qx0; qx < region.x1; qx += 2) {
      uint8_t coverage = 0;
      uint32_t samples = 0;
      for (uint32_t bit = 0; bit < 4; ++bit) {
        const int32_t px = qx + static_cast<int32_t>(bit & 1),
                      py = qy + static_cast<int32_t>(bit >> 1);
        if (!region.Contains(px, py)) continue;
        uint32_t pixel_samples = 0;
        if (region_fully_covered) {
          pixel_samples = all_samples;
        } else {
          for (uint32_t s = 0; s < pattern.count; ++s) {
            bool inside = true;
            for (size_t i = 0; i < 3; ++i) {
              const int64_t value = at[s][i] + ((bit & 1) ? step_x[i] : 0) + ((bit >> 1) ? step_y[i] : 0);
              inside = inside && edge[i].Inside(value);
            }
            if (inside) pixel_samples |= 1u << s;
          }
        }
        if (pixel_samples != 0) {
          coverage = static_cast<uint8_t>(coverage | (1u << bit));
          samples |= pixel_samples << (kMaxSamples * bit);
        }
      }
      if (coverage != 0) out.push_back(Quad{qx, qy, coverage, static_cast<uint16_t>(samples)});
      for (uint32_t s = 0; s < pattern.count; ++s) {
        for (size_t i = 0; i < 3; ++i) at[s][i] += 2 * step_x[i];
      }
    }
  }
}

}  // namespace vksim::graphics
