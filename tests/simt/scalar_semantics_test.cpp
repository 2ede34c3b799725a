// Tests of simt/scalar_semantics.h, the one definition of the results that C++ leaves undefined
// and that both executors must agree on: integer division and remainder by zero, INT_MIN / -1,
// shifts by the width or more, float-to-int conversion out of range or NaN, and min/max with
// NaN operands and signed zeros. Each test names the rule it pins.
#include "simt/scalar_semantics.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace vksim::simt {
namespace {

template <typename T>
constexpr T Min() {
  return std::numeric_limits<T>::min();
}
template <typename T>
constexpr T Max() {
  return std::numeric_limits<T>::max();
}
constexpr float kNanF = std::numeric_limits<float>::quiet_NaN();
constexpr double kNanD = std::numeric_limits<double>::quiet_NaN();
constexpr float kInfF = std::numeric_limits<float>::infinity();

// --- integer division and remainder -------------------------------------------------------

TEST(ScalarSemanticsTest, UDivByZeroIsAllOnes) {
  EXPECT_EQ(UDiv<uint32_t>(7, 0), 0xffffffffu);
  EXPECT_EQ(UDiv<uint32_t>(0, 0), 0xffffffffu);
  EXPECT_EQ(UDiv<uint64_t>(7, 0), ~uint64_t{0});
  EXPECT_EQ(UDiv<uint16_t>(7, 0), uint16_t{0xffff});
}

TEST(ScalarSemanticsTest, UDivTruncates) {
  EXPECT_EQ(UDiv<uint32_t>(7, 2), 3u);
  EXPECT_EQ(UDiv<uint32_t>(0xffffffffu, 1), 0xffffffffu);
}

TEST(ScalarSemanticsTest, UModByZeroIsDividend) {
  EXPECT_EQ(UMod<uint32_t>(7, 0), 7u);
  EXPECT_EQ(UMod<uint64_t>(~uint64_t{0}, 0), ~uint64_t{0});
  EXPECT_EQ(UMod<uint32_t>(7, 3), 1u);
}

TEST(ScalarSemanticsTest, SDivByZeroIsAllOnes) {
  EXPECT_EQ(SDiv<int32_t>(7, 0), -1);
  EXPECT_EQ(SDiv<int32_t>(-7, 0), -1);
  EXPECT_EQ(SDiv<int32_t>(0, 0), -1);
  EXPECT_EQ(SDiv<int64_t>(Min<int64_t>(), 0), int64_t{-1});
}

TEST(ScalarSemanticsTest, SDivIntMinByMinusOneWrapsToIntMin) {
  EXPECT_EQ(SDiv<int32_t>(Min<int32_t>(), -1), Min<int32_t>());
  EXPECT_EQ(SDiv<int64_t>(Min<int64_t>(), -1), Min<int64_t>());
  EXPECT_EQ(SDiv<int16_t>(Min<int16_t>(), -1), Min<int16_t>());
}

TEST(ScalarSemanticsTest, SDivByMinusOneNegates) {
  EXPECT_EQ(SDiv<int32_t>(5, -1), -5);
  EXPECT_EQ(SDiv<int32_t>(Max<int32_t>(), -1), -Max<int32_t>());
}

TEST(ScalarSemanticsTest, SDivRoundsTowardZero) {
  EXPECT_EQ(SDiv<int32_t>(-7, 2), -3);
  EXPECT_EQ(SDiv<int32_t>(7, -2), -3);
  EXPECT_EQ(SDiv<int32_t>(-7, -2), 3);
}

TEST(ScalarSemanticsTest, SRemByZeroIsDividend) {
  EXPECT_EQ(SRem<int32_t>(-7, 0), -7);
  EXPECT_EQ(SRem<int32_t>(Min<int32_t>(), 0), Min<int32_t>());
}

TEST(ScalarSemanticsTest, SRemIntMinByMinusOneIsZero) {
  EXPECT_EQ(SRem<int32_t>(Min<int32_t>(), -1), 0);
  EXPECT_EQ(SRem<int64_t>(Min<int64_t>(), -1), int64_t{0});
}

TEST(ScalarSemanticsTest, SRemSignFollowsDividend) {
  EXPECT_EQ(SRem<int32_t>(-7, 3), -1);
  EXPECT_EQ(SRem<int32_t>(7, -3), 1);
  EXPECT_EQ(SRem<int32_t>(-7, -3), -1);
  EXPECT_EQ(SRem<int32_t>(6, -3), 0);
}

TEST(ScalarSemanticsTest, SModSignFollowsDivisor) {
  EXPECT_EQ(SMod<int32_t>(-7, 3), 2);
  EXPECT_EQ(SMod<int32_t>(7, -3), -2);
  EXPECT_EQ(SMod<int32_t>(-7, -3), -1);
  EXPECT_EQ(SMod<int32_t>(7, 3), 1);
  EXPECT_EQ(SMod<int32_t>(-6, 3), 0);  // an exact multiple stays 0, not the divisor
}

TEST(ScalarSemanticsTest, SModByZeroIsDividend) { EXPECT_EQ(SMod<int32_t>(-7, 0), -7); }

TEST(ScalarSemanticsTest, SModIntMinByMinusOneIsZero) {
  EXPECT_EQ(SMod<int32_t>(Min<int32_t>(), -1), 0);
}

// --- shifts ----------------------------------------------------------------------------------

TEST(ScalarSemanticsTest, ShiftLeftByWidthOrMoreIsZero) {
  EXPECT_EQ((ShiftLeft<uint32_t, uint32_t>(1, 32)), 0u);
  EXPECT_EQ((ShiftLeft<uint32_t, uint32_t>(0xffffffffu, 33)), 0u);
  EXPECT_EQ((ShiftLeft<uint32_t, uint32_t>(1, 0xffffffffu)), 0u);
  EXPECT_EQ((ShiftLeft<uint64_t, uint32_t>(1, 64)), uint64_t{0});
  EXPECT_EQ((ShiftLeft<int32_t, uint32_t>(-1, 32)), 0);
}

TEST(ScalarSemanticsTest, ShiftLeftBelowWidthShifts) {
  EXPECT_EQ((ShiftLeft<uint32_t, uint32_t>(1, 31)), 0x80000000u);
  EXPECT_EQ((ShiftLeft<uint64_t, uint32_t>(1, 63)), uint64_t{1} << 63);
  // Shifting into the sign bit of a signed type is defined here (two's complement).
  EXPECT_EQ((ShiftLeft<int32_t, uint32_t>(1, 31)), Min<int32_t>());
  EXPECT_EQ((ShiftLeft<int32_t, uint32_t>(-1, 4)), -16);
}

TEST(ScalarSemanticsTest, ShiftByNegativeSignedAmountIsPastTheWidth) {
  // A signed shift amount is read as unsigned, so -1 is a huge shift.
  EXPECT_EQ((ShiftLeft<uint32_t, int32_t>(1, -1)), 0u);
  EXPECT_EQ((ShiftRightLogical<uint32_t, int32_t>(0x80000000u, -1)), 0u);
  EXPECT_EQ((ShiftRightArithmetic<int32_t, int32_t>(-5, -1)), -1);
}

TEST(ScalarSemanticsTest, ShiftRightLogicalByWidthOrMoreIsZero) {
  EXPECT_EQ((ShiftRightLogical<uint32_t, uint32_t>(0x80000000u, 32)), 0u);
  EXPECT_EQ((ShiftRightLogical<uint64_t, uint32_t>(~uint64_t{0}, 64)), uint64_t{0});
  EXPECT_EQ((ShiftRightLogical<int32_t, uint32_t>(-1, 40)), 0);
}

TEST(ScalarSemanticsTest, ShiftRightLogicalOfSignedValueFillsZeros) {
  EXPECT_EQ((ShiftRightLogical<int32_t, uint32_t>(-1, 1)), Max<int32_t>());
  EXPECT_EQ((ShiftRightLogical<int32_t, uint32_t>(Min<int32_t>(), 31)), 1);
}

TEST(ScalarSemanticsTest, ShiftRightArithmeticByWidthOrMoreIsSignFill) {
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(-8, 32)), -1);
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(-8, 40)), -1);
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(8, 32)), 0);
  EXPECT_EQ((ShiftRightArithmetic<int64_t, uint32_t>(Min<int64_t>(), 64)), int64_t{-1});
}

