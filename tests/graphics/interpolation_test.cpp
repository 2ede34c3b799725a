// Interpolation tests through triangle setup: perspective-correct barycentrics against an
// independent ray reference (solve sum b_i (x_i - X w_i) = 0, sum b_i (y_i - Y w_i) = 0,
// sum b_i = 1 for the original vertices), also for triangles clipped by the near plane;
// NoPerspective against window-space barycentrics of the projected vertices; Flat bit-exact from
// the provoking vertex; depth linear in window space; the viewport transform's formulas.
#include "graphics/interpolation.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "graphics/triangle_setup.h"

namespace vksim::graphics {
namespace {

constexpr uint32_t kSize = 64;

RasterState StateFor(const Viewport& viewport) {
  RasterState state;
  state.viewport = viewport;
  state.scissor = PixelRect{0, 0, static_cast<int32_t>(kSize), static_cast<int32_t>(kSize)};
  state.render_area = state.scissor;
  return state;
}

// Clip-space barycentrics of the original triangle at framebuffer point (fx, fy).
std::array<double, 3> RayReference(const Viewport& vp, const std::array<ClipVertex, 3>& v,
                                   double fx, double fy) {
  // NDC of the point.
  const double X = (fx - (vp.x + vp.width / 2.0)) / (vp.width / 2.0);
  const double Y = (fy - (vp.y + vp.height / 2.0)) / (vp.height / 2.0);
  double m[3][3];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = v[i].position[0] - X * v[i].position[3];
    m[1][i] = v[i].position[1] - Y * v[i].position[3];
    m[2][i] = 1;
  }
  const double rhs[3] = {0, 0, 1};
  auto det3 = [](double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det3(m);
  std::array<double, 3> b{};
  for (int c = 0; c < 3; ++c) {
    double mc[3][3];
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) mc[r][k] = k == c ? rhs[r] : m[r][k];
    }
    b[static_cast<size_t>(c)] = det3(mc) / d;
  }
  return b;
}

TEST(InterpolationTest, PerspectiveCorrectMatchesRayReferenceAlsoWhenClipped) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> xy(-2, 2), w(0.2f, 4), z(-0.5f, 1.5f);
  const Viewport viewport{0, 0, kSize, kSize, 0, 1};
  int clipped = 0, checked = 0;
  for (int iteration = 0; iteration < 300; ++iteration) {
    std::array<ClipVertex, 3> v;
    for (ClipVertex& c : v) {
      const float cw = w(rng);
      c.position = {xy(rng) * cw, xy(rng) * cw, z(rng) * cw, cw};
    }
    std::vector<ClipVertex> vertices(v.begin(), v.end());
    Primitive primitive;
    primitive.vertex = {0, 1, 2};
    primitive.vertex_count = 3;
    std::vector<RasterTriangle> pieces;
    SetupCounters counters;
    SetUpTriangles(StateFor(viewport), vertices, {&primitive, 1}, pieces, counters);
    clipped += static_cast<int>(counters.clipped);
    // Tiny triangles magnify the 1/512-pixel snapping in their weights: test those of 100 pixels
    // or more.
    size_t pixels = 0;
    for (const RasterTriangle& piece : pieces) {
      std::vector<Quad> quads;
      CoverQuads(piece.setup, piece.setup.bounds, false, quads);
      pixels += quads.size() * 2;
    }
    if (pixels < 100) continue;
    for (const RasterTriangle& piece : pieces) {
      std::vector<Quad> quads;
      CoverQuads(piece.setup, piece.setup.bounds, false, quads);
      for (const Quad& q : quads) {
        for (int bit = 0; bit < 4; ++bit) {
          if (!((q.coverage >> bit) & 1)) continue;  // helpers extrapolate, magnifying snapping
          const int32_t px = q.x + (bit & 1), py = q.y + (bit >> 1);
          const Barycentrics b =
              BarycentricsAt(piece.setup, piece.interpolants, PixelCentre(px), PixelCentre(py));
          // The rasterizer interpolates over snapped vertices: compare at the snapped position's
          // scale (1/256 pixel of a 64-pixel triangle moves weights by ~1e-3 at most).
          const std::array<double, 3> reference = RayReference(viewport, v, px + 0.5, py + 0.5);
          for (size_t k = 0; k < 3; ++k) ASSERT_NEAR(b.perspective[k], reference[k], 2e-2);
          ++checked;
          // Depth: z_w / w_w of the point, i.e. the clip-space weighted z over weighted w.
          double zc = 0, wc = 0;
          for (size_t k = 0; k < 3; ++k) {
            zc += reference[k] * v[k].position[2];
            wc += reference[k] * v[k].position[3];
          }
          ASSERT_NEAR(b.z, zc / wc, 2e-2);
          ASSERT_GE(b.z, -1e-6);
          ASSERT_LE(b.z, 1 + 1e-6);
        }
      }
    }
  }
  EXPECT_GT(clipped, 30);
  EXPECT_GT(checked, 10000);
}

