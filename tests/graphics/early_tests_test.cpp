// Early fragment tests and hierarchical depth: the images (color, depth, stencil) are
// bit-identical with every skip on and off and with 1, 2 and 8 threads, for shaders that allow
// inferred early tests, shaders that discard (late tests, hierarchical depth still allowed),
// shaders that write FragDepth (neither), stencil states whose failures write (no hierarchical
// depth) and 4 samples; the counters show the skips happening only when they are allowed; a
// shader that declares EarlyFragmentTests and discards still writes depth and stencil for the
// discarded fragments (the spec's early tests happen before the shader), and its FragDepth is
// ignored.
#include <gtest/gtest.h>

#include <random>

#include <tbb/global_control.h>

#include "tests/graphics/reference_draw.h"

namespace vksim::graphics {
namespace {

using reference::Attachment;

// Color = varyings 0-3; discards lanes whose varying 0 exceeds `discard_above`; FragDepth =
// varying 1 when `write_depth`.
class ColorStage : public FragmentStage {
 public:
  float discard_above = 2;
  bool write_depth = false;
  bool Shade(FragmentBatch& batch) override {
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      const uint32_t* v = batch.varyings.data() + size_t{lane} * batch.varying_count;
      for (uint32_t c = 0; c < 4; ++c) batch.color[size_t{lane} * batch.color_count][c] = v[c];
      if (std::bit_cast<float>(v[0]) > discard_above) batch.kept &= ~(1u << lane);
      batch.frag_depth[lane] = std::bit_cast<float>(v[1]);
    }
    return true;
  }
  bool WritesDepth() const override { return write_depth; }
};

struct Scene {
  std::vector<ClipVertex> vertices;
  std::vector<uint32_t> words;
  std::vector<Primitive> primitives;
};

// Large triangles from near to far (so later ones are mostly hidden), then random small ones.
Scene FrontToBackScene(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-1.3f, 1.3f), c(0, 1), w(0.5f, 2);
  Scene s;
  auto vertex = [&](float x, float y, float z) {
    const float cw = w(rng);
    ClipVertex v;
    v.position = {x * cw, y * cw, z * cw, cw};
    s.vertices.push_back(v);
    for (int k = 0; k < 4; ++k) s.words.push_back(std::bit_cast<uint32_t>(c(rng)));
  };
  for (int i = 0; i < 60; ++i) {
    const float z = 0.1f + 0.013f * static_cast<float>(i);
    vertex(xy(rng), xy(rng), z);
    vertex(xy(rng), xy(rng), z + 0.05f);
    vertex(xy(rng), xy(rng), z);
  }
  for (int i = 0; i < 200; ++i) {
    const float x = xy(rng), y = xy(rng), z = c(rng);
    vertex(x, y, z);
    vertex(x + 0.2f, y + 0.05f, c(rng));
    vertex(x + 0.05f, y + 0.25f, z);
  }
  std::vector<uint32_t> stream(s.vertices.size());
  for (uint32_t i = 0; i < stream.size(); ++i) stream[i] = i;
  AssemblePrimitives(Topology::kTriangleList, ProvokingVertexMode::kFirst, stream, s.primitives);
  return s;
}

const std::vector<VaryingSource> kVaryings{{0, InterpolationMode::kSmooth},
                                           {1, InterpolationMode::kSmooth},
                                           {2, InterpolationMode::kNoPerspective},
                                           {3, InterpolationMode::kSmooth}};

struct Variant {
  const char* name;
  FragmentShaderInfo shader;
  bool write_depth = false;
  float discard_above = 2;
  bool stencil_writes_on_failure = false;
  uint32_t samples = 1;
  CompareOp compare = CompareOp::kLess;
};

struct Result {
  std::vector<std::byte> color, depth_stencil;
  DrawCounters counters;
};

constexpr int32_t kWidth = 150, kHeight = 140;

Result Render(const Scene& scene, const Variant& v, uint32_t threads, bool skips) {
  Attachment color(FormatId::kR8G8B8A8_UNORM, kWidth, kHeight, v.samples);
  Attachment ds(FormatId::kD24_UNORM_S8_UINT, kWidth, kHeight, v.samples);
  for (uint32_t s = 0; s < v.samples; ++s) {
    for (uint32_t y = 0; y < kHeight; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) {
        Texel t;
        t.f[0] = v.compare == CompareOp::kGreater ? 0.0 : 1.0;
        t.i[0] = (x / 5 + y / 7) & 3;
        WriteTexel(SamplePlane(ds.view, s), x, y, 0, kAspectDepth, t);
        WriteTexel(SamplePlane(ds.view, s), x, y, 0, kAspectStencil, t);
      }
    }
  }
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, kWidth, kHeight, 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, kWidth, kHeight};
  input.vertices = scene.vertices;
  input.vertex_words = scene.words;
  input.words_per_vertex = 4;
  input.primitives = scene.primitives;
  input.varyings = kVaryings;
  input.fragment_shader = v.shader;
  input.multisample.samples = v.samples;
  DrawTargets targets;
  targets.color.push_back(ColorTarget{color.view, 0, {}});
  DepthState depth;
  depth.test_enable = depth.write_enable = true;
  depth.compare_op = v.compare;
  targets.depth = DepthTarget{ds.view, 0, depth};
  StencilState stencil;
  stencil.test_enable = true;
  for (StencilFaceState* f : {&stencil.front, &stencil.back}) {
    f->compare_op = CompareOp::kNotEqual;
    f->reference = 3;
    f->pass_op = StencilOp::kIncrementAndWrap;
    f->fail_op = StencilOp::kKeep;
    f->depth_fail_op = v.stencil_writes_on_failure ? StencilOp::kInvert : StencilOp::kKeep;
  }
  stencil.back.pass_op = StencilOp::kDecrementAndClamp;
  targets.stencil = StencilTarget{ds.view, 0, stencil};
  ColorStage stage;
  stage.write_depth = v.write_depth;
  stage.discard_above = v.discard_above;
  Result r;
  EXPECT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{threads, skips}, r.counters));
  r.color = color.bytes;
  r.depth_stencil = ds.bytes;
  return r;
}