TEST(ScalarSemanticsTest, ShiftRightArithmeticOfUnsignedValueFillsTheTopBit) {
  EXPECT_EQ((ShiftRightArithmetic<uint32_t, uint32_t>(0x80000000u, 4)), 0xf8000000u);
  EXPECT_EQ((ShiftRightArithmetic<uint32_t, uint32_t>(0x80000000u, 32)), 0xffffffffu);
  EXPECT_EQ((ShiftRightArithmetic<uint32_t, uint32_t>(0x40000000u, 32)), 0u);
}

TEST(ScalarSemanticsTest, ShiftRightArithmeticBelowWidthRoundsTowardMinusInfinity) {
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(-8, 1)), -4);
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(-7, 1)), -4);
  EXPECT_EQ((ShiftRightArithmetic<int32_t, uint32_t>(-1, 31)), -1);
}

// --- float to integer ------------------------------------------------------------------------

TEST(ScalarSemanticsTest, FloatToIntOfNanIsZero) {
  EXPECT_EQ(FloatToInt<int32_t>(kNanF), 0);
  EXPECT_EQ(FloatToInt<uint32_t>(kNanF), 0u);
  EXPECT_EQ(FloatToInt<int64_t>(kNanD), int64_t{0});
  EXPECT_EQ(FloatToInt<uint64_t>(kNanD), uint64_t{0});
}

