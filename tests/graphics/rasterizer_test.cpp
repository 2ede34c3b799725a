// Rasterizer tests: the fill rule on shared edges (no pixel drawn twice or missed), the top-left
// rule on axis-aligned edges, facing and culling by the spec's area sign, coverage against a
// brute-force per-pixel reference, whole-region classification, and hostile inputs.
#include "graphics/rasterizer.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace vksim::graphics {
namespace {

const PixelRect kBigClip{-4096, -4096, 4096, 4096};

SetupOutcome SetUpWindow(std::array<WindowVertex, 3> v, SetupTriangle& t,
                         CullMode cull = CullMode::kNone,
                         FrontFace face = FrontFace::kCounterClockwise, PixelRect clip = kBigClip) {
  return SetupTriangleFromWindow(v, cull, face, clip, t);
}

WindowVertex W(double x, double y) { return WindowVertex{x, y, 0, 1}; }

// Every covered pixel of the triangle, counted into `hits`.
void Accumulate(const SetupTriangle& t, std::map<std::pair<int32_t, int32_t>, int>& hits) {
  std::vector<Quad> quads;
  CoverQuads(t, t.bounds, false, quads);
  for (const Quad& q : quads) {
    for (int bit = 0; bit < 4; ++bit) {
      if (q.coverage & (1 << bit)) ++hits[{q.x + (bit & 1), q.y + (bit >> 1)}];
    }
  }
}

// Exact reference: the sign of the orientation of (a, b, p) in sub-pixel integers, written
// independently of the rasterizer's edge setup.
int64_t Orient(FixedPoint a, FixedPoint b, int64_t px, int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

TEST(RasterizerTest, SharedEdgesDrawEveryPixelExactlyOnce) {
  // Two triangles (a, b, c) and (b, a, d) on either side of the shared edge ab. Every pixel
  // centre strictly inside the quadrilateral's outer edges, or on ab, must be covered exactly
  // once; none may be covered twice anywhere.
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> coord(0, 64);
  int tested_on_edge = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    // Snap some coordinates to the pixel-centre grid so that edges pass through pixel centres.
    auto pick = [&] {
      double v = coord(rng);
      if (rng() % 3 == 0) v = std::floor(v) + 0.5;
      if (rng() % 5 == 0) v = std::floor(v * 4) / 4;
      return v;
    };
    const WindowVertex a = W(pick(), pick()), b = W(pick(), pick()), c = W(pick(), pick()),
                       d = W(pick(), pick());
    SetupTriangle t1, t2;
    if (SetUpWindow({a, b, c}, t1) != SetupOutcome::kVisible ||
        SetUpWindow({b, a, d}, t2) != SetupOutcome::kVisible)
      continue;
    // c and d must lie on opposite sides of ab for the two to share the edge without overlap.
    const FixedPoint fa = t1.vertex[0], fb = t1.vertex[1], fc = t1.vertex[2], fd = t2.vertex[2];
    const int64_t side_c = Orient(fa, fb, fc.x, fc.y), side_d = Orient(fa, fb, fd.x, fd.y);
    if ((side_c > 0) == (side_d > 0) || side_c == 0 || side_d == 0) continue;
    std::map<std::pair<int32_t, int32_t>, int> hits;
    Accumulate(t1, hits);
    Accumulate(t2, hits);
    for (const auto& [pixel, count] : hits)
      ASSERT_EQ(count, 1) << "pixel " << pixel.first << "," << pixel.second;
    // Pixels strictly inside both triangles' outer edges, or exactly on ab (inside otherwise).
    for (int32_t y = -1; y < 66; ++y) {
      for (int32_t x = -1; x < 66; ++x) {
        const int64_t px = PixelCentre(x), py = PixelCentre(y);
        const int64_t ab = Orient(fa, fb, px, py);
        const int64_t s = side_c > 0 ? 1 : -1;
        // Outer edges of the quad: b->c, c->a on t1's side; a->d, d->b on t2's side.
        const bool inside_t1_outer =
            s * Orient(fb, fc, px, py) > 0 && s * Orient(fc, fa, px, py) > 0;
        const bool inside_t2_outer =
            s * Orient(fa, fd, px, py) > 0 && s * Orient(fd, fb, px, py) > 0;
        bool must_cover = false;
        if (s * ab > 0) must_cover = inside_t1_outer;
        if (s * ab < 0) must_cover = inside_t2_outer;
        if (ab == 0) {
          must_cover = inside_t1_outer && inside_t2_outer;
          if (must_cover) ++tested_on_edge;
        }
        if (must_cover) {
          ASSERT_EQ(hits.count({x, y}), 1u)
              << "missed pixel " << x << "," << y << " iteration " << iteration;
        }
      }
    }
  }
  EXPECT_GT(tested_on_edge, 100);  // the test exercised centres exactly on shared edges
}

TEST(RasterizerTest, FanAroundACentreCoversEachPixelOnce) {
  // A polygon cut into a fan of triangles around an interior point: every pixel strictly inside
  // the polygon is covered exactly once.
  std::mt19937 rng(99);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const int n = 3 + static_cast<int>(rng() % 10);
    const double cx = 32.5, cy = 32.5;
    std::vector<WindowVertex> ring;
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * M_PI * (i + 0.3 * (rng() % 100) / 100.0) / n;
      const double r = 10 + (rng() % 200) / 10.0;
      ring.push_back(W(cx + r * std::cos(angle), cy + r * std::sin(angle)));
    }
    std::map<std::pair<int32_t, int32_t>, int> hits;
    for (int i = 0; i < n; ++i) {
      SetupTriangle t;
      if (SetUpWindow({W(cx, cy), ring[i], ring[(i + 1) % n]}, t) == SetupOutcome::kVisible)
        Accumulate(t, hits);
    }
    for (const auto& [pixel, count] : hits) ASSERT_EQ(count, 1);
    EXPECT_EQ(hits.count({32, 32}), 1u);  // the centre pixel, a shared vertex of every triangle
  }
}

