// Tile loop tests: a CPU fragment stage (interpolated colors, depth test, blending) over the
// fixed-function stages renders bit-identical images with 1, 2 and 8 threads and with whole-tile
// skips on or off, equal to a naive reference that walks every pixel of every triangle in API
// order without tiles; the skip counters on scenes with known counts; hostile vertex data never
// writes outside the clip rectangle.
#include "graphics/tiles.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>

#include <tbb/global_control.h>

#include "graphics/blend.h"
#include "graphics/depth.h"
#include "graphics/interpolation.h"

namespace vksim::graphics {
namespace {

struct Scene {
  std::vector<ClipVertex> vertices;
  std::vector<std::array<float, 4>> colors;  // one attribute per vertex
  std::vector<Primitive> primitives;
};

struct Image {
  int32_t width = 0, height = 0;
  std::vector<Color> color;
  std::vector<double> depth;
  Image(int32_t w, int32_t h)
      : width(w),
        height(h),
        color(static_cast<size_t>(w * h)),
        depth(static_cast<size_t>(w * h), 1.0) {}
};

// The fragment stage the tests use: color interpolated from the vertices, depth LESS with write
// into a D24 representation, standard alpha blending.
void ShadePixel(const Scene& scene, const RasterTriangle& t, int32_t x, int32_t y, Image& image) {
  const Barycentrics b = BarycentricsAt(t.setup, t.interpolants, PixelCentre(x), PixelCentre(y));
  DepthState depth;
  depth.test_enable = depth.write_enable = true;
  depth.compare_op = CompareOp::kLess;
  const size_t at = static_cast<size_t>(y * image.width + x);
  const double z = DepthToAttachment(depth, DepthRepresentation{false, 24}, b.z);
  const DepthOutcome outcome = DepthTest(depth, z, image.depth[at]);
  if (!outcome.pass) return;
  if (outcome.write) image.depth[at] = z;
  BlendInputs in;
  for (size_t c = 0; c < 4; ++c) {
    const std::array<uint32_t, 3> values{std::bit_cast<uint32_t>(scene.colors[t.vertex[0]][c]),
                                         std::bit_cast<uint32_t>(scene.colors[t.vertex[1]][c]),
                                         std::bit_cast<uint32_t>(scene.colors[t.vertex[2]][c])};
    in.source[c] = std::bit_cast<float>(
        InterpolateComponent(InterpolationMode::kSmooth, values, t.provoking, b));
  }
  in.destination = image.color[at];
  AttachmentBlendState blend;
  blend.blend_enable = true;
  blend.src_color = BlendFactor::kSrcAlpha;
  blend.dst_color = BlendFactor::kOneMinusSrcAlpha;
  image.color[at] = Blend(blend, BlendClamp::kUnsignedNormalized, in);
}

RasterState StateFor(int32_t w, int32_t h) {
  RasterState state;
  state.viewport = Viewport{0, 0, static_cast<float>(w), static_cast<float>(h), 0, 1};
  state.scissor = PixelRect{0, 0, w, h};
  state.render_area = state.scissor;
  return state;
}

struct RenderResult {
  Image image;
  SetupCounters setup;
  TileCounters tiles;
};

RenderResult RenderTiled(const Scene& scene, const RasterState& state, int32_t w, int32_t h,
                         uint32_t threads, bool skips) {
  RenderResult result{Image(w, h), {}, {}};
  std::vector<RasterTriangle> triangles;
  SetUpTriangles(state, scene.vertices, scene.primitives, triangles, result.setup);
  const TileGrid grid = MakeTileGrid(ClipRectangle(state));
  const auto bins = BinTriangles(grid, triangles);
  const PixelRect clip = ClipRectangle(state);
  std::atomic<bool> outside{false};
  RunTiles(
      grid, triangles, bins, threads, skips,
      [&](uint32_t tile, const RasterTriangle& t, std::span<const Quad> quads) {
        const PixelRect tile_rect = grid.Tile(tile);
        for (const Quad& q : quads) {
          for (int bit = 0; bit < 4; ++bit) {
            if (!((q.coverage >> bit) & 1)) continue;
            const int32_t x = q.x + (bit & 1), y = q.y + (bit >> 1);
            if (!clip.Contains(x, y) || !tile_rect.Contains(x, y)) {
              outside = true;
              continue;
            }
            ShadePixel(scene, t, x, y, result.image);
          }
        }
      },
      result.tiles);
  EXPECT_FALSE(outside.load()) << "a covered pixel outside its tile or the clip rectangle";
  return result;
}

// Reference without tiles: every triangle in API order, every pixel of the framebuffer.
Image RenderNaive(const Scene& scene, const RasterState& state, int32_t w, int32_t h) {
  Image image(w, h);
  std::vector<RasterTriangle> triangles;
  SetupCounters counters;
  SetUpTriangles(state, scene.vertices, scene.primitives, triangles, counters);
  const PixelRect clip = ClipRectangle(state);
  for (const RasterTriangle& t : triangles) {
    for (int32_t y = 0; y < h; ++y) {
      for (int32_t x = 0; x < w; ++x) {
        if (!clip.Contains(x, y)) continue;
        bool inside = true;
        for (const EdgeFunction& e : t.setup.edge)
          inside = inside && e.Inside(e.Evaluate(PixelCentre(x), PixelCentre(y)));
        if (inside) ShadePixel(scene, t, x, y, image);
      }
    }
  }
  return image;
}

bool SameBits(const Image& a, const Image& b) {
  return std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(Color)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(double)) == 0;
}

Scene RandomScene(uint32_t seed, size_t triangles, float spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-spread, spread), z(-0.2f, 1.2f), w(0.5f, 2), c(0, 1);
  Scene scene;
  for (size_t i = 0; i < triangles * 3; ++i) {
    const float cw = w(rng);
    ClipVertex v;
    v.position = {xy(rng) * cw, xy(rng) * cw, z(rng) * cw, cw};
    scene.vertices.push_back(v);
    scene.colors.push_back({c(rng), c(rng), c(rng), c(rng)});
  }
  std::vector<uint32_t> stream(scene.vertices.size());
  for (uint32_t i = 0; i < stream.size(); ++i) stream[i] = i;
  AssemblePrimitives(Topology::kTriangleList, ProvokingVertexMode::kFirst, stream,
                     scene.primitives);
  return scene;
}