TEST(ScalarSemanticsTest, FloatToIntRoundsTowardZero) {
  EXPECT_EQ(FloatToInt<int32_t>(2.9f), 2);
  EXPECT_EQ(FloatToInt<int32_t>(-2.9f), -2);
  EXPECT_EQ(FloatToInt<uint32_t>(2.9f), 2u);
  EXPECT_EQ(FloatToInt<int32_t>(-0.0f), 0);
}

TEST(ScalarSemanticsTest, FloatToSignedIntSaturatesAtTheLimits) {
  EXPECT_EQ(FloatToInt<int32_t>(3e9f), Max<int32_t>());
  EXPECT_EQ(FloatToInt<int32_t>(-3e9f), Min<int32_t>());
  EXPECT_EQ(FloatToInt<int32_t>(kInfF), Max<int32_t>());
  EXPECT_EQ(FloatToInt<int32_t>(-kInfF), Min<int32_t>());
  EXPECT_EQ(FloatToInt<int32_t>(2147483648.0f), Max<int32_t>());   // 2^31: first out of range
  EXPECT_EQ(FloatToInt<int32_t>(-2147483648.0f), Min<int32_t>());  // -2^31: exactly in range
  EXPECT_EQ(FloatToInt<int64_t>(1e19), Max<int64_t>());
  EXPECT_EQ(FloatToInt<int64_t>(-1e19), Min<int64_t>());
  EXPECT_EQ(FloatToInt<int64_t>(9223372036854775808.0), Max<int64_t>());  // 2^63
}

TEST(ScalarSemanticsTest, FloatToSignedIntKeepsTheLargestRepresentableValues) {
  EXPECT_EQ(FloatToInt<int32_t>(2147483520.0f), 2147483520);     // largest float below 2^31
  EXPECT_EQ(FloatToInt<int32_t>(2147483647.0), Max<int32_t>());  // exact in double
  EXPECT_EQ(FloatToInt<int64_t>(9223372036854774784.0), int64_t{9223372036854774784});
}