TEST(RasterizerTest, TopAndLeftEdgesOwnTheirPixelCentres) {
  // Square [2.5, 6.5] x [2.5, 6.5] split along a diagonal: centres on the top edge (y = 2.5) and
  // the left edge (x = 2.5) are inside, those on the bottom (y = 6.5) and right (x = 6.5) are not.
  SetupTriangle upper, lower;
  ASSERT_EQ(SetUpWindow({W(2.5, 2.5), W(6.5, 2.5), W(6.5, 6.5)}, upper), SetupOutcome::kVisible);
  ASSERT_EQ(SetUpWindow({W(2.5, 2.5), W(6.5, 6.5), W(2.5, 6.5)}, lower), SetupOutcome::kVisible);
  std::map<std::pair<int32_t, int32_t>, int> hits;
  Accumulate(upper, hits);
  Accumulate(lower, hits);
  for (int32_t y = 0; y < 10; ++y) {
    for (int32_t x = 0; x < 10; ++x) {
      const bool expected = x >= 2 && x < 6 && y >= 2 && y < 6;
      EXPECT_EQ(hits.count({x, y}) == 1, expected) << x << "," << y;
    }
  }
}

TEST(RasterizerTest, FacingFollowsTheSpecsAreaSign) {
  SetupTriangle t;
  // On screen (y down): (0,0) -> (0,10) -> (10,0) turns counter-clockwise: the spec's a > 0.
  ASSERT_EQ(SetUpWindow({W(0, 0), W(0, 10), W(10, 0)}, t), SetupOutcome::kVisible);
  EXPECT_TRUE(t.front_facing);
  ASSERT_EQ(SetUpWindow({W(0, 0), W(0, 10), W(10, 0)}, t, CullMode::kNone, FrontFace::kClockwise),
            SetupOutcome::kVisible);
  EXPECT_FALSE(t.front_facing);
  EXPECT_EQ(SetUpWindow({W(0, 0), W(0, 10), W(10, 0)}, t, CullMode::kFront), SetupOutcome::kCulled);
  EXPECT_EQ(SetUpWindow({W(0, 0), W(0, 10), W(10, 0)}, t, CullMode::kBack), SetupOutcome::kVisible);
  EXPECT_EQ(SetUpWindow({W(0, 0), W(10, 0), W(0, 10)}, t, CullMode::kBack), SetupOutcome::kCulled);
  EXPECT_EQ(SetUpWindow({W(0, 0), W(10, 0), W(0, 10)}, t, CullMode::kFrontAndBack),
            SetupOutcome::kCulled);
  // Both windings cover the same pixels.
  std::map<std::pair<int32_t, int32_t>, int> ccw, cw;
  ASSERT_EQ(SetUpWindow({W(0.3, 0.7), W(1.2, 9.9), W(8.8, 0.1)}, t), SetupOutcome::kVisible);
  Accumulate(t, ccw);
  ASSERT_EQ(SetUpWindow({W(0.3, 0.7), W(8.8, 0.1), W(1.2, 9.9)}, t), SetupOutcome::kVisible);
  Accumulate(t, cw);
  EXPECT_EQ(ccw, cw);
}

