// The texel conversions checked against the Vulkan spec's formulas, written out again here in
// their textbook form ("Fixed-Point Data Conversions", the sRGB EOTF, the float16 / 11 / 10-bit
// and shared-exponent encodings), exhaustively where the domain is small.
#include "graphics/texel_conversion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace vksim::graphics {
namespace {

TEST(UnormTest, DecodesEveryCodeAsCodeOverMax) {
  for (unsigned width : {1u, 2u, 4u, 5u, 6u, 8u, 10u, 16u}) {
    const double max = std::pow(2.0, width) - 1;
    for (uint64_t c = 0; c <= static_cast<uint64_t>(max); ++c) {
      ASSERT_EQ(UnormToFloat(c, width), static_cast<double>(c) / max) << width << " " << c;
    }
  }
  EXPECT_EQ(UnormToFloat(0xFFFFFF, 24), 1.0);
}

TEST(UnormTest, EncodesToTheNearestCodeAndClamps) {
  EXPECT_EQ(FloatToUnorm(0.5, 8), 128u);          // 127.5 rounds up
  EXPECT_EQ(FloatToUnorm(0.5 - 1e-9, 8), 127u);
  EXPECT_EQ(FloatToUnorm(-3.0, 8), 0u);           // clamp to [0, 1]
  EXPECT_EQ(FloatToUnorm(7.0, 16), 65535u);
  EXPECT_EQ(FloatToUnorm(std::numeric_limits<double>::quiet_NaN(), 8), 0u);
  for (uint64_t c = 0; c < 1024; ++c) ASSERT_EQ(FloatToUnorm(UnormToFloat(c, 10), 10), c);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const double f = unit(rng);
    const uint64_t c = FloatToUnorm(f, 8);
    ASSERT_LE(std::abs(static_cast<double>(c) - f * 255.0), 0.5) << f;
  }
}

TEST(SnormTest, DecodesWithTheMinusOneClamp) {
  for (int c = -128; c <= 127; ++c) {
    const double expected = std::max(c / 127.0, -1.0);
    ASSERT_EQ(SnormToFloat(static_cast<uint64_t>(c) & 0xFF, 8), expected) << c;
  }
  EXPECT_EQ(SnormToFloat(0x80, 8), -1.0);   // -128 and -127 both read -1
  EXPECT_EQ(SnormToFloat(0x81, 8), -1.0);
  EXPECT_EQ(SnormToFloat(0x200, 10), -1.0);
  EXPECT_EQ(SnormToFloat(0x1FF, 10), 1.0);
}

TEST(SnormTest, EncodesToTheNearestCodeNeverTheMostNegative) {
  EXPECT_EQ(FloatToSnorm(-1.0, 8), 0x81u);  // -127, not -128
  EXPECT_EQ(FloatToSnorm(-5.0, 8), 0x81u);
  EXPECT_EQ(FloatToSnorm(1.0, 8), 0x7Fu);
  EXPECT_EQ(FloatToSnorm(0.0, 16), 0u);
  EXPECT_EQ(FloatToSnorm(-0.5, 8), static_cast<uint64_t>(-64) & 0xFF);  // -63.5 rounds to -64
  for (int c = -127; c <= 127; ++c) {
    ASSERT_EQ(FloatToSnorm(c / 127.0, 8), static_cast<uint64_t>(c) & 0xFF) << c;
  }
}

TEST(SrgbTest, FollowsTheTransferFunctionsBothWays) {
  for (int c = 0; c <= 255; ++c) {
    const double e = c / 255.0;
    const double linear = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
    ASSERT_DOUBLE_EQ(SrgbToLinear(e), linear);
    // Writing the decoded value back gives the same 8-bit code (the spec's round trip).
    ASSERT_EQ(FloatToUnorm(LinearToSrgb(linear), 8), static_cast<uint64_t>(c));
  }
  EXPECT_NEAR(SrgbToLinear(188 / 255.0), 0.5028, 1e-4);
  EXPECT_DOUBLE_EQ(LinearToSrgb(0.002), 0.002 * 12.92);
  EXPECT_DOUBLE_EQ(LinearToSrgb(0.5), 1.055 * std::pow(0.5, 1 / 2.4) - 0.055);
  EXPECT_DOUBLE_EQ(LinearToSrgb(2.0), 1.0);
  EXPECT_EQ(LinearToSrgb(-1.0), 0.0);
}