TEST(ScalarSemanticsTest, FloatToUnsignedIntSaturatesAtTheLimits) {
  EXPECT_EQ(FloatToInt<uint32_t>(-1.5f), 0u);
  EXPECT_EQ(FloatToInt<uint32_t>(-kInfF), 0u);
  EXPECT_EQ(FloatToInt<uint32_t>(kInfF), Max<uint32_t>());
  EXPECT_EQ(FloatToInt<uint32_t>(5e9f), Max<uint32_t>());
  EXPECT_EQ(FloatToInt<uint32_t>(4294967296.0f), Max<uint32_t>());  // 2^32
  EXPECT_EQ(FloatToInt<uint32_t>(4294967040.0f), 4294967040u);      // largest float below 2^32
  EXPECT_EQ(FloatToInt<uint64_t>(2e19), Max<uint64_t>());
  EXPECT_EQ(FloatToInt<uint64_t>(18446744073709551616.0), Max<uint64_t>());  // 2^64
  EXPECT_EQ(FloatToInt<uint64_t>(1e19), uint64_t{10000000000000000000u});
}

TEST(ScalarSemanticsTest, FloatToSmallIntSaturates) {
  EXPECT_EQ(FloatToInt<int8_t>(200.0f), int8_t{127});
  EXPECT_EQ(FloatToInt<int8_t>(-200.0f), int8_t{-128});
  EXPECT_EQ(FloatToInt<uint16_t>(70000.0f), uint16_t{65535});
}

// --- min, max, clamp -------------------------------------------------------------------------

TEST(ScalarSemanticsTest, FMinWithOneNanReturnsTheOtherOperand) {
  EXPECT_EQ(FMin(kNanF, 1.0f), 1.0f);
  EXPECT_EQ(FMin(1.0f, kNanF), 1.0f);
  EXPECT_EQ(FMin(kNanD, -2.0), -2.0);
}

TEST(ScalarSemanticsTest, FMaxWithOneNanReturnsTheOtherOperand) {
  EXPECT_EQ(FMax(kNanF, 1.0f), 1.0f);
  EXPECT_EQ(FMax(1.0f, kNanF), 1.0f);
  EXPECT_EQ(FMax(-2.0, kNanD), -2.0);
}

TEST(ScalarSemanticsTest, FMinAndFMaxOfTwoNansAreNan) {
  EXPECT_TRUE(std::isnan(FMin(kNanF, kNanF)));
  EXPECT_TRUE(std::isnan(FMax(kNanF, kNanF)));
}

TEST(ScalarSemanticsTest, FMinOrdersNegativeZeroBelowPositiveZero) {
  EXPECT_TRUE(std::signbit(FMin(-0.0f, 0.0f)));
  EXPECT_TRUE(std::signbit(FMin(0.0f, -0.0f)));
  EXPECT_TRUE(std::signbit(FMin(-0.0, 0.0)));
}

TEST(ScalarSemanticsTest, FMaxOrdersPositiveZeroAboveNegativeZero) {
  EXPECT_FALSE(std::signbit(FMax(-0.0f, 0.0f)));
  EXPECT_FALSE(std::signbit(FMax(0.0f, -0.0f)));
  EXPECT_FALSE(std::signbit(FMax(0.0, -0.0)));
}

TEST(ScalarSemanticsTest, FMinAndFMaxOrderOrdinaryValues) {
  EXPECT_EQ(FMin(1.0f, 2.0f), 1.0f);
  EXPECT_EQ(FMin(2.0f, 1.0f), 1.0f);
  EXPECT_EQ(FMax(1.0f, 2.0f), 2.0f);
  EXPECT_EQ(FMax(-kInfF, -1e30f), -1e30f);
  EXPECT_EQ(FMin(-kInfF, -1e30f), -kInfF);
}

TEST(ScalarSemanticsTest, FClampOfNanIsTheLowerBound) {
  EXPECT_EQ(FClamp(kNanF, 0.0f, 1.0f), 0.0f);
}

TEST(ScalarSemanticsTest, FClampLimitsToTheRange) {
  EXPECT_EQ(FClamp(2.0f, 0.0f, 1.0f), 1.0f);
  EXPECT_EQ(FClamp(-2.0f, 0.0f, 1.0f), 0.0f);
  EXPECT_EQ(FClamp(0.5f, 0.0f, 1.0f), 0.5f);
}

// ---- Integer dot products ----

