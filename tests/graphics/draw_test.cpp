// Draw tests: RasterizeDraw with CPU fragment stages into real attachments (R8G8B8A8_UNORM color,
// D32_SFLOAT depth). Bit-identical with 1, 2 and 8 threads and with whole-tile skips off;
// quads come as 2x2 blocks with helper lanes for uncovered pixels (derivatives are lane
// differences); discarded lanes and failed depth tests write nothing; FragDepth replaces the
// interpolated depth; flat varyings come from the provoking vertex; every covered pixel of a
// fullscreen pair is written exactly once.
#include "graphics/draw.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>

#include <tbb/global_control.h>

namespace vksim::graphics {
namespace {

struct Attachment {
  std::vector<std::byte> bytes;
  SubresourceView view;
  Attachment(FormatId format, uint32_t w, uint32_t h) {
    view.format = &LookUpFormat(format);
    view.width = w;
    view.height = h;
    view.depth = 1;
    view.row_pitch = w * view.format->texel_bytes;
    view.slice_pitch = view.row_pitch * h;
    bytes.resize(view.slice_pitch);
    view.data = bytes.data();
  }
};

// Writes the interpolated varyings 0-3 as the color; optionally discards lanes whose varying 0
// is above a threshold, or writes FragDepth = varying 1.
class VaryingColorStage : public FragmentStage {
 public:
  float discard_above = 2;
  bool write_depth = false;
  std::atomic<uint64_t> bad_quads{0};

  bool Shade(FragmentBatch& batch) override {
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      const uint32_t* v = batch.varyings.data() + size_t{lane} * batch.varying_count;
      for (uint32_t c = 0; c < 4; ++c) batch.color[lane * batch.color_count][c] = v[c];
      if (std::bit_cast<float>(v[0]) > discard_above) batch.kept &= ~(1u << lane);
      batch.frag_depth[lane] = std::bit_cast<float>(v[1]);
    }
    for (uint32_t q = 0; q < batch.quad_count; ++q) {
      const FragmentLane* l = &batch.lane[4 * q];
      const bool quad_shape = l[1].frag_coord[0] - l[0].frag_coord[0] == 1 &&
                              l[2].frag_coord[1] - l[0].frag_coord[1] == 1 &&
                              l[3].frag_coord[0] == l[1].frag_coord[0] &&
                              l[3].frag_coord[1] == l[2].frag_coord[1];
      bool helpers_right = true;
      for (uint32_t p = 0; p < 4; ++p)
        helpers_right &= l[p].helper == !((batch.quad[q].coverage >> p) & 1);
      if (!quad_shape || !helpers_right || (batch.quad[q].x & 1) || (batch.quad[q].y & 1))
        ++bad_quads;
    }
    return true;
  }
  bool WritesDepth() const override { return write_depth; }
};

struct Scene {
  std::vector<ClipVertex> vertices;
  std::vector<uint32_t> words;  // 4 color floats + 1 flat id per vertex
  std::vector<Primitive> primitives;
};

Scene RandomScene(uint32_t seed, size_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-1.2f, 1.2f), z(0, 1), w(0.5f, 2), c(0, 1);
  Scene s;
  for (size_t i = 0; i < 3 * count; ++i) {
    const float cw = w(rng);
    ClipVertex v;
    v.position = {xy(rng) * cw, xy(rng) * cw, z(rng) * cw, cw};
    s.vertices.push_back(v);
    for (int k = 0; k < 4; ++k) s.words.push_back(std::bit_cast<uint32_t>(c(rng)));
    s.words.push_back(static_cast<uint32_t>(i));
  }
  std::vector<uint32_t> stream(s.vertices.size());
  for (uint32_t i = 0; i < stream.size(); ++i) stream[i] = i;
  AssemblePrimitives(Topology::kTriangleList, ProvokingVertexMode::kFirst, stream, s.primitives);
  return s;
}

const std::vector<VaryingSource> kColorVaryings{{0, InterpolationMode::kSmooth},
                                                {1, InterpolationMode::kSmooth},
                                                {2, InterpolationMode::kNoPerspective},
                                                {3, InterpolationMode::kSmooth}};

struct Rendered {
  Attachment color{FormatId::kR8G8B8A8_UNORM, 0, 0};
  Attachment depth{FormatId::kD32_SFLOAT, 0, 0};
  DrawCounters counters;
};

Rendered Render(const Scene& scene, int32_t w, int32_t h, FragmentStage& stage, DrawOptions options,
                const std::vector<VaryingSource>& varyings = kColorVaryings) {
  Rendered r{
      Attachment(FormatId::kR8G8B8A8_UNORM, static_cast<uint32_t>(w), static_cast<uint32_t>(h)),
      Attachment(FormatId::kD32_SFLOAT, static_cast<uint32_t>(w), static_cast<uint32_t>(h)),
      {}};
  std::vector<float> ones(static_cast<size_t>(w * h), 1.0f);
  std::memcpy(r.depth.bytes.data(), ones.data(), ones.size() * sizeof(float));
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, static_cast<float>(w), static_cast<float>(h), 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, w, h};
  input.vertices = scene.vertices;
  input.vertex_words = scene.words;
  input.words_per_vertex = 5;
  input.primitives = scene.primitives;
  input.varyings = varyings;
  DrawTargets targets;
  ColorTarget color;
  color.view = r.color.view;
  targets.color.push_back(color);
  DepthTarget depth;
  depth.view = r.depth.view;
  depth.state.test_enable = depth.state.write_enable = true;
  depth.state.compare_op = CompareOp::kLessOrEqual;
  targets.depth = depth;
  EXPECT_TRUE(RasterizeDraw(input, targets, stage, options, r.counters));
  return r;
}