TEST(HalfTest, RoundsToNearestEven) {
  EXPECT_EQ(FloatToHalfBits(1.0), 0x3C00);
  EXPECT_EQ(FloatToHalfBits(-2.0), 0xC000);
  EXPECT_EQ(FloatToHalfBits(65504.0), 0x7BFF);
  EXPECT_EQ(FloatToHalfBits(65520.0), 0x7C00);                      // halfway to 2^16: even = inf
  EXPECT_EQ(FloatToHalfBits(std::ldexp(1.0, -24)), 0x0001);         // smallest denormal
  EXPECT_EQ(FloatToHalfBits(1.0 + std::ldexp(1.0, -11)), 0x3C00);   // tie, to even
  EXPECT_EQ(FloatToHalfBits(1.0 + 3 * std::ldexp(1.0, -11)), 0x3C02);
  for (uint32_t bits = 0; bits < 0x10000; ++bits) {
    const double f = HalfBitsToFloat(static_cast<uint16_t>(bits));
    if (std::isnan(f)) continue;
    ASSERT_EQ(FloatToHalfBits(f), bits) << bits;
  }
}

// The spec's definition of an unsigned float with a 5-bit exponent and m-bit mantissa.
double SpecSmallFloat(uint32_t bits, unsigned m) {
  const uint32_t e = (bits >> m) & 31, mant = bits & ((1u << m) - 1);
  if (e == 0) return std::ldexp(mant / std::ldexp(1.0, m), -14);
  if (e == 31) return mant ? std::numeric_limits<double>::quiet_NaN()
                           : std::numeric_limits<double>::infinity();
  return std::ldexp(1.0 + mant / std::ldexp(1.0, m), static_cast<int>(e) - 15);
}

TEST(SmallFloatTest, DecodesEveryCodeAsTheSpecSays) {
  for (unsigned m : {6u, 5u}) {
    for (uint32_t bits = 0; bits < (32u << m); ++bits) {
      const double expected = SpecSmallFloat(bits, m);
      const double got = UnsignedSmallFloatToFloat(bits, m);
      if (std::isnan(expected)) {
        ASSERT_TRUE(std::isnan(got));
      } else {
        ASSERT_EQ(got, expected) << m << " " << bits;
        if (!std::isinf(expected)) {
          ASSERT_EQ(FloatToUnsignedSmallFloat(expected, m), bits);
        }
      }
    }
  }
}