TEST(ScalarSemanticsTest, PackedComponentsAreLowByteFirst) {
  EXPECT_EQ(PackedComponent(0x80ff7f01u, 0), 0x01);
  EXPECT_EQ(PackedComponent(0x80ff7f01u, 1), 0x7f);
  EXPECT_EQ(PackedComponent(0x80ff7f01u, 2), 0xff);
  EXPECT_EQ(PackedComponent(0x80ff7f01u, 3), 0x80);
}

TEST(ScalarSemanticsTest, DotProductExtendsBySignednessOfEachOperand) {
  const uint8_t minus_one = 0xff, two = 2;
  // Signed x signed: -1 * 2 = -2 at 32 bits.
  EXPECT_EQ((DotProductStep<uint32_t, true, true>(0u, minus_one, two)), 0xfffffffeu);
  // Unsigned x unsigned: 255 * 2.
  EXPECT_EQ((DotProductStep<uint32_t, false, false>(0u, minus_one, two)), 510u);
  // Signed x unsigned (OpSUDot): -1 * 255 = -255.
  EXPECT_EQ((DotProductStep<uint32_t, true, false>(0u, minus_one, minus_one)), static_cast<uint32_t>(-255));
  // 8-bit results: the products wrap, -128 * -128 = 16384 = 0 mod 256.
  EXPECT_EQ((DotProductStep<uint8_t, true, true>(uint8_t{1}, uint8_t{0x80}, uint8_t{0x80})), 1);
  // 16-bit results of 16-bit unsigned products cannot overflow into int (no promotion UB).
  EXPECT_EQ((DotProductStep<uint16_t, false, false>(uint16_t{0}, uint16_t{0xffff}, uint16_t{0xffff})), 1);
  // 64-bit: INT64_MIN-ish products wrap.
  EXPECT_EQ((DotProductStep<uint64_t, true, true>(uint64_t{5}, uint64_t{1} << 62, uint64_t{4})), 5u);
}

TEST(ScalarSemanticsTest, UnsignedSaturatingAddClampsAtTheMaximum) {
  EXPECT_EQ(SaturatingAddUnsigned<uint8_t>(200, 55), 255);
  EXPECT_EQ(SaturatingAddUnsigned<uint8_t>(200, 56), 255);
  EXPECT_EQ(SaturatingAddUnsigned<uint8_t>(200, 54), 254);
  EXPECT_EQ(SaturatingAddUnsigned<uint64_t>(~uint64_t{0}, 1), ~uint64_t{0});
}

TEST(ScalarSemanticsTest, SignedSaturatingAddClampsAtBothEnds) {
  auto s8 = [](int v) { return static_cast<uint8_t>(v); };
  EXPECT_EQ(SaturatingAddSigned<uint8_t>(s8(100), s8(27)), s8(127));
  EXPECT_EQ(SaturatingAddSigned<uint8_t>(s8(100), s8(28)), s8(127));
  EXPECT_EQ(SaturatingAddSigned<uint8_t>(s8(-100), s8(-28)), s8(-128));
  EXPECT_EQ(SaturatingAddSigned<uint8_t>(s8(-100), s8(-29)), s8(-128));
  EXPECT_EQ(SaturatingAddSigned<uint8_t>(s8(-100), s8(100)), s8(0));
  EXPECT_EQ(SaturatingAddSigned<uint32_t>(0x7fffffffu, 1u), 0x7fffffffu);
  EXPECT_EQ(SaturatingAddSigned<uint32_t>(0x80000000u, 0xffffffffu), 0x80000000u);
  EXPECT_EQ(SaturatingAddSigned<uint64_t>(uint64_t{1} << 63, uint64_t{1} << 63), uint64_t{1} << 63);
}

// The header promises constexpr-friendly rules; keep that promise checked at compile time.
static_assert(SDiv<int32_t>(1, 0) == -1);
static_assert(SMod<int32_t>(7, -3) == -2);
static_assert(ShiftRightLogical<uint32_t, uint32_t>(1, 32) == 0);
static_assert(FloatToInt<int32_t>(-3e9) == std::numeric_limits<int32_t>::min());
static_assert(FMax(1.0f, 2.0f) == 2.0f && FMin(kNanF, 1.0f) == 1.0f);
static_assert(SaturatingAddSigned<uint16_t>(0x7fff, 1) == 0x7fff);
static_assert((DotProductStep<uint32_t, true, true>(0u, uint8_t{0xfe}, uint8_t{3})) == static_cast<uint32_t>(-6));
// Not FMax(-0.0f, 0.0f): the signed-zero path calls std::signbit, which is constexpr only from
// C++23 (GCC folds it anyway, clang 14 refuses).

