// BC6H and BC7 decoding (graphics/bptc_decoder.h) against the Data Format Specification's BPTC
// rules written out a second time, differently (tests/support/bptc_reference.h: a bit string cut
// by position, the spec's digit grids and format strings), on random blocks of every mode with
// every partition, rotation and index selection, plus blocks worked out by hand from the spec.
#include "graphics/bptc_decoder.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "graphics/bc_decoder.h"
#include "graphics/texel_conversion.h"
#include "tests/support/bptc_reference.h"

namespace vksim::graphics {
namespace {

using Block = std::array<uint8_t, 16>;
using Rgba = test::bptc::Rgba;

const std::byte* Bytes(const Block& b) { return reinterpret_cast<const std::byte*>(b.data()); }

// Writes fields into a block from bit 0 up, each value's lowest bit first.
class BlockWriter {
 public:
  BlockWriter& Put(uint64_t value, unsigned count) {
    for (unsigned i = 0; i < count; ++i, ++position_) {
      if ((value >> i) & 1u) block_[position_ / 8] |= static_cast<uint8_t>(1u << (position_ % 8));
    }
    return *this;
  }
  const Block& block() const { return block_; }
  unsigned position() const { return position_; }

 private:
  Block block_{};
  unsigned position_ = 0;
};

void SetBits(Block& b, unsigned start, unsigned count, uint64_t value) {
  test::bptc::SetBits(b.data(), static_cast<int>(start), static_cast<int>(count), value);
}

void ExpectSameTexels(const Block& b, bool srgb_or_signed, bool bc7, const char* what) {
  for (unsigned t = 0; t < 16; ++t) {
    const Texel got = bc7 ? DecodeBc7Texel(Bytes(b), t, srgb_or_signed) : DecodeBc6hTexel(Bytes(b), t, srgb_or_signed);
    const Rgba want = bc7 ? test::bptc::Bc7Texel(b.data(), static_cast<int>(t), srgb_or_signed)
                          : test::bptc::Bc6hTexel(b.data(), static_cast<int>(t), srgb_or_signed);
    for (unsigned c = 0; c < 4; ++c) {
      ASSERT_NEAR(got.f[c], want[c], 1e-12) << what << " texel " << t << " channel " << c;
    }
  }
}

TEST(BptcDecoderTest, Bc7RandomBlocksOfEveryModeAndPartitionMatchTheReference) {
  std::mt19937_64 random(12);
  for (unsigned mode = 0; mode < 8; ++mode) {
    const int partitions = 1 << test::bptc::kBc7PartitionBits[mode];
    for (int partition = 0; partition < partitions; ++partition) {
      for (int n = 0; n < (partitions == 1 ? 1500 : 25); ++n) {
        Block b;
        for (uint8_t& byte : b) byte = static_cast<uint8_t>(random());
        test::bptc::SetBc7Mode(b.data(), static_cast<int>(mode), partition);
        for (bool srgb : {false, true}) {
          ExpectSameTexels(b, srgb, true, ("BC7 mode " + std::to_string(mode) + " partition " +
                                           std::to_string(partition) + (srgb ? " sRGB" : "")).c_str());
        }
      }
    }
  }
}

TEST(BptcDecoderTest, Bc6hRandomBlocksOfEveryModeAndPartitionMatchTheReference) {
  std::mt19937_64 random(6);
  for (int m = 0; m < 14; ++m) {
    const bool two_subsets = test::bptc::kBc6hModeTexts[m].partition_bits != 0;
    for (int partition = 0; partition < (two_subsets ? 32 : 1); ++partition) {
      for (int n = 0; n < (two_subsets ? 40 : 1200); ++n) {
        Block b;
        for (uint8_t& byte : b) byte = static_cast<uint8_t>(random());
        test::bptc::SetBc6hMode(b.data(), m, partition);
        for (bool is_signed : {false, true}) {
          ExpectSameTexels(b, is_signed, false, ("BC6H mode " + std::to_string(test::bptc::kBc6hModeTexts[m].mode) + " partition " +
                                                 std::to_string(partition) + (is_signed ? " signed" : "")).c_str());
        }
      }
    }
  }
}

// Mode 6: one subset, RGBA 7.7.7.7 with per-endpoint P-bits, 4-bit indices (the anchor 3 bits).
TEST(BptcDecoderTest, Bc7Mode6ByHand) {
  BlockWriter w;
  w.Put(1u << 6, 7);
  for (unsigned c = 0; c < 4; ++c) w.Put(c == 1 ? 0 : 127, 7).Put(c == 1 ? 127 : 0, 7);  // R, G, B, A
  w.Put(1, 1).Put(0, 1);  // P-bits of endpoints 0 and 1
  w.Put(0, 3).Put(15, 4).Put(7, 4);  // texel 0 index 0 (anchor), texel 1 index 15, texel 2 index 7
  ASSERT_EQ(w.position(), 7 + 56 + 2 + 3 + 8u);
  const Block& b = w.block();
  // Endpoint 0 is (127 << 1 | 1) = 255 for R, B, A and (0 << 1 | 1) = 1 for G; endpoint 1 is 0,
  // and 254 for G.
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 0, false).f, (std::array<double, 4>{1, 1 / 255.0, 1, 1}));
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 1, false).f, (std::array<double, 4>{0, 254 / 255.0, 0, 0}));
  // Weight 30: ((64 - 30) * 255 + 30 * 0 + 32) >> 6 = 135; G: (34 * 1 + 30 * 254 + 32) >> 6 = 120.
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 2, false).f,
            (std::array<double, 4>{135 / 255.0, 120 / 255.0, 135 / 255.0, 135 / 255.0}));
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 2, true).f[0], SrgbToLinear(135 / 255.0));
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 2, true).f[3], 135 / 255.0);  // alpha stays linear
}

