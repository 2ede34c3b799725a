// Clipping tests: the clipped polygon against a brute-force reference (the feasible region of
// the triangle's barycentric plane under every half-space, found by intersecting every pair of
// constraint lines and taking the convex hull of the feasible points), trivial accept and
// reject, bit-identical corners on shared edges, cull distances, non-finite inputs.
#include "graphics/clipping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>

#include "graphics/viewport.h"

namespace vksim::graphics {
namespace {

// An affine function of barycentric (u, v) (weights (1-u-v, u, v)) that must be >= 0.
struct Constraint {
  double k0, ku, kv;  // k0 + ku * u + kv * v
  double At(double u, double v) const { return k0 + ku * u + kv * v; }
};

Constraint FromVertexValues(double d0, double d1, double d2) {
  return Constraint{d0, d1 - d0, d2 - d0};
}

// Area (in (u, v)) of the region where all constraints hold, by brute force.
double ReferenceArea(const std::vector<Constraint>& constraints) {
  std::vector<std::pair<double, double>> points;
  for (size_t i = 0; i < constraints.size(); ++i) {
    for (size_t j = i + 1; j < constraints.size(); ++j) {
      const Constraint& a = constraints[i];
      const Constraint& b = constraints[j];
      const double det = a.ku * b.kv - a.kv * b.ku;
      if (std::abs(det) < 1e-300) continue;
      const double u = (-a.k0 * b.kv + a.kv * b.k0) / det;
      const double v = (-a.ku * b.k0 + a.k0 * b.ku) / det;
      bool feasible = true;
      for (const Constraint& c : constraints) {
        const double scale = std::abs(c.k0) + std::abs(c.ku) + std::abs(c.kv);
        if (c.At(u, v) < -1e-9 * scale) feasible = false;
      }
      if (feasible) points.emplace_back(u, v);
    }
  }
  if (points.size() < 3) return 0;
  // Convex hull (monotone chain) and its area.
  std::sort(points.begin(), points.end());
  auto cross = [](auto o, auto a, auto b) {
    return (a.first - o.first) * (b.second - o.second) -
           (a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<double, double>> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  double area = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const auto& p = hull[i];
    const auto& q = hull[(i + 1) % hull.size()];
    area += p.first * q.second - q.first * p.second;
  }
  return std::abs(area) / 2;
}

double PolygonAreaInWeights(const ClippedPolygon& polygon) {
  double area = 0;
  for (uint32_t i = 0; i < polygon.count; ++i) {
    const auto& p = polygon.vertex[i].weight;
    const auto& q = polygon.vertex[(i + 1) % polygon.count].weight;
    area += p[1] * q[2] - q[1] * p[2];
  }
  return std::abs(area) / 2;
}

ClipState SmallGuardBand() {
  // A 100x100 viewport: the guard band lies at 2^20 pixels (it cuts only near w = 0).
  return ClipState{GuardBandPlanes(Viewport{0, 0, 100, 100, 0, 1})};
}

TEST(ClippingTest, PolygonMatchesBruteForceReference) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(-3, 3);
  std::uniform_real_distribution<float> wdist(-1, 3);
  int clipped = 0, outside = 0, inside = 0;
  for (int iteration = 0; iteration < 4000; ++iteration) {
    ClipState state = SmallGuardBand();
    state.clip_distance_count = rng() % 3;
    std::array<ClipVertex, 3> v;
    for (ClipVertex& c : v) {
      c.position = {coord(rng), coord(rng), coord(rng), wdist(rng)};
      for (uint32_t i = 0; i < state.clip_distance_count; ++i) c.clip_distance[i] = coord(rng);
    }
    ClippedPolygon polygon;
    const ClipOutcome outcome = ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon);
    // The reference: the triangle's own bounds, then every plane as vertex values.
    std::vector<Constraint> constraints{{0, 1, 0}, {0, 0, 1}, {1, -1, -1}};
    auto plane = [&](auto f) {
      constraints.push_back(FromVertexValues(f(v[0]), f(v[1]), f(v[2])));
    };
    plane([](const ClipVertex& c) { return double{c.position[2]}; });
    plane([](const ClipVertex& c) { return double{c.position[3]} - c.position[2]; });
    plane([](const ClipVertex& c) { return double{c.position[3]} - kMinClipW; });
    for (const ClipPlane& g : state.guard_band) {
      plane([&g](const ClipVertex& c) {
        return g.a * c.position[0] + g.b * c.position[1] + g.c * c.position[2] +
               g.d * c.position[3] + g.offset;
      });
    }
    for (uint32_t i = 0; i < state.clip_distance_count; ++i) {
      plane([i](const ClipVertex& c) { return double{c.clip_distance[i]}; });
    }
    const double reference = ReferenceArea(constraints);
    switch (outcome) {
      case ClipOutcome::kInside:
        ++inside;
        EXPECT_NEAR(reference, 0.5, 1e-9);
        EXPECT_EQ(polygon.count, 3u);
        break;
      case ClipOutcome::kClipped: {
        ++clipped;
        EXPECT_NEAR(PolygonAreaInWeights(polygon), reference, 1e-9) << iteration;
        // Every corner is inside every plane (to rounding) and is its weights' combination.
        for (uint32_t i = 0; i < polygon.count; ++i) {
          const PolygonVertex& p = polygon.vertex[i];
          EXPECT_NEAR(p.weight[0] + p.weight[1] + p.weight[2], 1, 1e-12);
          for (size_t c = 0; c < 4; ++c) {
            const double combined = p.weight[0] * v[0].position[c] +
                                    p.weight[1] * v[1].position[c] + p.weight[2] * v[2].position[c];
            EXPECT_NEAR(p.clip[c], combined, 1e-9);
          }
          EXPECT_GE(p.clip[2], -1e-9);
          EXPECT_GE(p.clip[3] - p.clip[2], -1e-9);
          EXPECT_GT(p.clip[3], 0);
        }
        break;
      }
      case ClipOutcome::kOutside:
        ++outside;
        EXPECT_NEAR(reference, 0, 1e-9) << iteration;
        break;
      case ClipOutcome::kCulled:
      case ClipOutcome::kNonFinite:
        ADD_FAILURE() << "unexpected outcome";
        break;
    }
  }
  EXPECT_GT(clipped, 500);
  EXPECT_GT(outside, 500);
  EXPECT_GT(inside, 5);
}

TEST(ClippingTest, SharedEdgeCornersAreBitIdentical) {
  // Two triangles sharing edge (a, b), listed in opposite directions, crossing the near plane.
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> coord(-2, 2);
  for (int iteration = 0; iteration < 1000; ++iteration) {
    ClipVertex a, b, c, d;
    a.position = {coord(rng), coord(rng), -1.0f + coord(rng) * 0.1f, 2};
    b.position = {coord(rng), coord(rng), 1.5f, 2};
    c.position = {coord(rng), coord(rng), coord(rng), 2};
    d.position = {coord(rng), coord(rng), coord(rng), 2};
    ClippedPolygon p1, p2;
    const ClipState state = SmallGuardBand();
    if (ClipTriangle(state, {&a, &b, &c}, p1) != ClipOutcome::kClipped) continue;
    if (ClipTriangle(state, {&b, &a, &d}, p2) != ClipOutcome::kClipped) continue;
    // The corner on edge ab at z = 0 appears in both, with the same bits.
    auto on_edge = [](const ClippedPolygon& p, int index_a, int index_b) {
      for (uint32_t i = 0; i < p.count; ++i) {
        const PolygonVertex& v = p.vertex[i];
        if (v.weight[3 - index_a - index_b] == 0 && v.weight[index_a] != 1 &&
            v.weight[index_b] != 1)
          return v.clip;
      }
      return std::array<double, 4>{NAN, NAN, NAN, NAN};
    };
    const auto e1 = on_edge(p1, 0, 1), e2 = on_edge(p2, 1, 0);
    ASSERT_FALSE(std::isnan(e1[0]));
    EXPECT_NEAR(e1[2], 0, 1e-12);
    for (size_t k = 0; k < 4; ++k)
      EXPECT_EQ(std::bit_cast<uint64_t>(e1[k]), std::bit_cast<uint64_t>(e2[k]));
  }
}

TEST(ClippingTest, TrivialRejectAndCullDistances) {
  ClipState state = SmallGuardBand();
  ClipVertex v[3];
  v[0].position = {0, 0, -1, 1};
  v[1].position = {1, 0, -2, 1};
  v[2].position = {0, 1, -0.5, 1};
  ClippedPolygon polygon;
  EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon),
            ClipOutcome::kOutside);  // behind near
  state.depth_clip = false;          // depth clamp: no near/far clipping
  EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kInside);
  state.cull_distance_count = 2;
  for (ClipVertex& c : v) c.cull_distance = {1, -1};
  EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kCulled);
  v[2].cull_distance[1] = 0;  // not all negative: kept
  EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kInside);
  v[2].cull_distance[1] = NAN;
  EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kInside);
}