// ---- Integer helpers moved here from the selectors ----

TEST(ScalarSemantics, NarrowWrappingArithmeticStaysInUnsigned) {
  // 0xffff * 0xffff overflows int; in Wrapping<uint16_t> (unsigned) it wraps.
  EXPECT_EQ(static_cast<uint16_t>(Wrap(uint16_t{0xffff}) * Wrap(uint16_t{0xffff})), uint16_t{1});
  EXPECT_EQ(static_cast<int8_t>(Wrap(int8_t{127}) + Wrap(int8_t{1})), int8_t{-128});
  EXPECT_EQ(static_cast<int32_t>(Wrap(int32_t{0x7fffffff}) + Wrap(int32_t{1})), Min<int32_t>());
  EXPECT_EQ(Wrap(1.5f) + Wrap(2.25f), 3.75f);  // floats are their own wrapping type
}

TEST(ScalarSemantics, IntegerMinMaxFollowTheTypesSignedness) {
  EXPECT_EQ(IMin<int32_t>(-1, 1), -1);
  EXPECT_EQ(IMin<uint32_t>(0xffffffffu, 1u), 1u);
  EXPECT_EQ(IMax<int64_t>(Min<int64_t>(), 0), 0);
  EXPECT_EQ(IClamp<int32_t>(7, -2, 3), 3);
  EXPECT_EQ(IClamp<int32_t>(-7, -2, 3), -2);
}

TEST(ScalarSemantics, BitReverseMirrorsEveryBit) {
  EXPECT_EQ(BitReverse<uint32_t>(1u), 0x80000000u);
  EXPECT_EQ(BitReverse<uint8_t>(0x0f), 0xf0);
  EXPECT_EQ(BitReverse<int16_t>(int16_t{1}), static_cast<int16_t>(0x8000));
  EXPECT_EQ(BitReverse<uint64_t>(0x00000000000000f1ull), 0x8f00000000000000ull);
}

TEST(ScalarSemantics, BitFieldsClampOffsetAndCountToTheWidth) {
  EXPECT_EQ(BitFieldInsert<uint32_t>(0xffffffffu, 0u, 4, 8), 0xfffff00fu);
  EXPECT_EQ(BitFieldInsert<uint32_t>(0u, 0xffu, 28, 8), 0xf0000000u);  // count clamped to 4
  EXPECT_EQ(BitFieldInsert<uint32_t>(5u, 0xffu, 40, 8), 5u);           // offset past the width
  EXPECT_EQ(BitFieldInsert<uint32_t>(0u, 0x12345678u, 0, 32), 0x12345678u);
  EXPECT_EQ((BitFieldExtract<uint32_t, false>(0xabcd1234u, 16, 8)), 0xcdu);
  EXPECT_EQ((BitFieldExtract<int32_t, true>(0x00000080, 4, 4)), -8);   // 0b1000 sign-extended
  EXPECT_EQ((BitFieldExtract<int32_t, false>(0x00000080, 4, 4)), 8);
  EXPECT_EQ((BitFieldExtract<uint32_t, false>(0xffffffffu, 3, 0)), 0u);
  EXPECT_EQ((BitFieldExtract<uint64_t, false>(0x8000000000000000ull, 63, 8)), 1u);
}