TEST(RasterizerTest, CoverageMatchesAPerPixelReference) {
  // Away from edges (more than 1/512 pixel), a pixel is covered exactly when its centre is inside
  // the triangle of the unsnapped vertices by a double-precision test.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-8, 72);
  for (int iteration = 0; iteration < 500; ++iteration) {
    std::array<WindowVertex, 3> v{W(coord(rng), coord(rng)), W(coord(rng), coord(rng)),
                                  W(coord(rng), coord(rng))};
    SetupTriangle t;
    if (SetUpWindow(v, t, CullMode::kNone, FrontFace::kCounterClockwise, PixelRect{0, 0, 64, 64}) !=
        SetupOutcome::kVisible)
      continue;
    std::map<std::pair<int32_t, int32_t>, int> hits;
    Accumulate(t, hits);
    for (int32_t y = 0; y < 64; ++y) {
      for (int32_t x = 0; x < 64; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double e[3];
        bool ambiguous = false;
        for (int i = 0; i < 3; ++i) {
          const WindowVertex& a = v[(i + 1) % 3];
          const WindowVertex& b = v[(i + 2) % 3];
          const double len = std::hypot(b.x - a.x, b.y - a.y);
          e[i] = ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) / len;  // signed distance
          if (std::abs(e[i]) < 1.0 / 128) ambiguous = true;
        }
        if (ambiguous) continue;
        const bool inside =
            (e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0);
        ASSERT_EQ(hits.count({x, y}) == 1, inside) << x << "," << y << " iteration " << iteration;
      }
    }
  }
}

TEST(RasterizerTest, ClassifyRegionAgreesWithPerPixelCoverage) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-40, 100);
  for (int iteration = 0; iteration < 500; ++iteration) {
    SetupTriangle t;
    if (SetUpWindow(
            {W(coord(rng), coord(rng)), W(coord(rng), coord(rng)), W(coord(rng), coord(rng))}, t) !=
        SetupOutcome::kVisible) {
      continue;
    }
    const PixelRect region{16, 8, 48, 40};
    std::vector<Quad> quads;
    CoverQuads(t, region, false, quads);
    size_t covered = 0;
    for (const Quad& q : quads) covered += static_cast<size_t>(__builtin_popcount(q.coverage));
    switch (ClassifyRegion(t, region)) {
      case RegionCoverage::kNone:
        EXPECT_EQ(covered, 0u);
        break;
      case RegionCoverage::kFull:
        EXPECT_EQ(covered, 32u * 32u);
        break;
      case RegionCoverage::kPartial:
        break;
    }
  }
}