TEST(ClippingTest, NonFiniteInputsAreDiscarded) {
  const ClipState state = SmallGuardBand();
  for (float bad : {NAN, INFINITY, -INFINITY}) {
    for (size_t component = 0; component < 4; ++component) {
      ClipVertex v[3];
      v[0].position = {0, 0, 0.5, 1};
      v[1].position = {1, 0, 0.5, 1};
      v[2].position = {0, 1, 0.5, 1};
      v[1].position[component] = bad;
      ClippedPolygon polygon;
      EXPECT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kNonFinite);
    }
  }
}

TEST(ClippingTest, GuardBandKeepsHugeTrianglesInsideTheFixedPointRange) {
  const Viewport viewport{0, 0, 256, 256, 0, 1};
  const ClipState state{GuardBandPlanes(viewport)};
  ClipVertex v[3];
  v[0].position = {-1e30f, -1e30f, 0.5, 1};
  v[1].position = {1e30f, -1e30f, 0.5, 1};
  v[2].position = {0, 1e30f, 0.5, 1};
  ClippedPolygon polygon;
  ASSERT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kClipped);
  for (uint32_t i = 0; i < polygon.count; ++i) {
    const WindowVertex w = ToWindow(viewport, polygon.vertex[i].clip);
    EXPECT_LE(std::abs(w.x), kGuardBandPixels * (1 + 1e-9));
    EXPECT_LE(std::abs(w.y), kGuardBandPixels * (1 + 1e-9));
  }
  // Tiny positive w with large x: bounded too.
  v[0].position = {1, 1, 0, 1e-20f};
  v[1].position = {-1, 1, 0, 1e-20f};
  v[2].position = {0, -1, 0, 1e-20f};
  ASSERT_EQ(ClipTriangle(state, {&v[0], &v[1], &v[2]}, polygon), ClipOutcome::kClipped);
  for (uint32_t i = 0; i < polygon.count; ++i) {
    const WindowVertex w = ToWindow(viewport, polygon.vertex[i].clip);
    EXPECT_TRUE(std::isfinite(w.x) && std::isfinite(w.y));
    EXPECT_LE(std::abs(w.x), kGuardBandPixels * (1 + 1e-9));
  }
}

}  // namespace
}  // namespace vksim::graphics