TEST(ScalarSemantics, ExtendedArithmeticKeepsCarryBorrowAndHighHalf) {
  EXPECT_EQ(AddCarry<uint32_t>(0xffffffffu, 2u).low, 1u);
  EXPECT_EQ(AddCarry<uint32_t>(0xffffffffu, 2u).high, 1u);
  EXPECT_EQ(AddCarry<uint32_t>(1u, 2u).high, 0u);
  EXPECT_EQ(SubBorrow<uint32_t>(1u, 2u).low, 0xffffffffu);
  EXPECT_EQ(SubBorrow<uint32_t>(1u, 2u).high, 1u);
  EXPECT_EQ(MulExtended<uint32_t>(0xffffffffu, 0xffffffffu).high, 0xfffffffeu);
  EXPECT_EQ(MulExtended<uint32_t>(0xffffffffu, 0xffffffffu).low, 1u);
  EXPECT_EQ(MulExtended<int32_t>(-1, 1).high, -1);
  EXPECT_EQ(MulExtended<int32_t>(-1, 1).low, -1);
  EXPECT_EQ(MulExtended<uint64_t>(uint64_t{1} << 63, 4).high, 2u);
  EXPECT_EQ(MulExtended<int64_t>(Min<int64_t>(), 2).high, -1);
}

TEST(ScalarSemantics, FindBitsGiveMinusOneWhenThereIsNone) {
  EXPECT_EQ(FindLsb<int32_t>(0), -1);
  EXPECT_EQ(FindLsb<int32_t>(8), 3);
  EXPECT_EQ(FindUMsb<uint32_t>(0u), 0xffffffffu);
  EXPECT_EQ(FindUMsb<uint32_t>(0x80000000u), 31u);
  EXPECT_EQ(FindSMsb<int32_t>(-1), -1);
  EXPECT_EQ(FindSMsb<int32_t>(-2), 0);
  EXPECT_EQ(FindSMsb<int32_t>(0x10), 4);
}

TEST(ScalarSemantics, FRemFollowsTheDividendAndFModTheDivisor) {
  EXPECT_EQ(FRem(-7.0f, 3.0f), -1.0f);
  EXPECT_EQ(FMod(-7.0f, 3.0f), 2.0f);
  EXPECT_EQ(FMod(7.0, -3.0), -2.0);
  EXPECT_EQ(static_cast<float>(FMod(static_cast<_Float16>(-7.0f), static_cast<_Float16>(3.0f))), 2.0f);
}

TEST(ScalarSemantics, RoundEvenBreaksTiesTowardEven) {
  EXPECT_EQ(RoundEven(2.5), 2.0);
  EXPECT_EQ(RoundEven(3.5), 4.0);
  EXPECT_EQ(RoundEven(-0.5), 0.0);
  EXPECT_TRUE(std::signbit(RoundEven(-0.5)));
  EXPECT_EQ(RoundEven(4503599627370497.0), 4503599627370497.0);
}

// ---- Rounding modes ----

float Bits(uint32_t b) { return std::bit_cast<float>(b); }

TEST(ScalarSemantics, DirectedRoundingOfSums) {
  const float tiny = std::ldexp(1.0f, -30);
  EXPECT_EQ(AddRounded(1.0f, tiny, RoundingMode::kNearestEven), 1.0f);
  EXPECT_EQ(AddRounded(1.0f, tiny, RoundingMode::kTowardZero), 1.0f);
  EXPECT_EQ(AddRounded(1.0f, tiny, RoundingMode::kDown), 1.0f);
  EXPECT_EQ(AddRounded(1.0f, tiny, RoundingMode::kUp), std::nextafter(1.0f, 2.0f));
  EXPECT_EQ(AddRounded(-1.0f, -tiny, RoundingMode::kTowardZero), -1.0f);
  EXPECT_EQ(AddRounded(-1.0f, -tiny, RoundingMode::kDown), -std::nextafter(1.0f, 2.0f));
  EXPECT_EQ(AddRounded(-1.0f, -tiny, RoundingMode::kUp), -1.0f);
  EXPECT_EQ(SubRounded(1.0f, tiny, RoundingMode::kTowardZero), std::nextafter(1.0f, 0.0f));
  EXPECT_EQ(SubRounded(1.0f, tiny, RoundingMode::kNearestEven), 1.0f);
  EXPECT_EQ(AddRounded(1.0f, 2.0f, RoundingMode::kUp), 3.0f);  // exact: no adjustment
}

