// Per-instruction tests of PTX's own scalar rules (ptx_exec/scalar_rules.h), each against the
// PTX ISA's definition at its edges: saturation limits, high halves of products, 24-bit
// operands, bit fields past the width and of length 0, byte permutes with sign replication,
// ordered and unordered comparisons with NaN, integer conversions with .sat, and shuffle lanes
// at segment and clamp edges.
#include "ptx_exec/scalar_rules.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vksim::ptx_exec {
namespace {

constexpr int32_t kIntMin = std::numeric_limits<int32_t>::min();
constexpr int32_t kIntMax = std::numeric_limits<int32_t>::max();

TEST(PtxScalarRules, AddSubSaturateClampToInt32) {
  EXPECT_EQ(AddSaturate(kIntMax, 1), kIntMax);
  EXPECT_EQ(AddSaturate(kIntMin, -1), kIntMin);
  EXPECT_EQ(AddSaturate(-5, 3), -2);
  EXPECT_EQ(SubSaturate(kIntMin, 1), kIntMin);
  EXPECT_EQ(SubSaturate(kIntMax, -1), kIntMax);
  EXPECT_EQ(SubSaturate(0, kIntMin), kIntMax);
}

TEST(PtxScalarRules, MulHighAndWide) {
  EXPECT_EQ(MulHigh<uint32_t>(0xffffffffu, 0xffffffffu), 0xfffffffeu);
  EXPECT_EQ(MulHigh<int32_t>(-1, -1), 0);
  EXPECT_EQ(MulHigh<int32_t>(kIntMin, 2), -1);
  EXPECT_EQ(MulHigh<uint64_t>(~0ull, ~0ull), ~0ull - 1);
  EXPECT_EQ(MulHigh<int64_t>(std::numeric_limits<int64_t>::min(), -1), 0);
  EXPECT_EQ(MulWide<int32_t>(kIntMin, kIntMin), int64_t{1} << 62);
  EXPECT_EQ(MulWide<uint32_t>(0xffffffffu, 0xffffffffu), 0xfffffffe00000001ull);
  EXPECT_EQ(MulWide<int32_t>(-3, 4), -12);
  EXPECT_EQ(MulWide<uint16_t>(0xffff, 0xffff), 0xfffe0001u);
}

TEST(PtxScalarRules, Mul24UsesLow24BitsOfEachOperand) {
  // 0x01000003 has low 24 bits 3: the top byte is ignored.
  EXPECT_EQ(Mul24<uint32_t>(0x01000003u, 5u, false), 15u);
  // Signed: 0x00ffffff is -1 in 24 bits.
  EXPECT_EQ(Mul24<int32_t>(0x00ffffff, 7, false), -7);
  // .hi: bits 16..47 of the 48-bit product 0xffffff * 0xffffff = 0xfffffe000001.
  EXPECT_EQ(Mul24<uint32_t>(0xffffffu, 0xffffffu, true), 0xfffffe00u);
}

TEST(PtxScalarRules, SadAddsTheAbsoluteDifference) {
  EXPECT_EQ(Sad<uint32_t>(3, 10, 100), 107u);
  EXPECT_EQ(Sad<int32_t>(-5, 5, 1), 11);
  EXPECT_EQ(Sad<int32_t>(kIntMin, kIntMax, 0), -1);  // |difference| = 2^32 - 1 wraps
}

TEST(PtxScalarRules, BitFieldExtractFollowsThePseudocode) {
  EXPECT_EQ(BitFieldExtract<uint32_t>(0xabcd1234u, 8, 8), 0x12u);
  EXPECT_EQ(BitFieldExtract<int32_t>(static_cast<int32_t>(0x0000f000u), 12, 4), -1);
  EXPECT_EQ(BitFieldExtract<int32_t>(0x00007000, 12, 4), 7);
  EXPECT_EQ(BitFieldExtract<uint32_t>(0xffffffffu, 3, 0), 0u);       // len 0
  EXPECT_EQ(BitFieldExtract<int32_t>(-1, 3, 0), 0);                   // len 0, signed: 0
  EXPECT_EQ(BitFieldExtract<uint32_t>(0x80000000u, 28, 16), 0x8u);    // runs past the msb
  // Signed and running past the msb: the sign bit is a[msb] and fills the rest.
  EXPECT_EQ(BitFieldExtract<int32_t>(kIntMin, 28, 16), static_cast<int32_t>(0xfffffff8u));
  // Position and length come from the low 8 bits only: 0x108 is position 8.
  EXPECT_EQ(BitFieldExtract<uint32_t>(0xabcd1234u, 0x108, 0x204), 0x2u);
  // Position past the width: unsigned gives 0, signed gives the sign everywhere.
  EXPECT_EQ(BitFieldExtract<uint32_t>(0xffffffffu, 40, 4), 0u);
  EXPECT_EQ(BitFieldExtract<int32_t>(kIntMin, 40, 4), -1);
  EXPECT_EQ(BitFieldExtract<uint64_t>(0xf00000000ull, 32, 4), 0xfull);
}

TEST(PtxScalarRules, BitFieldInsertStopsAtTheMsb) {
  EXPECT_EQ(BitFieldInsert<uint32_t>(0xfu, 0u, 4, 4), 0xf0u);
  EXPECT_EQ(BitFieldInsert<uint32_t>(0x0u, 0xffffffffu, 8, 8), 0xffff00ffu);
  EXPECT_EQ(BitFieldInsert<uint32_t>(0xffu, 0u, 28, 8), 0xf0000000u);
  EXPECT_EQ(BitFieldInsert<uint32_t>(0xffu, 0x12345678u, 4, 0), 0x12345678u);
  EXPECT_EQ(BitFieldInsert<uint32_t>(0xffu, 0x0u, 0x104, 0x104), 0xf0u);
  EXPECT_EQ(BitFieldInsert<uint64_t>(0x1ull, 0x0ull, 63, 1), 1ull << 63);
}

TEST(PtxScalarRules, FindMostSignificantBit) {
  EXPECT_EQ(FindMostSignificantBit<uint32_t>(0u, false), 0xffffffffu);
  EXPECT_EQ(FindMostSignificantBit<uint32_t>(1u, false), 0u);
  EXPECT_EQ(FindMostSignificantBit<uint32_t>(0x80000000u, false), 31u);
  EXPECT_EQ(FindMostSignificantBit<uint32_t>(0x80000000u, true), 0u);
  EXPECT_EQ(FindMostSignificantBit<uint32_t>(1u, true), 31u);
  EXPECT_EQ(FindMostSignificantBit<int32_t>(-1, false), 0xffffffffu);  // no non-sign bit
  EXPECT_EQ(FindMostSignificantBit<int32_t>(-2, false), 0u);
  EXPECT_EQ(FindMostSignificantBit<int32_t>(kIntMin, false), 30u);  // the highest 0 bit
  EXPECT_EQ(FindMostSignificantBit<int32_t>(kIntMax, false), 30u);
  EXPECT_EQ(FindMostSignificantBit<uint64_t>(1ull << 40, false), 40u);
}

TEST(PtxScalarRules, PermuteSelectsAndReplicatesBytes) {
  const uint32_t a = 0x33221100u, b = 0x77665544u;
  EXPECT_EQ(Permute(a, b, 0x3210u), a);
  EXPECT_EQ(Permute(a, b, 0x7654u), b);
  EXPECT_EQ(Permute(a, b, 0x0123u), 0x00112233u);
  EXPECT_EQ(Permute(a, b, 0x5140u), 0x55114400u);
  // Bit 3 of a selector replicates the chosen byte's sign: 0x80 -> 0xff, 0x7f -> 0x00.
  EXPECT_EQ(Permute(0x7f80u, 0u, 0x4448u), 0x000000ffu);
  EXPECT_EQ(Permute(0x7f80u, 0u, 0x4449u), 0x00000000u);
  EXPECT_EQ(Permute(0x7f80u, 0u, 0x4819u), 0x00ff7f00u);
}

TEST(PtxScalarRules, ComparisonsOrderedUnorderedAndUnsigned) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(Compare(CompareOp::kLt, nan, 1.0f));
  EXPECT_TRUE(Compare(CompareOp::kLtu, nan, 1.0f));
  EXPECT_FALSE(Compare(CompareOp::kNe, nan, nan));
  EXPECT_TRUE(Compare(CompareOp::kNeu, nan, nan));
  EXPECT_TRUE(Compare(CompareOp::kNan, 1.0f, nan));
  EXPECT_FALSE(Compare(CompareOp::kNum, 1.0f, nan));
  EXPECT_TRUE(Compare(CompareOp::kNum, 1.0f, 2.0f));
  EXPECT_TRUE(Compare(CompareOp::kEq, 0.0f, -0.0f));
  EXPECT_FALSE(Compare(CompareOp::kGeu, 1.0, 2.0));
  EXPECT_TRUE(Compare(CompareOp::kLt, int32_t{-1}, int32_t{0}));
  EXPECT_FALSE(Compare(CompareOp::kLo, int32_t{-1}, int32_t{0}));  // 0xffffffff > 0 unsigned
  EXPECT_TRUE(Compare(CompareOp::kHs, uint32_t{5}, uint32_t{5}));
  EXPECT_TRUE(Compare(CompareOp::kGt, uint32_t{0x80000000u}, uint32_t{1}));
  EXPECT_TRUE(Combine(BoolOp::kAnd, true, true));
  EXPECT_FALSE(Combine(BoolOp::kAnd, true, false));
  EXPECT_TRUE(Combine(BoolOp::kOr, false, true));
  EXPECT_TRUE(Combine(BoolOp::kXor, true, false));
  EXPECT_FALSE(Combine(BoolOp::kXor, true, true));
}