TEST(InterpolationTest, ExactAtSnappedVerticesWithoutPerspective) {
  // Vertices on pixel centres and w = 1: barycentrics are exact rationals.
  const Viewport viewport{0, 0, kSize, kSize, 0, 1};
  auto ndc = [](double p) { return static_cast<float>(p / (kSize / 2.0) - 1); };
  std::array<ClipVertex, 3> v;
  v[0].position = {ndc(4.5), ndc(4.5), 0.25f, 1};
  v[1].position = {ndc(40.5), ndc(4.5), 0.5f, 1};
  v[2].position = {ndc(4.5), ndc(40.5), 0.75f, 1};
  std::vector<ClipVertex> vertices(v.begin(), v.end());
  Primitive primitive{{0, 1, 2}, 3, 0, 0};
  std::vector<RasterTriangle> pieces;
  SetupCounters counters;
  SetUpTriangles(StateFor(viewport), vertices, {&primitive, 1}, pieces, counters);
  ASSERT_EQ(pieces.size(), 1u);
  const Barycentrics b =
      BarycentricsAt(pieces[0].setup, pieces[0].interpolants, PixelCentre(13), PixelCentre(22));
  EXPECT_NEAR(b.perspective[1], 9.0 / 36, 1e-12);
  EXPECT_NEAR(b.perspective[2], 18.0 / 36, 1e-12);
  EXPECT_NEAR(b.linear[1], 9.0 / 36, 1e-12);
  EXPECT_NEAR(b.z, 0.25 + 0.25 * 9 / 36 + 0.5 * 18 / 36, 1e-12);
}