TEST(ScalarSemantics, DirectedRoundingOfProductsQuotientsAndRoots) {
  const float a = std::nextafter(1.0f, 2.0f);  // 1 + 2^-23: a*a = 1 + 2^-22 + 2^-46
  EXPECT_EQ(MulRounded(a, a, RoundingMode::kNearestEven), 1.0f + std::ldexp(1.0f, -22));
  EXPECT_EQ(MulRounded(a, a, RoundingMode::kUp), std::nextafter(1.0f + std::ldexp(1.0f, -22), 2.0f));
  EXPECT_EQ(MulRounded(a, a, RoundingMode::kTowardZero), 1.0f + std::ldexp(1.0f, -22));
  EXPECT_EQ(MulRounded(-a, a, RoundingMode::kDown), -std::nextafter(1.0f + std::ldexp(1.0f, -22), 2.0f));
  // 1/3 = 0x3eaaaaaa.aaa...: nearest rounds up to ...ab.
  EXPECT_EQ(DivRounded(1.0f, 3.0f, RoundingMode::kNearestEven), Bits(0x3eaaaaabu));
  EXPECT_EQ(DivRounded(1.0f, 3.0f, RoundingMode::kTowardZero), Bits(0x3eaaaaaau));
  EXPECT_EQ(DivRounded(1.0f, 3.0f, RoundingMode::kDown), Bits(0x3eaaaaaau));
  EXPECT_EQ(DivRounded(1.0f, 3.0f, RoundingMode::kUp), Bits(0x3eaaaaabu));
  EXPECT_EQ(DivRounded(1.0f, -3.0f, RoundingMode::kDown), -Bits(0x3eaaaaabu));
  EXPECT_EQ(DivRounded(1.0f, -3.0f, RoundingMode::kUp), -Bits(0x3eaaaaaau));
  // sqrt(2) = 1.41421356237...: float 0x3fb504f3 (1.41421353...) is just below it.
  EXPECT_EQ(SqrtRounded(2.0f, RoundingMode::kNearestEven), Bits(0x3fb504f3u));
  EXPECT_EQ(SqrtRounded(2.0f, RoundingMode::kDown), Bits(0x3fb504f3u));
  EXPECT_EQ(SqrtRounded(2.0f, RoundingMode::kTowardZero), Bits(0x3fb504f3u));
  EXPECT_EQ(SqrtRounded(2.0f, RoundingMode::kUp), Bits(0x3fb504f4u));
  EXPECT_EQ(SqrtRounded(4.0f, RoundingMode::kDown), 2.0f);
}

TEST(ScalarSemantics, DirectedRoundingAtOverflowAndConversions) {
  const float max = Max<float>();
  EXPECT_TRUE(std::isinf(MulRounded(max, 2.0f, RoundingMode::kNearestEven)));
  EXPECT_EQ(MulRounded(max, 2.0f, RoundingMode::kTowardZero), max);
  EXPECT_EQ(MulRounded(max, 2.0f, RoundingMode::kDown), max);
  EXPECT_TRUE(std::isinf(MulRounded(max, 2.0f, RoundingMode::kUp)));
  EXPECT_EQ(MulRounded(-max, 2.0f, RoundingMode::kUp), -max);
  EXPECT_TRUE(std::isinf(DivRounded(1.0f, 0.0f, RoundingMode::kTowardZero)));  // exact infinity
  EXPECT_TRUE(std::isnan(AddRounded(kNanF, 1.0f, RoundingMode::kUp)));
  const double third = 1.0 / 3.0;
  EXPECT_EQ(ToFloatRounded(third, RoundingMode::kNearestEven), Bits(0x3eaaaaabu));
  EXPECT_EQ(ToFloatRounded(third, RoundingMode::kTowardZero), Bits(0x3eaaaaaau));
  EXPECT_EQ(ToFloatRounded(-third, RoundingMode::kDown), -Bits(0x3eaaaaabu));
  EXPECT_EQ(ToFloatRounded(1e300, RoundingMode::kTowardZero), max);
  EXPECT_EQ(ToFloatRounded(0.5, RoundingMode::kUp), 0.5f);
}

}  // namespace
}  // namespace vksim::simt
