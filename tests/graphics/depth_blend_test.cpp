// Depth and blend tests against the spec's formulas written out here independently: every
// compare op over a grid of values, depth writes only with the test enabled, unorm and float
// depth conversion, every blend factor with every op (including dual source, constants and
// SRC_ALPHA_SATURATE), fixed-point clamping, and color write masks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "graphics/blend.h"
#include "graphics/depth.h"

namespace vksim::graphics {
namespace {

TEST(DepthTest, EveryCompareOpFollowsItsDefinition) {
  // Spec table "Compare operation": the fragment's depth is the reference, the stored one the
  // test value.
  const std::vector<std::pair<CompareOp, std::function<bool(double, double)>>> ops{
      {CompareOp::kNever, [](double, double) { return false; }},
      {CompareOp::kLess, [](double r, double s) { return r < s; }},
      {CompareOp::kEqual, [](double r, double s) { return r == s; }},
      {CompareOp::kLessOrEqual, [](double r, double s) { return r <= s; }},
      {CompareOp::kGreater, [](double r, double s) { return r > s; }},
      {CompareOp::kNotEqual, [](double r, double s) { return r != s; }},
      {CompareOp::kGreaterOrEqual, [](double r, double s) { return r >= s; }},
      {CompareOp::kAlways, [](double, double) { return true; }},
  };
  const double values[] = {0, 0.25, 0.5, 0.5000001, 1};
  for (const auto& [op, expected] : ops) {
    for (bool write : {false, true}) {
      DepthState state;
      state.test_enable = true;
      state.write_enable = write;
      state.compare_op = op;
      for (double r : values) {
        for (double s : values) {
          const DepthOutcome outcome = DepthTest(state, r, s);
          EXPECT_EQ(outcome.pass, expected(r, s));
          EXPECT_EQ(outcome.write, write && expected(r, s));
        }
      }
    }
  }
}

TEST(DepthTest, DisabledTestPassesAndNeverWrites) {
  DepthState state;
  state.test_enable = false;
  state.write_enable = true;
  state.compare_op = CompareOp::kNever;
  const DepthOutcome outcome = DepthTest(state, 0.5, 0.1);
  EXPECT_TRUE(outcome.pass);
  EXPECT_FALSE(outcome.write);
}

TEST(DepthTest, ConversionToTheAttachment) {
  DepthState state;
  const DepthRepresentation d16{false, 16}, d24{false, 24}, d32f{true, 0};
  EXPECT_EQ(DepthToAttachment(state, d16, 0.5), std::round(0.5 * 65535) / 65535);
  EXPECT_EQ(DepthToAttachment(state, d24, 1.0 / 3), std::round(16777215.0 / 3) / 16777215);
  EXPECT_EQ(DepthToAttachment(state, d16, -0.5), 0);
  EXPECT_EQ(DepthToAttachment(state, d16, 1.5), 1);
  EXPECT_EQ(DepthToAttachment(state, d32f, 0.1), static_cast<double>(0.1f));
  EXPECT_EQ(DepthToAttachment(state, d32f, NAN), 0);
  state.clamp_enable = true;
  state.range_min = 0.25;
  state.range_max = 0.75;
  EXPECT_EQ(DepthToAttachment(state, d32f, 0.9), 0.75);
  EXPECT_EQ(DepthToAttachment(state, d32f, 0.1), 0.25);
}

// The spec's blend factor table, written out per component c (3 = alpha).
float SpecFactor(BlendFactor f, int c, const BlendInputs& in) {
  const auto& s = in.source;
  const auto& s1 = in.source1;
  const auto& d = in.destination;
  const auto& k = in.constants;
  const size_t i = static_cast<size_t>(c);
  const float as = s[3], ad = d[3], a1 = s1[3], ak = k[3];
  const float table[] = {
      0,        1,         s[i],   1 - s[i], d[i],
      1 - d[i], as,        1 - as, ad,       1 - ad,
      k[i],     1 - k[i],  ak,     1 - ak,   c == 3 ? 1.0f : std::min(as, 1 - ad),
      s1[i],    1 - s1[i], a1,     1 - a1};
  return table[static_cast<int>(f)];
}

TEST(BlendTest, EveryFactorAndOpFollowsTheSpec) {
  BlendInputs in;
  in.source = {0.8f, 0.3f, 0.55f, 0.6f};
  in.source1 = {0.1f, 0.9f, 0.35f, 0.2f};
  in.destination = {0.25f, 0.7f, 0.05f, 0.4f};
  in.constants = {0.15f, 0.45f, 0.65f, 0.85f};
  for (int src = 0; src <= static_cast<int>(BlendFactor::kOneMinusSrc1Alpha); ++src) {
    for (int dst = 0; dst <= static_cast<int>(BlendFactor::kOneMinusSrc1Alpha); ++dst) {
      for (int op = 0; op <= static_cast<int>(BlendOp::kMax); ++op) {
        AttachmentBlendState state;
        state.blend_enable = true;
        state.src_color = static_cast<BlendFactor>(src);
        state.dst_color = static_cast<BlendFactor>(dst);
        state.src_alpha = static_cast<BlendFactor>(dst);  // alpha uses the factors the other way
        state.dst_alpha = static_cast<BlendFactor>(src);
        state.color_op = static_cast<BlendOp>(op);
        state.alpha_op = static_cast<BlendOp>((op + 1) % 5);
        const Color out = Blend(state, BlendClamp::kNone, in);
        for (int c = 0; c < 4; ++c) {
          const BlendOp o = c == 3 ? state.alpha_op : state.color_op;
          const float fs = SpecFactor(c == 3 ? state.src_alpha : state.src_color, c, in);
          const float fd = SpecFactor(c == 3 ? state.dst_alpha : state.dst_color, c, in);
          const float s = in.source[static_cast<size_t>(c)],
                      d = in.destination[static_cast<size_t>(c)];
          float expected = 0;
          switch (o) {
            case BlendOp::kAdd:
              expected = s * fs + d * fd;
              break;
            case BlendOp::kSubtract:
              expected = s * fs - d * fd;
              break;
            case BlendOp::kReverseSubtract:
              expected = d * fd - s * fs;
              break;
            case BlendOp::kMin:
              expected = std::min(s, d);
              break;
            case BlendOp::kMax:
              expected = std::max(s, d);
              break;
          }
          ASSERT_NEAR(out[static_cast<size_t>(c)], expected, 1e-6)
              << src << " " << dst << " " << op << " " << c;
        }
      }
    }
  }
}

TEST(BlendTest, FixedPointAttachmentsClampInputsAndFactors) {
  AttachmentBlendState state;
  state.blend_enable = true;
  state.src_color = state.src_alpha = BlendFactor::kOne;
  state.dst_color = state.dst_alpha = BlendFactor::kOneMinusSrcColor;
  BlendInputs in;
  in.source = {2.0f, -1.0f, 0.5f, 1.5f};
  in.destination = {0.5f, 0.5f, 0.5f, 0.5f};
  // UNORM: s = (1, 0, 0.5, 1), factor 1 - s = (0, 1, 0.5, 0).
  const Color unorm = Blend(state, BlendClamp::kUnsignedNormalized, in);
  EXPECT_FLOAT_EQ(unorm[0], 1.0f);
  EXPECT_FLOAT_EQ(unorm[1], 0.5f);
  EXPECT_FLOAT_EQ(unorm[2], 0.75f);
  EXPECT_FLOAT_EQ(unorm[3], 1.0f);
  // SNORM: s = (1, -1, 0.5, 1), factor 1 - s = (0, 2 -> 1, 0.5, 0).
  const Color snorm = Blend(state, BlendClamp::kSignedNormalized, in);
  EXPECT_FLOAT_EQ(snorm[1], -0.5f);
  // Float: nothing clamped: 2 + 0.5 * (1 - 2).
  const Color sfloat = Blend(state, BlendClamp::kNone, in);
  EXPECT_FLOAT_EQ(sfloat[0], 1.5f);
  // Blending off passes the source through unclamped (the format conversion clamps later).
  state.blend_enable = false;
  EXPECT_EQ(Blend(state, BlendClamp::kUnsignedNormalized, in), in.source);
}

TEST(BlendTest, WriteMaskKeepsMaskedComponents) {
  const Color value{1, 2, 3, 4}, old{5, 6, 7, 8};
  for (uint8_t mask = 0; mask < 16; ++mask) {
    const Color out = ApplyWriteMask(mask, value, old);
    for (size_t c = 0; c < 4; ++c) EXPECT_EQ(out[c], (mask >> c) & 1 ? value[c] : old[c]);
  }
  EXPECT_TRUE(IsDualSourceFactor(BlendFactor::kOneMinusSrc1Alpha));
  EXPECT_FALSE(IsDualSourceFactor(BlendFactor::kSrcAlphaSaturate));
}

}  // namespace
}  // namespace vksim::graphics