TEST(PtxScalarRules, IntegerConversions) {
  EXPECT_EQ((ConvertInteger<uint8_t, int32_t>(300, false)), 44);
  EXPECT_EQ((ConvertInteger<uint8_t, int32_t>(300, true)), 255);
  EXPECT_EQ((ConvertInteger<uint8_t, int32_t>(-5, true)), 0);
  EXPECT_EQ((ConvertInteger<int8_t, int32_t>(-300, true)), -128);
  EXPECT_EQ((ConvertInteger<int8_t, int32_t>(200, true)), 127);
  EXPECT_EQ((ConvertInteger<int64_t, int32_t>(-1, false)), -1);           // sign-extends
  EXPECT_EQ((ConvertInteger<uint64_t, uint32_t>(0xffffffffu, false)), 0xffffffffull);
  EXPECT_EQ((ConvertInteger<uint64_t, int32_t>(-1, false)), ~0ull);       // cvt.u64.s32
  EXPECT_EQ((ConvertInteger<uint32_t, int64_t>(-1, true)), 0u);
  EXPECT_EQ((ConvertInteger<int32_t, uint32_t>(0x80000000u, true)), kIntMax);
  EXPECT_EQ((ConvertInteger<int32_t, uint64_t>(1ull << 40, false)), 0);   // truncates
}