FragmentShaderInfo Info(bool early, bool discard, bool side_effects) {
  FragmentShaderInfo info;
  info.early_fragment_tests = early;
  info.may_discard = discard;
  info.has_side_effects = side_effects;
  return info;
}

TEST(EarlyTestsTest, SkipsNeverChangeTheImage) {
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, 8);
  const Scene scene = FrontToBackScene(5);
  const std::vector<Variant> variants{
      {"inferred_early", Info(false, false, false)},
      {"discards_late", Info(false, true, false), false, 0.6f},
      {"side_effects", Info(false, false, true)},
      {"frag_depth", Info(false, false, false), true},
      {"stencil_writes_on_depth_fail", Info(false, false, false), false, 2, true},
      {"declared_early_discards", Info(true, true, true), false, 0.6f},
      {"greater", Info(false, false, false), false, 2, false, 1, CompareOp::kGreater},
      {"msaa4_inferred", Info(false, false, false), false, 2, false, 4},
      {"msaa4_discards", Info(false, true, false), false, 0.6f, false, 4},
  };
  for (const Variant& v : variants) {
    const Result base = Render(scene, v, 1, false);
    EXPECT_GT(base.counters.fragment_invocations, 10000u) << v.name;
    EXPECT_EQ(base.counters.quads_hiz_rejected, 0u) << v.name;
    if (!v.shader.early_fragment_tests) {
      EXPECT_EQ(base.counters.early_tested_quads, 0u) << v.name;
    }
    for (uint32_t threads : {1u, 2u, 8u}) {
      for (bool skips : {false, true}) {
        const Result r = Render(scene, v, threads, skips);
        EXPECT_EQ(r.color, base.color) << v.name << " threads " << threads << " skips " << skips;
        EXPECT_EQ(r.depth_stencil, base.depth_stencil)
            << v.name << " threads " << threads << " skips " << skips;
        if (!skips) continue;
        const bool hiz_allowed = !v.write_depth && !v.shader.has_side_effects &&
                                 !v.stencil_writes_on_failure;
        const bool early = v.shader.early_fragment_tests ||
                           (!v.write_depth && !v.shader.may_discard && !v.shader.has_side_effects);
        if (hiz_allowed) {
          EXPECT_GT(r.counters.quads_hiz_rejected, 100u) << v.name;
        } else {
          EXPECT_EQ(r.counters.quads_hiz_rejected, 0u) << v.name;
        }
        EXPECT_EQ(r.counters.early_tested_quads > 0, early) << v.name;
        if ((early && !v.shader.early_fragment_tests) || hiz_allowed) {
          EXPECT_LT(r.counters.fragment_invocations, base.counters.fragment_invocations) << v.name;
        }
      }
    }
  }
}

TEST(EarlyTestsTest, DeclaredEarlyTestsWriteDepthForDiscardedFragmentsAndIgnoreFragDepth) {
  // One fullscreen pair at z = 0.5 whose shader discards everything and writes FragDepth 0.25.
  reference::Triangle a, b;
  a.xy = {{{0, 0}, {16, 0}, {0, 16}}};
  b.xy = {{{16, 0}, {16, 16}, {0, 16}}};
  const reference::Geometry g = reference::MakeGeometry({a, b}, 16, 16);
  class DiscardAllStage : public FragmentStage {
   public:
    bool Shade(FragmentBatch& batch) override {
      batch.kept = 0;
      batch.frag_depth.fill(0.25f);
      return true;
    }
    bool WritesDepth() const override { return true; }
  } stage;
  for (bool early : {false, true}) {
    Attachment ds(FormatId::kD32_SFLOAT_S8_UINT, 16, 16);
    for (uint32_t y = 0; y < 16; ++y) {
      for (uint32_t x = 0; x < 16; ++x) {
        Texel t;
        t.f[0] = 1.0;
        WriteTexel(ds.view, x, y, 0, kAspectDepth, t);
      }
    }
    DrawInput input = reference::MakeInput(g, 16, 16);
    input.fragment_shader = Info(early, true, false);
    DrawTargets targets;
    DepthState depth;
    depth.test_enable = depth.write_enable = true;
    depth.compare_op = CompareOp::kLess;
    targets.depth = DepthTarget{ds.view, 0, depth};
    StencilState stencil;
    stencil.test_enable = true;
    stencil.front.pass_op = stencil.back.pass_op = StencilOp::kReplace;
    stencil.front.reference = stencil.back.reference = 9;
    targets.stencil = StencilTarget{ds.view, 0, stencil};
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    EXPECT_EQ(counters.discarded, 256u);
    for (uint32_t y = 0; y < 16; ++y) {
      for (uint32_t x = 0; x < 16; ++x) {
        EXPECT_EQ(reference::DepthBytes(ds, x, y, 0), early ? 0.5 : 1.0) << x << "," << y;
        EXPECT_EQ(reference::StencilBytes(ds, x, y, 0), early ? 9 : 0) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace vksim::graphics