// Mode 4: rotation 1 (swap R and A) and index selection 1 (colour from the 3-bit indices).
TEST(BptcDecoderTest, Bc7Mode4RotatesAndSelectsIndicesByHand) {
  BlockWriter v;
  v.Put(1u << 4, 5).Put(1, 2).Put(1, 1);                      // mode 4, rotation 1, index selection 1
  for (unsigned c = 0; c < 3; ++c) v.Put(0, 5).Put(31, 5);  // colour 0 -> 0, colour 1 -> 255
  v.Put(63, 6).Put(0, 6);                                     // alpha 0 -> 255, alpha 1 -> 0
  v.Put(0, 1).Put(3, 2);  // primary (2-bit) indices: texel 0 (anchor) 0, texel 1 index 3
  for (unsigned t = 2; t < 16; ++t) v.Put(0, 2);
  ASSERT_EQ(v.position(), 5 + 2 + 1 + 30 + 12 + 31u);
  v.Put(0, 2).Put(4, 3);  // secondary (3-bit) indices: texel 0 anchor 0, texel 1 index 4
  const Block& b = v.block();
  // Texel 1: colour from index 4 (weight 37): (27 * 0 + 37 * 255 + 32) >> 6 = 147; alpha from
  // index 3 (weight 64): 0. Then R and A swap.
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 1, false).f, (std::array<double, 4>{0, 147 / 255.0, 147 / 255.0, 147 / 255.0}));
  // Texel 0: colour 0, alpha 255, swapped.
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 0, false).f, (std::array<double, 4>{1, 0, 0, 0}));
}

TEST(BptcDecoderTest, Bc7ReservedModeDecodesToTransparentBlack) {
  Block b;
  b.fill(0xFF);
  b[0] = 0;
  EXPECT_EQ(DecodeBc7Texel(Bytes(b), 5, false).f, (std::array<double, 4>{0, 0, 0, 0}));
}