TEST(RasterizerTest, CentreCoverageAgreesWithTheGeneralSampleLoop) {
  // CoverQuads at one centre sample takes its own path (four pixels' edge values tested
  // together); a pattern of two samples both at the centre takes the general per-sample loop.
  // Both must give the same quads, over regions with odd corners and whole-covered ones.
  SamplePattern two_at_centre;
  two_at_centre.count = 2;
  two_at_centre.offset = {FixedPoint{128, 128}, FixedPoint{128, 128}, FixedPoint{}, FixedPoint{}};
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coord(-20, 60);
  std::uniform_int_distribution<int32_t> corner(-3, 41), extent(1, 23);
  int compared = 0;
  for (int iteration = 0; iteration < 400; ++iteration) {
    SetupTriangle t;
    if (SetUpWindow(
            {W(coord(rng), coord(rng)), W(coord(rng), coord(rng)), W(coord(rng), coord(rng))}, t) !=
        SetupOutcome::kVisible) {
      continue;
    }
    const int32_t x0 = corner(rng), y0 = corner(rng);
    const PixelRect region =
        Intersect(PixelRect{x0, y0, x0 + extent(rng), y0 + extent(rng)}, t.bounds);
    if (region.Empty()) continue;
    for (bool whole : {false, true}) {
      if (whole && ClassifyRegion(t, region) != RegionCoverage::kFull) continue;
      std::vector<Quad> fast, general;
      CoverQuads(t, region, whole, SingleSamplePattern(), fast);
      CoverQuads(t, region, whole, two_at_centre, general);
      ASSERT_EQ(fast.size(), general.size()) << "iteration " << iteration;
      for (size_t i = 0; i < fast.size(); ++i) {
        EXPECT_EQ(fast[i].x, general[i].x);
        EXPECT_EQ(fast[i].y, general[i].y);
        EXPECT_EQ(fast[i].coverage, general[i].coverage) << "iteration " << iteration;
        // Sample 0 of every pixel: bit 4p; the general loop also sets sample 1 (bit 4p + 1).
        EXPECT_EQ(fast[i].samples, general[i].samples & 0x1111) << "iteration " << iteration;
        EXPECT_EQ(fast[i].samples & 0xEEEE, 0);
      }
      compared += static_cast<int>(fast.size());
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(RasterizerTest, DegenerateAndHostileTrianglesAreSafe) {
  SetupTriangle t;
  EXPECT_EQ(SetUpWindow({W(1, 1), W(5, 5), W(9, 9)}, t), SetupOutcome::kDegenerate);  // collinear
  EXPECT_EQ(SetUpWindow({W(3, 3), W(3, 3), W(3, 3)}, t), SetupOutcome::kDegenerate);
  // A sliver thinner than the sub-pixel grid snaps to zero area.
  EXPECT_EQ(SetUpWindow({W(0, 0), W(1000, 0.001), W(2000, 0)}, t), SetupOutcome::kDegenerate);
  // Coordinates at the guard band's extremes: no overflow, and only clip-rect pixels.
  ASSERT_EQ(SetUpWindow({W(-kGuardBandPixels, -kGuardBandPixels),
                         W(kGuardBandPixels, -kGuardBandPixels), W(0, kGuardBandPixels)},
                        t, CullMode::kNone, FrontFace::kCounterClockwise, PixelRect{0, 0, 16, 16}),
            SetupOutcome::kVisible);
  std::map<std::pair<int32_t, int32_t>, int> hits;
  Accumulate(t, hits);
  EXPECT_EQ(hits.size(), 256u);
  // Entirely outside the clip rectangle.
  EXPECT_EQ(SetUpWindow({W(100, 100), W(110, 100), W(100, 110)}, t, CullMode::kNone,
                        FrontFace::kCounterClockwise, PixelRect{0, 0, 16, 16}),
            SetupOutcome::kNoPixels);
  // An empty clip rectangle (zero-area viewport).
  EXPECT_EQ(SetUpWindow({W(0, 0), W(10, 0), W(0, 10)}, t, CullMode::kNone,
                        FrontFace::kCounterClockwise, PixelRect{}),
            SetupOutcome::kNoPixels);
}

TEST(RasterizerTest, SnappingRoundsToTheNearestSubpixel) {
  EXPECT_EQ(SnapToSubpixel(1.0), 256);
  EXPECT_EQ(SnapToSubpixel(1.0 + 1.0 / 512), 256);  // a tie rounds to even
  EXPECT_EQ(SnapToSubpixel(1.0 + 1.5 / 512), 257);
  EXPECT_EQ(SnapToSubpixel(-0.75), -192);
  EXPECT_EQ(SnapToSubpixel(1e300), static_cast<int64_t>((kGuardBandPixels + 1) * 256));
}

}  // namespace
}  // namespace vksim::graphics