TEST(DrawTest, BitIdenticalForAnyThreadCountAndSkips) {
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, 8);
  const Scene scene = RandomScene(8, 400);
  VaryingColorStage stage;
  const Rendered one = Render(scene, 190, 130, stage, DrawOptions{1, true});
  EXPECT_GT(one.counters.fragment_invocations, 20000u);
  EXPECT_GT(one.counters.depth_failed, 1000u);
  EXPECT_GT(one.counters.helper_invocations, 0u);
  for (uint32_t threads : {2u, 8u}) {
    for (bool skips : {true, false}) {
      const Rendered other = Render(scene, 190, 130, stage, DrawOptions{threads, skips});
      EXPECT_EQ(one.color.bytes, other.color.bytes) << threads << " " << skips;
      EXPECT_EQ(one.depth.bytes, other.depth.bytes) << threads << " " << skips;
      EXPECT_EQ(one.counters.fragment_invocations, other.counters.fragment_invocations);
    }
  }
  EXPECT_EQ(stage.bad_quads.load(), 0u);
}

TEST(DrawTest, DiscardAndFragDepth) {
  // A fullscreen quad of two triangles with varying 0 from 0 (left) to 1 (right).
  Scene scene;
  const float corners[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (const auto& c : corners) {
    ClipVertex v;
    v.position = {c[0], c[1], 0.5f, 1};
    scene.vertices.push_back(v);
    const float red = (c[0] + 1) / 2;
    for (float word : {red, 0.25f, 0.0f, 1.0f})
      scene.words.push_back(std::bit_cast<uint32_t>(word));
    scene.words.push_back(0);
  }
  AssemblePrimitives(Topology::kTriangleStrip, ProvokingVertexMode::kFirst,
                     std::vector<uint32_t>{0, 1, 2, 3}, scene.primitives);
  VaryingColorStage stage;
  stage.discard_above = 0.5f;
  const Rendered r = Render(scene, 64, 64, stage, DrawOptions{});
  EXPECT_EQ(r.counters.fragment_invocations, 64u * 64u);  // every pixel once: no double hits
  EXPECT_EQ(r.counters.discarded, 32u * 64u);
  for (uint32_t x = 0; x < 64; ++x) {
    const std::byte* texel = r.color.bytes.data() + x * 4;
    const float depth = *reinterpret_cast<const float*>(r.depth.bytes.data() + x * 4);
    if (x < 32) {
      EXPECT_EQ(static_cast<int>(texel[3]), 255) << x;  // written
      EXPECT_EQ(depth, 0.5f);
    } else {
      EXPECT_EQ(static_cast<int>(texel[3]), 0) << x;  // discarded
      EXPECT_EQ(depth, 1.0f);
    }
  }
  // FragDepth = varying 1 = 0.25 replaces the interpolated 0.5.
  VaryingColorStage depth_stage;
  depth_stage.write_depth = true;
  const Rendered d = Render(scene, 16, 16, depth_stage, DrawOptions{});
  EXPECT_EQ(*reinterpret_cast<const float*>(d.depth.bytes.data()), 0.25f);
}

TEST(DrawTest, FlatVaryingsComeFromTheProvokingVertex) {
  const Scene scene = RandomScene(3, 30);
  class FlatStage : public FragmentStage {
   public:
    const Scene* scene = nullptr;
    std::atomic<uint64_t> wrong{0};
    bool Shade(FragmentBatch& batch) override {
      for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
        const RasterTriangle& t = *batch.triangle[lane / 4];
        if (batch.varyings[lane] != t.vertex[t.provoking]) ++wrong;
        if (t.vertex[t.provoking] != 3 * t.primitive_id) ++wrong;
      }
      return true;
    }
    bool WritesDepth() const override { return false; }
  } stage;
  stage.scene = &scene;
  const Rendered r = Render(scene, 64, 64, stage, DrawOptions{}, {{4, InterpolationMode::kFlat}});
  EXPECT_GT(r.counters.fragment_invocations, 0u);
  EXPECT_EQ(stage.wrong.load(), 0u);
}

TEST(DrawTest, AFaultStopsTheDraw) {
  class FaultingStage : public FragmentStage {
   public:
    bool Shade(FragmentBatch&) override { return false; }
    bool WritesDepth() const override { return false; }
  } stage;
  const Scene scene = RandomScene(4, 10);
  Attachment color(FormatId::kR8G8B8A8_UNORM, 32, 32);
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, 32, 32, 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, 32, 32};
  input.vertices = scene.vertices;
  input.vertex_words = scene.words;
  input.words_per_vertex = 5;
  input.primitives = scene.primitives;
  DrawTargets targets;
  targets.color.push_back(ColorTarget{color.view, 0, {}});
  DrawCounters counters;
  EXPECT_FALSE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
  for (std::byte b : color.bytes) ASSERT_EQ(static_cast<int>(b), 0);
}

}  // namespace
}  // namespace vksim::graphics