TEST(TilesTest, ImageIsBitIdenticalForAnyThreadCountAndSkipsAndMatchesNaive) {
  const Scene scene = RandomScene(42, 300, 1.3f);
  const int32_t w = 200, h = 150;  // not a multiple of the tile size
  const RasterState state = StateFor(w, h);
  const Image naive = RenderNaive(scene, state, w, h);
  // Let TBB run 8 threads even on a smaller machine, so that 8 really means 8.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, 8);
  const RenderResult one = RenderTiled(scene, state, w, h, 1, true);
  EXPECT_TRUE(SameBits(one.image, naive));
  for (uint32_t threads : {2u, 8u}) {
    for (bool skips : {true, false}) {
      EXPECT_TRUE(SameBits(RenderTiled(scene, state, w, h, threads, skips).image, naive))
          << threads << " threads, skips " << skips;
    }
  }
  EXPECT_GT(one.setup.clipped, 0u);
  EXPECT_GT(one.tiles.covered_pixels, 10000u);
}

TEST(TilesTest, CountersOnAHalfScreenTriangle) {
  // Triangle (0,0), (256,0), (0,256) on 256x256: 16 tiles; tiles with tx + ty <= 2 are covered
  // whole, tx + ty >= 4 rejected whole, the 4 on the anti-diagonal partial.
  Scene scene;
  for (auto [x, y] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {-1.0f, 1.0f}}) {
    ClipVertex v;
    v.position = {x, y, 0.5f, 1};
    scene.vertices.push_back(v);
    scene.colors.push_back({1, 0, 0, 1});
  }
  scene.primitives.push_back(Primitive{{0, 1, 2}, 3, 0, 0});
  const RenderResult r = RenderTiled(scene, StateFor(256, 256), 256, 256, 2, true);
  EXPECT_EQ(r.tiles.tiles, 16u);
  EXPECT_EQ(r.tiles.tiles_empty, 0u);
  EXPECT_EQ(r.tiles.tile_triangle_pairs, 16u);
  EXPECT_EQ(r.tiles.tile_covered_whole, 6u);
  EXPECT_EQ(r.tiles.tile_rejected_whole, 6u);
  // Centres (x + 0.5) + (y + 0.5) < 256 are inside; those on the hypotenuse (x + y = 255) are
  // on a bottom-right edge and excluded: 255 * 256 / 2 pixels.
  EXPECT_EQ(r.tiles.covered_pixels, 255u * 256u / 2u);
  // A small triangle inside one tile: the other 15 are empty.
  Scene small = scene;
  small.vertices[1].position = {-0.9f, -1, 0.5f, 1};
  small.vertices[2].position = {-1, -0.9f, 0.5f, 1};
  const RenderResult s = RenderTiled(small, StateFor(256, 256), 256, 256, 2, true);
  EXPECT_EQ(s.tiles.tiles_empty, 15u);
}