TEST(SmallFloatTest, EncodesToTheNearestEvenAndClampsAsTheRulesSay) {
  EXPECT_EQ(FloatToUnsignedSmallFloat(1.0, 6), 15u << 6);
  EXPECT_EQ(FloatToUnsignedSmallFloat(65024.0, 6), 0x7BFu);  // largest finite 11-bit float
  EXPECT_EQ(FloatToUnsignedSmallFloat(1e9, 6), 0x7BFu);      // finite overflow: largest finite
  EXPECT_EQ(FloatToUnsignedSmallFloat(64512.0, 5), 0x3DFu);  // largest finite 10-bit float
  EXPECT_EQ(FloatToUnsignedSmallFloat(-1.0, 6), 0u);
  EXPECT_EQ(FloatToUnsignedSmallFloat(-std::numeric_limits<double>::infinity(), 5), 0u);
  EXPECT_EQ(FloatToUnsignedSmallFloat(std::numeric_limits<double>::infinity(), 6), 0x7C0u);
  EXPECT_TRUE(std::isnan(UnsignedSmallFloatToFloat(
      FloatToUnsignedSmallFloat(std::numeric_limits<double>::quiet_NaN(), 6), 6)));
  EXPECT_EQ(FloatToUnsignedSmallFloat(std::ldexp(1.0, -20), 6), 1u);  // smallest denormal
  EXPECT_EQ(FloatToUnsignedSmallFloat(1.0 + std::ldexp(1.0, -7), 6), 15u << 6);  // tie to even
  EXPECT_EQ(FloatToUnsignedSmallFloat(1.0 + 3 * std::ldexp(1.0, -7), 6), (15u << 6) + 2);
  // Any value lands on one of the two nearest representable values, the nearer one.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> exponent(-22.0, 16.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::exp2(exponent(rng));
    for (unsigned m : {6u, 5u}) {
      const uint32_t bits = FloatToUnsignedSmallFloat(v, m);
      const double got = SpecSmallFloat(bits, m);
      const double below = bits > 0 ? SpecSmallFloat(bits - 1, m) : 0.0;
      const double above = SpecSmallFloat(bits + 1, m);
      if (v > 65024.0 * (m == 6 ? 1.0 : 64512.0 / 65024.0)) continue;  // clamped, checked above
      ASSERT_LE(std::abs(got - v), std::abs(below - v)) << v;
      if (!std::isinf(above)) {
        ASSERT_LE(std::abs(got - v), std::abs(above - v)) << v;
      }
    }
  }
}

TEST(SharedExponentTest, FollowsTheSpecsEncodingSteps) {
  // (1, 1, 1): max_c = 1, exp_p = 0 + 1 + 15 = 16, max_s = 256, so every mantissa is 256.
  EXPECT_EQ(FloatToSharedExponent(1, 1, 1), 256u | (256u << 9) | (256u << 18) | (16u << 27));
  // max_s reaching 2^N moves to the next exponent.
  const uint32_t carry = FloatToSharedExponent(1.999, 0, 0);  // floor(1.999*256+0.5) = 512
  EXPECT_EQ(carry >> 27, 17u);
  EXPECT_EQ(carry & 511u, 256u);
  EXPECT_EQ(FloatToSharedExponent(0, 0, 0), 0u);
  const uint32_t clamped = FloatToSharedExponent(1e10, -5, 0);
  EXPECT_EQ(SharedExponentToFloat(clamped)[0], 65408.0);  // sharedexp_max
  EXPECT_EQ(SharedExponentToFloat(clamped)[1], 0.0);      // negative clamps to 0
  // Decoding is mantissa * 2^(exp - B - N) for every exponent.
  for (uint32_t e = 0; e < 32; ++e) {
    const uint32_t packed = 3u | (100u << 9) | (511u << 18) | (e << 27);
    const auto rgb = SharedExponentToFloat(packed);
    const double unit = std::ldexp(1.0, static_cast<int>(e) - 24);
    ASSERT_EQ(rgb[0], 3 * unit);
    ASSERT_EQ(rgb[1], 100 * unit);
    ASSERT_EQ(rgb[2], 511 * unit);
    // Re-encoding a decoded value decodes to the same value.
    const auto again = SharedExponentToFloat(FloatToSharedExponent(rgb[0], rgb[1], rgb[2]));
    ASSERT_EQ(again, rgb) << e;
  }
}

TEST(IntegerRangeTest, SignExtendsAndBoundsChannels) {
  EXPECT_EQ(SignExtend(0x80, 8), -128);
  EXPECT_EQ(SignExtend(0x7F, 8), 127);
  EXPECT_EQ(SignExtend(0x3FF, 10), -1);
  EXPECT_EQ(SignExtend(~uint64_t{0}, 64), -1);
  EXPECT_EQ(UintMax(64), ~uint64_t{0});
  EXPECT_EQ(SintMin(2), -2);
  EXPECT_EQ(SintMax(2), 1);
}

}  // namespace
}  // namespace vksim::graphics
