// Stencil, depth bounds, depth bias and depth clamp, against the spec's text written out in the
// tests and in reference_draw.h: every stencil op under every compare op with compare and write
// masks, front and back state chosen by facing; whole draws on S8_UINT, D24_UNORM_S8_UINT and
// D32_SFLOAT_S8_UINT compared sample for sample with the reference; the depth bounds test on the
// stored value; the depth bias formula (constant, slope, clamp) and its effect in a draw; depth
// clamp.
#include <gtest/gtest.h>

#include <random>

#include "graphics/depth_bias.h"
#include "graphics/fragment_tests.h"
#include "graphics/stencil.h"
#include "tests/graphics/reference_draw.h"

namespace vksim::graphics {
namespace {

using reference::Attachment;

constexpr StencilOp kAllOps[] = {StencilOp::kKeep,          StencilOp::kZero,
                                 StencilOp::kReplace,       StencilOp::kIncrementAndClamp,
                                 StencilOp::kDecrementAndClamp, StencilOp::kInvert,
                                 StencilOp::kIncrementAndWrap, StencilOp::kDecrementAndWrap};
constexpr CompareOp kAllCompares[] = {CompareOp::kNever,   CompareOp::kLess,
                                      CompareOp::kEqual,   CompareOp::kLessOrEqual,
                                      CompareOp::kGreater, CompareOp::kNotEqual,
                                      CompareOp::kGreaterOrEqual, CompareOp::kAlways};

TEST(StencilTest, EveryOpUnderEveryCompareWithMasks) {
  const uint8_t stored_values[] = {0, 1, 0x7F, 0x80, 0xAA, 0xFE, 0xFF};
  const uint32_t references[] = {0, 0x55, 0xFF, 0x1AA};  // the API's 32 bits: low 8 count
  const uint32_t masks[] = {0xFF, 0x0F, 0xF0, 0};
  int checked = 0;
  for (CompareOp compare : kAllCompares) {
    for (StencilOp op : kAllOps) {
      for (uint32_t ref : references) {
        for (uint32_t compare_mask : masks) {
          for (uint32_t write_mask : masks) {
            StencilFaceState face;
            face.compare_op = compare;
            face.compare_mask = compare_mask;
            face.write_mask = write_mask;
            face.reference = ref;
            for (uint8_t s : stored_values) {
              const bool want = reference::CompareRef(compare, ref & compare_mask & 0xFF,
                                                      s & compare_mask & 0xFF);
              EXPECT_EQ(StencilTestPasses(face, s), want);
              const uint8_t value = reference::StencilOpRef(op, s, static_cast<uint8_t>(ref));
              const uint8_t wm = static_cast<uint8_t>(write_mask);
              EXPECT_EQ(StencilAfter(face, op, s), static_cast<uint8_t>((s & ~wm) | (value & wm)));
              ++checked;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 8 * 8 * 4 * 4 * 4 * 7);
  // The clamps and wraps at the ends of the 8-bit range.
  EXPECT_EQ(ApplyStencilOp(StencilOp::kIncrementAndClamp, 255, 0), 255);
  EXPECT_EQ(ApplyStencilOp(StencilOp::kIncrementAndWrap, 255, 0), 0);
  EXPECT_EQ(ApplyStencilOp(StencilOp::kDecrementAndClamp, 0, 0), 0);
  EXPECT_EQ(ApplyStencilOp(StencilOp::kDecrementAndWrap, 0, 0), 255);
}

TEST(StencilTest, FailuresKeepValueOnlyWhenBothFailureOpsKeepOrNothingIsWritten) {
  StencilState state;
  EXPECT_TRUE(StencilFailuresKeepValue(state));  // disabled
  state.test_enable = true;
  EXPECT_TRUE(StencilFailuresKeepValue(state));
  state.back.depth_fail_op = StencilOp::kIncrementAndWrap;
  EXPECT_FALSE(StencilFailuresKeepValue(state));
  state.back.write_mask = 0;
  EXPECT_TRUE(StencilFailuresKeepValue(state));
  state.front.fail_op = StencilOp::kZero;
  EXPECT_FALSE(StencilFailuresKeepValue(state));
}

TEST(DepthBoundsTest, TheStoredValueDecidesAndNothingIsWritten) {
  Attachment ds(FormatId::kD32_SFLOAT_S8_UINT, 2, 1);
  DepthTarget depth{ds.view, 0, {}};
  depth.state.test_enable = depth.state.write_enable = true;
  depth.state.compare_op = CompareOp::kAlways;
  depth.state.bounds_test_enable = true;
  depth.state.bounds_min = 0.25;
  depth.state.bounds_max = 0.5;
  StencilTarget stencil{ds.view, 0, {}};
  stencil.state.test_enable = true;
  stencil.state.front.pass_op = stencil.state.front.fail_op = StencilOp::kReplace;
  stencil.state.front.reference = 7;
  const DepthRepresentation rep = DepthRepresentationOf(*ds.view.format);
  FragmentTestCounters counters;
  // Stored depth 0 (outside the bounds): the sample is dropped, stencil and depth untouched,
  // whatever the fragment's own depth (0.3, inside the bounds).
  EXPECT_FALSE(TestSample(&depth, &stencil, rep, 0, 0, 0, 0.3, true, counters).pass);
  EXPECT_EQ(reference::StencilBytes(ds, 0, 0, 0), 0);
  EXPECT_EQ(reference::DepthBytes(ds, 0, 0, 0), 0.0);
  EXPECT_EQ(counters.depth_bounds_failed, 1u);
  // Stored 0.25 (inclusive bound) passes even though the fragment (0.9) is outside.
  const float quarter = 0.25f;
  std::memcpy(ds.bytes.data() + ds.view.format->texel_bytes, &quarter, 4);
  EXPECT_TRUE(TestSample(&depth, &stencil, rep, 1, 0, 0, 0.9, true, counters).pass);
  EXPECT_EQ(reference::StencilBytes(ds, 1, 0, 0), 7);
  EXPECT_FLOAT_EQ(static_cast<float>(reference::DepthBytes(ds, 1, 0, 0)), 0.9f);
}

// Random flat-depth triangles on a small target, some front- and some back-facing.
std::vector<reference::Triangle> RandomTriangles(uint32_t seed, size_t count, int32_t size) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coord(-8 * 256, (size + 8) * 256);
  const double depths[] = {0.25, 0.5, 0.75};
  std::vector<reference::Triangle> triangles;
  for (size_t i = 0; i < count; ++i) {
    reference::Triangle t;
    for (auto& p : t.xy) p = {coord(rng) / 256.0, coord(rng) / 256.0};
    const double z = depths[rng() % 3];
    t.z = {z, z, z};
    t.color = static_cast<uint32_t>(rng()) | 0xFF000000u;
    triangles.push_back(t);
  }
  return triangles;
}

StencilFaceState RandomFace(std::mt19937& rng) {
  StencilFaceState f;
  f.fail_op = kAllOps[rng() % 8];
  f.pass_op = kAllOps[rng() % 8];
  f.depth_fail_op = kAllOps[rng() % 8];
  f.compare_op = kAllCompares[rng() % 8];
  f.compare_mask = rng() % 2 ? 0xFF : static_cast<uint32_t>(rng() & 0xFF);
  f.write_mask = rng() % 2 ? 0xFF : static_cast<uint32_t>(rng() & 0xFF);
  f.reference = static_cast<uint32_t>(rng() & 0xFF);
  return f;
}

struct DrawCase {
  FormatId depth_stencil;
  bool depth_test;
};

class StencilDrawTest : public testing::TestWithParam<DrawCase> {};

TEST_P(StencilDrawTest, MatchesTheReferenceSampleForSample) {
  const DrawCase c = GetParam();
  constexpr int32_t kSize = 70;  // two tiles across
  const FormatInfo& format = LookUpFormat(c.depth_stencil);
  int mismatches = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed * 77);
    const auto triangles = RandomTriangles(seed, 40, kSize);
    reference::State state;
    state.has_stencil = true;
    state.stencil.test_enable = true;
    state.stencil.front = RandomFace(rng);
    state.stencil.back = RandomFace(rng);
    state.has_depth = format.has_depth() && c.depth_test;
    state.depth_unorm_bits = c.depth_stencil == FormatId::kD24_UNORM_S8_UINT ? 24 : 0;
    state.depth.test_enable = state.has_depth;
    state.depth.write_enable = rng() % 4 != 0;
    state.depth.compare_op = kAllCompares[rng() % 8];
    reference::Image ref{kSize, kSize, 1, {}, {}, {}};
    ref.depth.assign(kSize * kSize, 1.0);
    ref.stencil.assign(kSize * kSize, 0);
    ref.color.assign(kSize * kSize, 0);
    // A stencil pattern to start from, the same in both.
    Attachment ds(c.depth_stencil, kSize, kSize);
    Attachment color(FormatId::kR8G8B8A8_UNORM, kSize, kSize);
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const uint8_t s = static_cast<uint8_t>((x * 7 + y * 3) & 0xFF);
        ref.stencil[ref.At(static_cast<int32_t>(x), static_cast<int32_t>(y), 0)] = s;
        Texel t;
        t.i[0] = s;
        t.f[0] = 1.0;
        WriteTexel(ds.view, x, y, 0, kAspectStencil, t);
        if (format.has_depth()) WriteTexel(ds.view, x, y, 0, kAspectDepth, t);
      }
    }
    reference::Draw(state, triangles, ref);

    const reference::Geometry g = reference::MakeGeometry(triangles, kSize, kSize);
    DrawInput input = reference::MakeInput(g, kSize, kSize);
    input.fragment_shader.may_discard = false;
    input.fragment_shader.has_side_effects = false;
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    if (format.has_depth()) targets.depth = DepthTarget{ds.view, 0, state.depth};
    targets.stencil = StencilTarget{ds.view, 0, state.stencil};
    reference::FlatColorStage stage;
    for (bool skips : {true, false}) {
      Attachment ds_copy = ds;
      ds_copy.view.data = ds_copy.bytes.data();
      Attachment color_copy(FormatId::kR8G8B8A8_UNORM, kSize, kSize);
      targets.color[0].view = color_copy.view;
      if (targets.depth) targets.depth->view = ds_copy.view;
      targets.stencil->view = ds_copy.view;
      DrawCounters counters;
      ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{1, skips}, counters));
      for (int32_t y = 0; y < kSize; ++y) {
        for (int32_t x = 0; x < kSize; ++x) {
          const size_t at = ref.At(x, y, 0);
          const uint32_t ux = static_cast<uint32_t>(x), uy = static_cast<uint32_t>(y);
          if (reference::StencilBytes(ds_copy, ux, uy, 0) != ref.stencil[at] ||
              reference::ColorBytes(color_copy, ux, uy, 0) != ref.color[at] ||
              (state.has_depth && reference::DepthBytes(ds_copy, ux, uy, 0) != ref.depth[at])) {
            if (++mismatches < 5) {
              ADD_FAILURE() << format.name << " seed " << seed << " skips " << skips << " at (" << x
                            << ", " << y << "): stencil " << int(reference::StencilBytes(ds_copy, ux, uy, 0))
                            << " want " << int(ref.stencil[at]) << ", color "
                            << reference::ColorBytes(color_copy, ux, uy, 0) << " want " << ref.color[at];
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, StencilDrawTest,
                         testing::Values(DrawCase{FormatId::kS8_UINT, false},
                                         DrawCase{FormatId::kD24_UNORM_S8_UINT, true},
                                         DrawCase{FormatId::kD24_UNORM_S8_UINT, false},
                                         DrawCase{FormatId::kD32_SFLOAT_S8_UINT, true}),
                         [](const testing::TestParamInfo<DrawCase>& param_info) {
                           return std::string(LookUpFormat(param_info.param.depth_stencil).name) +
                                  (param_info.param.depth_test ? "_depth" : "_stencil_only");
                         });

TEST(DepthBiasTest, TheSpecFormula) {
  const DepthRepresentation d24{false, 24}, d16{false, 16}, d32f{true, 0};
  EXPECT_EQ(MinimumResolvableDifference(d24, 0.5), std::ldexp(1.0, -24));
  EXPECT_EQ(MinimumResolvableDifference(d16, 0.5), std::ldexp(1.0, -16));
  // Float: 2^(e - 23), e the exponent of the largest |z|: 0.5 = 1.0 * 2^-1, 0.75 = 1.5 * 2^-1.
  EXPECT_EQ(MinimumResolvableDifference(d32f, 0.75), std::ldexp(1.0, -24));
  EXPECT_EQ(MinimumResolvableDifference(d32f, 0.2), std::ldexp(1.0, -3 - 23));
  DepthBiasState bias;
  EXPECT_EQ(DepthBiasOffset(bias, d24, 1.0, 0.5), 0.0);  // disabled
  bias.enable = true;
  bias.constant_factor = 3;
  bias.slope_factor = 0.5;
  EXPECT_EQ(DepthBiasOffset(bias, d24, 0.01, 0.5), 0.01 * 0.5 + 3 * std::ldexp(1.0, -24));
  bias.clamp = 0.001;
  EXPECT_EQ(DepthBiasOffset(bias, d24, 0.01, 0.5), 0.001);
  bias.clamp = -0.001;
  bias.constant_factor = -1000000;
  EXPECT_EQ(DepthBiasOffset(bias, d24, 0, 0.5), -0.001);
  bias.clamp = 0;
  EXPECT_EQ(DepthBiasOffset(bias, d24, 0, 0.5), -1000000 * std::ldexp(1.0, -24));
  bias.slope_factor = std::numeric_limits<double>::infinity();
  EXPECT_EQ(DepthBiasOffset(bias, d24, 1, 0.5), 0.0);  // non-finite: no bias rather than NaN
}

TEST(DepthBiasTest, SlopeOfAPlane) {
  // z = 0.1 + 0.01 * x + 0.03 * y (window pixels): m = max(|0.01|, |0.03|).
  SetupTriangle setup;
  auto z_at = [](double x, double y) { return 0.1 + 0.01 * x + 0.03 * y; };
  const std::array<WindowVertex, 3> v{WindowVertex{1, 1, z_at(1, 1), 1}, WindowVertex{9, 2, z_at(9, 2), 1},
                                      WindowVertex{3, 7, z_at(3, 7), 1}};
  ASSERT_EQ(SetupTriangleFromWindow(v, CullMode::kNone, FrontFace::kCounterClockwise,
                                    PixelRect{0, 0, 16, 16}, setup),
            SetupOutcome::kVisible);
  TriangleInterpolants interpolants;
  for (size_t i = 0; i < 3; ++i) interpolants.z[i] = v[i].z;
  EXPECT_NEAR(MaxDepthSlope(setup, interpolants), 0.03, 1e-12);
}

TEST(DepthBiasTest, ConstantBiasLetsACoplanarTriangleWinOnD24) {
  // Two identical flat triangles at z = 0.5 with LESS: the second fails unless its bias pulls it
  // forward by at least one D24 step (r = 2^-24; -1.0 * r).
  constexpr int32_t kSize = 16;
  reference::Triangle t;
  t.xy = {{{0, 0}, {16, 0}, {0, 16}}};
  const reference::Geometry g = reference::MakeGeometry({t}, kSize, kSize);
  for (double constant : {0.0, -1.0, -3.0, 2.0}) {
    Attachment ds(FormatId::kD24_UNORM_S8_UINT, kSize, kSize);
    Attachment color(FormatId::kR8G8B8A8_UNORM, kSize, kSize);
    // Pre-fill depth with the unbiased triangle's quantized depth (0.5 on D24).
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        Texel d;
        d.f[0] = 0.5;
        WriteTexel(ds.view, x, y, 0, kAspectDepth, d);
      }
    }
    DrawInput input = reference::MakeInput(g, kSize, kSize);
    input.depth_bias.enable = true;
    input.depth_bias.constant_factor = constant;
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    DepthState state;
    state.test_enable = state.write_enable = true;
    state.compare_op = CompareOp::kLess;
    targets.depth = DepthTarget{ds.view, 0, state};
    reference::FlatColorStage stage;
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    reference::State rs;
    rs.has_depth = true;
    rs.depth_unorm_bits = 24;
    rs.depth = state;
    const double want_depth = reference::QuantizeDepth(rs, 0.5 + constant * std::ldexp(1.0, -24));
    const bool wins = want_depth < reference::QuantizeDepth(rs, 0.5);
    EXPECT_EQ(reference::ColorBytes(color, 2, 2, 0), wins ? t.color : 0u) << constant;
    EXPECT_EQ(reference::DepthBytes(ds, 2, 2, 0), wins ? want_depth : reference::QuantizeDepth(rs, 0.5))
        << constant;
  }
}

TEST(DepthClampTest, ClampsToTheViewportRangeBeforeTheTest) {
  constexpr int32_t kSize = 8;
  reference::Triangle t;
  t.xy = {{{0, 0}, {8, 0}, {0, 8}}};
  t.z = {0.9, 0.9, 0.9};
  const reference::Geometry g = reference::MakeGeometry({t}, kSize, kSize);
  for (bool clamp : {false, true}) {
    Attachment depth(FormatId::kD32_SFLOAT, kSize, kSize);
    Attachment color(FormatId::kR8G8B8A8_UNORM, kSize, kSize);
    DrawInput input = reference::MakeInput(g, kSize, kSize);
    input.raster.viewport.min_depth = 0.2f;
    input.raster.viewport.max_depth = 0.6f;
    input.raster.depth_clip = !clamp;
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    DepthState state;
    state.test_enable = state.write_enable = true;
    state.compare_op = CompareOp::kAlways;
    state.clamp_enable = clamp;
    state.range_min = 0.2f;
    state.range_max = 0.6f;
    targets.depth = DepthTarget{depth.view, 0, state};
    reference::FlatColorStage stage;
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    // z_f = 0.2 + 0.4 * 0.9 = 0.56: inside the range, so clamping changes nothing here...
    EXPECT_FLOAT_EQ(static_cast<float>(reference::DepthBytes(depth, 1, 1, 0)), 0.2f + 0.4f * 0.9f);
  }
  // ... while a FragDepth beyond the range is clamped only with depth clamp on.
  class FarDepthStage : public reference::FlatColorStage {
   public:
    bool Shade(FragmentBatch& batch) override {
      for (float& d : batch.frag_depth) d = 0.95f;
      return reference::FlatColorStage::Shade(batch);
    }
    bool WritesDepth() const override { return true; }
  };
  for (bool clamp : {false, true}) {
    Attachment depth(FormatId::kD32_SFLOAT, kSize, kSize);
    DrawInput input = reference::MakeInput(g, kSize, kSize);
    DrawTargets targets;
    DepthState state;
    state.test_enable = state.write_enable = true;
    state.compare_op = CompareOp::kAlways;
    state.clamp_enable = clamp;
    state.range_min = 0.2f;
    state.range_max = 0.6f;
    targets.depth = DepthTarget{depth.view, 0, state};
    FarDepthStage stage;
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    EXPECT_FLOAT_EQ(static_cast<float>(reference::DepthBytes(depth, 1, 1, 0)), clamp ? 0.6f : 0.95f);
  }
}

}  // namespace
}  // namespace vksim::graphics