TEST(TilesTest, SetupCountsWhatItRemoves) {
  Scene scene;
  auto add = [&](std::array<float, 4> a, std::array<float, 4> b, std::array<float, 4> c) {
    for (const auto& p : {a, b, c}) {
      ClipVertex v;
      v.position = p;
      scene.vertices.push_back(v);
      scene.colors.push_back({1, 1, 1, 1});
    }
    const uint32_t base = static_cast<uint32_t>(scene.vertices.size() - 3);
    scene.primitives.push_back(Primitive{
        {base, base + 1, base + 2}, 3, 0, static_cast<uint32_t>(scene.primitives.size())});
  };
  add({-1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1}, {1, -1, 0.5f, 1});    // visible (front, CCW on screen)
  add({-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1});    // back-facing
  add({-1, -1, -1, 1}, {1, -1, -1, 1}, {-1, 1, -1, 1});          // behind the near plane
  add({0, 0, 0.5f, 1}, {NAN, 0, 0.5f, 1}, {0, 1, 0.5f, 1});      // NaN
  add({0, 0, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}, {1, 1, 0.5f, 1});  // collinear
  add({5, 5, 0.5f, 1}, {5, 6, 0.5f, 1}, {6, 5, 0.5f, 1});        // outside the viewport
  add({-1, -1, 0.1f, 1}, {-1, 1, 0.1f, 1}, {1, -1, 2, 1});       // crosses the far plane
  RasterState state = StateFor(64, 64);
  state.cull = CullMode::kBack;
  const RenderResult r = RenderTiled(scene, state, 64, 64, 1, true);
  EXPECT_EQ(r.setup.primitives_in, 7u);
  EXPECT_EQ(r.setup.face_culled, 1u);
  EXPECT_EQ(r.setup.clipped_away, 1u);
  EXPECT_EQ(r.setup.non_finite, 1u);
  EXPECT_EQ(r.setup.degenerate, 1u);
  EXPECT_EQ(r.setup.outside_clip_rect, 1u);
  EXPECT_EQ(r.setup.clipped, 1u);
}

TEST(TilesTest, HostileGeometryNeverWritesOutsideTheClipRectangle) {
  std::mt19937 rng(2024);
  const float specials[] = {NAN,    INFINITY, -INFINITY, 1e38f, -1e38f,
                            1e-38f, 0,        -0.0f,     3e9f,  1e-30f};
  for (int iteration = 0; iteration < 40; ++iteration) {
    Scene scene = RandomScene(static_cast<uint32_t>(iteration), 60, 1e6f);
    for (ClipVertex& v : scene.vertices) {
      for (float& c : v.position) {
        if (rng() % 4 == 0) c = specials[rng() % 10];
      }
    }
    RasterState state = StateFor(96, 80);
    state.scissor = PixelRect{10, 5, 90, 70};
    if (iteration % 5 == 0) state.viewport = Viewport{20, 20, 0, 30, 0, 1};  // zero area
    if (iteration % 5 == 1) state.viewport = Viewport{-1e5f, 1e5f, 3e5f, -2e5f, 0, 1};
    if (iteration % 5 == 2) state.viewport = Viewport{50, 50, 1e-3f, 1e-3f, 0, 1};
    const RenderResult r = RenderTiled(scene, state, 96, 80, 2, true);
    for (int32_t y = 0; y < 80; ++y) {
      for (int32_t x = 0; x < 96; ++x) {
        if (!state.scissor.Contains(x, y)) {
          ASSERT_EQ(r.image.depth[static_cast<size_t>(y * 96 + x)], 1.0);
        }
      }
    }
  }
}

TEST(TilesTest, GridCoversNegativeAndUnalignedAreas) {
  const TileGrid grid = MakeTileGrid(PixelRect{-70, 10, 130, 65});
  EXPECT_EQ(grid.tiles_x, 5);  // tiles at -128, -64, 0, 64, 128
  EXPECT_EQ(grid.tiles_y, 2);  // tiles 0, 64
  uint64_t pixels = 0;
  for (uint32_t t = 0; t < grid.Count(); ++t) {
    const PixelRect r = grid.Tile(t);
    pixels += static_cast<uint64_t>(r.x1 - r.x0) * static_cast<uint64_t>(r.y1 - r.y0);
  }
  EXPECT_EQ(pixels, 200u * 55u);
  EXPECT_EQ(MakeTileGrid(PixelRect{}).Count(), 0u);
}

}  // namespace
}  // namespace vksim::graphics