TEST(InterpolationTest, NoPerspectiveIsLinearInWindowSpaceAlsoWhenClipped) {
  // A user clip distance cuts the triangle: the remaining pieces' NoPerspective weights are the
  // window-space barycentrics of the whole projected triangle.
  const Viewport viewport{0, 0, kSize, kSize, 0, 1};
  std::array<ClipVertex, 3> v;
  v[0].position = {-0.8f * 1, -0.8f * 1, 0.5f, 1};
  v[1].position = {0.9f * 3, -0.7f * 3, 0.5f, 3};
  v[2].position = {-0.6f * 2, 0.9f * 2, 0.5f, 2};
  v[0].clip_distance[0] = 1;
  v[1].clip_distance[0] = -1;
  v[2].clip_distance[0] = 0.5f;
  RasterState state = StateFor(viewport);
  state.clip_distance_count = 1;
  std::vector<ClipVertex> vertices(v.begin(), v.end());
  Primitive primitive{{0, 1, 2}, 3, 0, 0};
  std::vector<RasterTriangle> pieces;
  SetupCounters counters;
  SetUpTriangles(state, vertices, {&primitive, 1}, pieces, counters);
  ASSERT_EQ(counters.clipped, 1u);
  ASSERT_FALSE(pieces.empty());
  std::array<double, 3> wx{}, wy{};
  for (size_t k = 0; k < 3; ++k) {
    const WindowVertex w = ToWindow(
        viewport, {v[k].position[0], v[k].position[1], v[k].position[2], v[k].position[3]});
    wx[k] = w.x;
    wy[k] = w.y;
  }
  const double area = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wy[1] - wy[0]) * (wx[2] - wx[0]);
  int checked = 0;
  for (const RasterTriangle& piece : pieces) {
    std::vector<Quad> quads;
    CoverQuads(piece.setup, piece.setup.bounds, false, quads);
    for (const Quad& q : quads) {
      const double px = q.x + 0.5, py = q.y + 0.5;
      const double l1 = ((px - wx[0]) * (wy[2] - wy[0]) - (py - wy[0]) * (wx[2] - wx[0])) / area;
      const double l2 = ((wx[1] - wx[0]) * (py - wy[0]) - (wy[1] - wy[0]) * (px - wx[0])) / area;
      const Barycentrics b =
          BarycentricsAt(piece.setup, piece.interpolants, PixelCentre(q.x), PixelCentre(q.y));
      EXPECT_NEAR(b.linear[1], l1, 1e-3);
      EXPECT_NEAR(b.linear[2], l2, 1e-3);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(InterpolationTest, FlatTakesTheProvokingVertexBitExactly) {
  Barycentrics b;
  b.perspective = {0.2, 0.3, 0.5};
  b.linear = {0.6, 0.3, 0.1};
  const std::array<uint32_t, 3> ints{0xdeadbeefu, 7, 0xffffffffu};
  for (uint32_t p = 0; p < 3; ++p)
    EXPECT_EQ(InterpolateComponent(InterpolationMode::kFlat, ints, p, b), ints[p]);
  const std::array<uint32_t, 3> floats{std::bit_cast<uint32_t>(1.0f), std::bit_cast<uint32_t>(2.0f),
                                       std::bit_cast<uint32_t>(4.0f)};
  EXPECT_FLOAT_EQ(
      std::bit_cast<float>(InterpolateComponent(InterpolationMode::kSmooth, floats, 0, b)),
      0.2f + 0.6f + 2.0f);
  EXPECT_FLOAT_EQ(
      std::bit_cast<float>(InterpolateComponent(InterpolationMode::kNoPerspective, floats, 0, b)),
      0.6f + 0.6f + 0.4f);
}

TEST(ViewportTest, TransformFollowsTheSpecIncludingNegativeHeight) {
  const Viewport vp{10, 20, 100, 50, 0.25f, 0.75f};
  const WindowVertex a = ToWindow(vp, {-2, 2, 1, 2});  // ndc (-1, 1, 0.5)
  EXPECT_DOUBLE_EQ(a.x, 10);
  EXPECT_DOUBLE_EQ(a.y, 70);
  EXPECT_DOUBLE_EQ(a.z, 0.5);
  EXPECT_DOUBLE_EQ(a.inv_w, 0.5);
  const Viewport flipped{10, 70, 100, -50, 0, 1};  // y flipped: ndc y = 1 maps to y = 20
  EXPECT_DOUBLE_EQ(ToWindow(flipped, {0, 1, 0, 1}).y, 20);
  EXPECT_DOUBLE_EQ(ToWindow(flipped, {0, -1, 0, 1}).y, 70);
  // Both cover the same pixels.
  const PixelRect p1 = ViewportPixels(Viewport{10, 20, 100, 50, 0, 1}),
                  p2 = ViewportPixels(flipped);
  EXPECT_EQ(p1.x0, p2.x0);
  EXPECT_EQ(p1.y0, p2.y0);
  EXPECT_EQ(p1.x1, p2.x1);
  EXPECT_EQ(p1.y1, p2.y1);
  EXPECT_EQ(p1.y0, 20);
  EXPECT_EQ(p1.y1, 70);
  // Fractional bounds: pixel centres inside [0.5, 2.5) are pixels 0 and 1.
  const PixelRect fractional = ViewportPixels(Viewport{0.5f, 0.25f, 2.0f, 0.5f, 0, 1});
  EXPECT_EQ(fractional.x0, 0);
  EXPECT_EQ(fractional.x1, 2);
  EXPECT_EQ(fractional.y0, 0);  // centre 0.5 lies in [0.25, 0.75)
  EXPECT_EQ(fractional.y1, 1);
  EXPECT_TRUE(ViewportPixels(Viewport{5, 5, 0, 10, 0, 1}).Empty());
  EXPECT_TRUE(ViewportPixels(Viewport{5, 5, 10, 0, 0, 1}).Empty());
  EXPECT_TRUE(ViewportPixels(Viewport{5, 5, NAN, 10, 0, 1}).Empty());
}

}  // namespace
}  // namespace vksim::graphics