// Mode 3 (m = 00011): one subset, plain 10-bit endpoints, 4-bit indices.
TEST(BptcDecoderTest, Bc6hMode3UnsignedAndSignedByHand) {
  BlockWriter w;
  w.Put(3, 5).Put(1023, 10).Put(0, 10).Put(512, 10);  // e0 = (1023, 0, 512)
  w.Put(0, 10).Put(1023, 10).Put(0, 10);               // e1 = (0, 1023, 0)
  w.Put(0, 3).Put(15, 4).Put(8, 4);                    // texels 0, 1, 2: indices 0, 15, 8
  const Block& b = w.block();
  // Unsigned: 1023 is the maximum -> 0xFFFF -> 0xFFFF * 31 / 64 = 0x7BFF = 65504.
  const Texel t0 = DecodeBc6hTexel(Bytes(b), 0, false);
  EXPECT_EQ(t0.f[0], 65504.0);
  EXPECT_EQ(t0.f[1], 0.0);
  // 512 -> ((512 << 15) + 0x4000) >> 9 = 32800 -> 32800 * 31 >> 6 = 15887 = 0x3E0F: 1.514648...
  EXPECT_EQ(t0.f[2], HalfBitsToFloat(0x3E0F));
  EXPECT_EQ(t0.f[3], 1.0);
  EXPECT_EQ(DecodeBc6hTexel(Bytes(b), 1, false).f[1], 65504.0);
  // Index 8 (weight 34): R ((30 * 65535 + 32) >> 6) = 30720 -> 30720 * 31 >> 6 = 14880 = 0x3A20
  // = 0.765625.
  EXPECT_EQ(DecodeBc6hTexel(Bytes(b), 2, false).f[0], 0.765625);
  // Signed: 1023 is -1 -> -(((1 << 15) + 0x4000) >> 9) = -96 -> -(96 * 31 >> 5) = -93:
  // half 0x805D; 512 is -512 <= -511 -> -0x7FFF -> -(0x7FFF * 31 >> 5) = -0x7BFF = -65504.
  const Texel s0 = DecodeBc6hTexel(Bytes(b), 0, true);
  EXPECT_EQ(s0.f[0], HalfBitsToFloat(0x805D));
  EXPECT_EQ(s0.f[2], -65504.0);
}

// Mode 15 (m = 01111): 16-bit endpoint 0 with its bits 10-15 stored reversed, 4-bit deltas.
TEST(BptcDecoderTest, Bc6hMode15ReadsReversedHighBitsAndAddsDeltas) {
  BlockWriter w;
  // r0 = 0b100000 << 10 | 1: its bit 15 comes first in the reversed field r0[10:15].
  w.Put(15, 5).Put(1, 10).Put(0, 10).Put(0, 10);
  w.Put(2, 4).Put(0b000001, 6);  // r1 delta +2; r0[10:15]: first bit read is r0's bit 15
  w.Put(0, 4).Put(0, 6).Put(0, 4).Put(0, 6);
  w.Put(0, 3).Put(15, 4);  // texel 0 index 0, texel 1 index 15
  const Block& b = w.block();
  // Unsigned, 16-bit endpoints are not unquantized: r0 = 0x8001 -> 0x8001 * 31 >> 6 = 0x3E00
  // (1.5); r1 = 0x8001 + 2 -> 0x8003 * 31 >> 6 = 0x3E01. Read unreversed, r0 would be 0x0401.
  EXPECT_EQ(DecodeBc6hTexel(Bytes(b), 0, false).f[0], 1.5);
  EXPECT_EQ(DecodeBc6hTexel(Bytes(b), 1, false).f[0], HalfBitsToFloat(0x3E01));
}

TEST(BptcDecoderTest, Bc6hReservedModesDecodeToOpaqueBlack) {
  for (unsigned mode : {19u, 23u, 27u, 31u}) {
    Block b;
    b.fill(0xA5);
    SetBits(b, 0, 5, mode);
    for (bool is_signed : {false, true}) {
      EXPECT_EQ(DecodeBc6hTexel(Bytes(b), 3, is_signed).f, (std::array<double, 4>{0, 0, 0, 1})) << mode;
    }
  }
}

TEST(BptcDecoderTest, TheFormatTableReadsBc6hAndBc7ThroughTheBcEntryPoint) {
  const FormatInfo& bc7 = LookUpFormat(FormatId::kBC7_SRGB_BLOCK);
  const FormatInfo& bc6 = LookUpFormat(FormatId::kBC6H_SFLOAT_BLOCK);
  EXPECT_TRUE(IsBcEncoding(bc7.encoding));
  EXPECT_TRUE(bc7.is_srgb());
  EXPECT_EQ(bc6.texel_class(kAspectColor), TexelClass::kFloat);
  EXPECT_EQ(bc6.texel_bytes, 16);
  Block b;
  b.fill(0x5C);
  for (unsigned t = 0; t < 16; ++t) {
    EXPECT_EQ(DecodeBcTexel(bc7, Bytes(b), t % 4, t / 4).f, DecodeBc7Texel(Bytes(b), t, true).f);
    EXPECT_EQ(DecodeBcTexel(bc6, Bytes(b), t % 4, t / 4).f, DecodeBc6hTexel(Bytes(b), t, true).f);
  }
}

}  // namespace
}  // namespace vksim::graphics