TEST(PtxScalarRules, ShuffleLanes) {
  // shfl.sync.down.b32 d, a, 16, 31 (c = 0x1f: one 32-lane segment, clamp 31).
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kDown, 3, 16, 0x1f).lane, 19u);
  EXPECT_TRUE(ShuffleSourceLane(ShuffleMode::kDown, 3, 16, 0x1f).in_range);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kDown, 20, 16, 0x1f).lane, 20u);  // own value
  EXPECT_FALSE(ShuffleSourceLane(ShuffleMode::kDown, 20, 16, 0x1f).in_range);
  // shfl.sync.up.b32 d, a, 1, 0: lane 0 has no source.
  EXPECT_FALSE(ShuffleSourceLane(ShuffleMode::kUp, 0, 1, 0).in_range);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kUp, 5, 1, 0).lane, 4u);
  // Width 16 (c = (32-16) << 8 | 31): segments of 16 lanes.
  const uint32_t c16 = (16u << 8) | 0x1f;
  EXPECT_FALSE(ShuffleSourceLane(ShuffleMode::kDown, 14, 4, c16).in_range);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kDown, 18, 4, c16).lane, 22u);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kIdx, 21, 3, c16).lane, 19u);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kBfly, 6, 1, 0x1f).lane, 7u);
  EXPECT_EQ(ShuffleSourceLane(ShuffleMode::kIdx, 9, 37, 0x1f).lane, 5u);  // b's low 5 bits
}

}  // namespace
}  // namespace vksim::ptx_exec
