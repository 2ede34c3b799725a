// BC1-BC5 decoding against the Khronos Data Format Specification's tables, written out a second
// time as the specification states them (tests/support/bc_reference.h: RGB0 = color0's channels
// as UNORM, then (2 RGB0 + RGB1) / 3 and so on, in floating point), over random blocks and, for the 8-bit
// channel blocks of BC3/BC4/BC5, every pair of endpoints with every code. libsquish (Debian's
// libsquish-dev) is a third, independent reader of the block layouts: its 8-bit output must lie
// within its own rounding of ours, and the test records that it is not exact, which is why it
// is not the decoder (graphics/bc_decoder.h).
#include "graphics/bc_decoder.h"

#include <gtest/gtest.h>
#include <squish.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "graphics/image_access.h"
#include "graphics/texel_conversion.h"
#include "tests/support/bc_reference.h"

namespace vksim::graphics {
namespace {

using Rgba = test::bc::Rgba;

const FormatInfo& Info(FormatId id) { return LookUpFormat(id); }

// The reference's description of a table format.
test::bc::Layout LayoutOf(const FormatInfo& format) {
  test::bc::Layout layout{test::bc::Kind::kBc1Rgb, format.channels[0].numeric == NumericFormat::kSnorm,
                          format.is_srgb()};
  switch (format.encoding) {
    case Encoding::kBc1:
      layout.kind = format.channel_count == 4 ? test::bc::Kind::kBc1Rgba : test::bc::Kind::kBc1Rgb;
      break;
    case Encoding::kBc2: layout.kind = test::bc::Kind::kBc2; break;
    case Encoding::kBc3: layout.kind = test::bc::Kind::kBc3; break;
    case Encoding::kBc4: layout.kind = test::bc::Kind::kBc4; break;
    case Encoding::kBc5: layout.kind = test::bc::Kind::kBc5; break;
    case Encoding::kBc6h:
      layout.kind = test::bc::Kind::kBc6h;
      layout.is_signed = format.channels[0].numeric == NumericFormat::kSfloat;
      break;
    case Encoding::kBc7: layout.kind = test::bc::Kind::kBc7; break;
    case Encoding::kChannels:
    case Encoding::kSharedExponent:
    case Encoding::kAstc:
      ADD_FAILURE() << format.name << " is not a BC format";
  }
  return layout;
}

Rgba Spec(const FormatInfo& format, const uint8_t* b, unsigned texel) {
  return test::bc::SpecTexel(LayoutOf(format), b, texel);
}
double SpecChannel(const uint8_t* b, unsigned texel, bool is_signed) {
  return test::bc::SpecChannel(b, texel, is_signed);
}

Rgba Decoded(const FormatInfo& format, const uint8_t* block, unsigned texel) {
  return DecodeBcTexel(format, reinterpret_cast<const std::byte*>(block), texel % 4, texel / 4).f;
}

std::vector<FormatId> BcFormats() {
  std::vector<FormatId> formats;
  for (const FormatInfo& f : SupportedFormats()) {
    if (IsBcEncoding(f.encoding)) formats.push_back(f.id);
  }
  return formats;
}

TEST(BcDecoderTest, TheTableHasEveryBcFormat) {
  EXPECT_EQ(BcFormats().size(), 16u);
  EXPECT_EQ(Info(FormatId::kBC1_RGB_UNORM_BLOCK).texel_bytes, 8);
  EXPECT_EQ(Info(FormatId::kBC4_SNORM_BLOCK).texel_bytes, 8);
  EXPECT_EQ(Info(FormatId::kBC3_SRGB_BLOCK).texel_bytes, 16);
  EXPECT_EQ(Info(FormatId::kBC5_SNORM_BLOCK).texel_bytes, 16);
  // The registry of Debian 12 calls BC4/BC5_SNORM's components SRGB; the table says SNORM.
  EXPECT_EQ(Info(FormatId::kBC4_SNORM_BLOCK).channels[0].numeric, NumericFormat::kSnorm);
  EXPECT_FALSE(Info(FormatId::kBC5_SNORM_BLOCK).is_srgb());
  EXPECT_TRUE(Info(FormatId::kBC1_RGBA_SRGB_BLOCK).is_srgb());
}

class BcEveryFormatTest : public ::testing::TestWithParam<FormatId> {};

TEST_P(BcEveryFormatTest, RandomBlocksDecodeAsTheSpecTablesSay) {
  const FormatInfo& format = Info(GetParam());
  std::mt19937_64 random(static_cast<uint64_t>(GetParam()));
  std::array<uint8_t, 16> block{};
  // BC6H and BC7 have their own test of every mode and partition (bptc_decoder_test.cpp).
  const bool bptc = format.encoding == Encoding::kBc6h || format.encoding == Encoding::kBc7;
  for (int n = 0; n < (bptc ? 2000 : 20000); ++n) {
    for (uint8_t& b : block) b = static_cast<uint8_t>(random());
    if (n % 4 == 0) block[2] = block[0], block[3] = block[1];  // equal endpoints: BC1's 3-color mode
    for (unsigned texel = 0; texel < 16; ++texel) {
      const Rgba got = Decoded(format, block.data(), texel), want = Spec(format, block.data(), texel);
      for (unsigned c = 0; c < 4; ++c) {
        ASSERT_NEAR(got[c], want[c], 1e-12) << format.name << " block " << n << " texel " << texel << " c " << c;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, BcEveryFormatTest, ::testing::ValuesIn(BcFormats()),
                         [](const auto& param_info) { return std::string(LookUpFormat(param_info.param).name); });

// A BC1 block with the given endpoints whose texel t carries code t % 4.
std::array<uint8_t, 8> Bc1Block(uint16_t color0, uint16_t color1) {
  std::array<uint8_t, 8> b{};
  b[0] = static_cast<uint8_t>(color0), b[1] = static_cast<uint8_t>(color0 >> 8);
  b[2] = static_cast<uint8_t>(color1), b[3] = static_cast<uint8_t>(color1 >> 8);
  for (unsigned i = 4; i < 8; ++i) b[i] = 0xE4;  // codes 0, 1, 2, 3 in each byte
  return b;
}

TEST(BcDecoderTest, Bc1ThreeColorModeMakesCode3BlackOpaqueForRgbTransparentForRgba) {
  const auto block = Bc1Block(0x0000, 0xFFFF);  // color0 <= color1
  const Rgba rgb = Decoded(Info(FormatId::kBC1_RGB_UNORM_BLOCK), block.data(), 3);
  const Rgba rgba = Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), block.data(), 3);
  EXPECT_EQ(rgb, (Rgba{0, 0, 0, 1}));
  EXPECT_EQ(rgba, (Rgba{0, 0, 0, 0}));
  // Code 2 is the midpoint in this mode, and codes 0-2 are opaque in both formats.
  EXPECT_EQ(Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), block.data(), 2), (Rgba{0.5, 0.5, 0.5, 1}));
  EXPECT_EQ(Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), block.data(), 1), (Rgba{1, 1, 1, 1}));
  // Equal endpoints are three-color mode too (color0 > color1 is false).
  const auto equal = Bc1Block(0x1234, 0x1234);
  EXPECT_EQ(Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), equal.data(), 3)[3], 0.0);
}

TEST(BcDecoderTest, Bc1FourColorModeMixesInThirdsOfTheUnormEndpoints) {
  const auto block = Bc1Block(0xFFFF, 0x0000);
  const Rgba c2 = Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), block.data(), 2);
  const Rgba c3 = Decoded(Info(FormatId::kBC1_RGBA_UNORM_BLOCK), block.data(), 3);
  EXPECT_EQ(c2, (Rgba{2.0 / 3, 2.0 / 3, 2.0 / 3, 1}));
  EXPECT_EQ(c3, (Rgba{1.0 / 3, 1.0 / 3, 1.0 / 3, 1}));
  // 5-bit red 1 is 1/31 exactly, not an 8-bit approximation (8/255).
  const auto small = Bc1Block(1 << 11, 0);
  EXPECT_EQ(Decoded(Info(FormatId::kBC1_RGB_UNORM_BLOCK), small.data(), 0)[0], 1.0 / 31);
}

TEST(BcDecoderTest, Bc2AndBc3ColorsAlwaysUseFourColors) {
  std::array<uint8_t, 16> block{};
  const auto color = Bc1Block(0x0000, 0xFFFF);  // three-color order in BC1
  std::memcpy(block.data() + 8, color.data(), 8);
  for (FormatId id : {FormatId::kBC2_UNORM_BLOCK, FormatId::kBC3_UNORM_BLOCK}) {
    const Rgba c3 = Decoded(Info(id), block.data(), 3);
    EXPECT_NEAR(c3[0], 2.0 / 3, 1e-15) << Info(id).name;  // (RGB0 + 2 RGB1) / 3, not black
  }
}

TEST(BcDecoderTest, Bc2AlphaIsFourExplicitBitsPerTexel) {
  std::array<uint8_t, 16> block{};
  for (unsigned i = 0; i < 8; ++i) block[i] = static_cast<uint8_t>((2 * i) | ((2 * i + 1) << 4));
  for (unsigned texel = 0; texel < 16; ++texel) {
    EXPECT_EQ(Decoded(Info(FormatId::kBC2_UNORM_BLOCK), block.data(), texel)[3], texel / 15.0);
  }
}

// Every endpoint pair with every code, for the 8-bit channel blocks.
TEST(BcDecoderTest, ChannelBlocksMatchTheSpecForEveryEndpointPairAndCode) {
  std::array<uint8_t, 16> block{};
  // Codes 0..7 in texels 0..7 and again in 8..15: 3-bit fields from bit 16.
  uint64_t codes = 0;
  for (unsigned t = 0; t < 16; ++t) codes |= uint64_t{t % 8} << (3 * t);
  for (unsigned i = 0; i < 6; ++i) block[2 + i] = static_cast<uint8_t>(codes >> (8 * i));
  for (FormatId id : {FormatId::kBC4_UNORM_BLOCK, FormatId::kBC4_SNORM_BLOCK}) {
    const FormatInfo& format = Info(id);
    for (unsigned e0 = 0; e0 < 256; ++e0) {
      for (unsigned e1 = 0; e1 < 256; ++e1) {
        block[0] = static_cast<uint8_t>(e0), block[1] = static_cast<uint8_t>(e1);
        for (unsigned texel = 0; texel < 8; ++texel) {
          const double got = Decoded(format, block.data(), texel)[0];
          ASSERT_NEAR(got, SpecChannel(block.data(), texel, id == FormatId::kBC4_SNORM_BLOCK), 1e-12)
              << format.name << " endpoints " << e0 << ", " << e1 << " code " << texel;
          ASSERT_GE(got, id == FormatId::kBC4_SNORM_BLOCK ? -1.0 : 0.0);
          ASSERT_LE(got, 1.0);
        }
      }
    }
  }
  // Signed: -128 and -127 are both -1; six-value mode ends in -1 and 1.
  block[0] = 0x80, block[1] = 0x7F;  // -128 <= 127: six values
  EXPECT_EQ(Decoded(Info(FormatId::kBC4_SNORM_BLOCK), block.data(), 0)[0], -1.0);
  EXPECT_EQ(Decoded(Info(FormatId::kBC4_SNORM_BLOCK), block.data(), 6)[0], -1.0);
  EXPECT_EQ(Decoded(Info(FormatId::kBC4_SNORM_BLOCK), block.data(), 7)[0], 1.0);
  // Unsigned 128 > 127: eight values, the last (128 + 6 * 127) / 7 / 255.
  EXPECT_EQ(Decoded(Info(FormatId::kBC4_UNORM_BLOCK), block.data(), 7)[0], (128 + 6 * 127) / (7.0 * 255));
  // BC4 reads (R, 0, 0, 1); BC5 (R, G, 0, 1) with G from the second block.
  EXPECT_EQ(Decoded(Info(FormatId::kBC4_UNORM_BLOCK), block.data(), 1), (Rgba{127 / 255.0, 0, 0, 1}));
  block[8] = 255, block[9] = 0;
  EXPECT_EQ(Decoded(Info(FormatId::kBC5_UNORM_BLOCK), block.data(), 0), (Rgba{128 / 255.0, 1, 0, 1}));
}

TEST(BcDecoderTest, SrgbFormatsDecodeTheEncodedMixThenConvertToLinear) {
  const auto block = Bc1Block(0xFFFF, 0x0000);
  const Rgba linear = Decoded(Info(FormatId::kBC1_RGB_SRGB_BLOCK), block.data(), 2);
  EXPECT_EQ(linear[0], SrgbToLinear(2.0 / 3));
  std::array<uint8_t, 16> bc3{};
  bc3[0] = 51, bc3[1] = 51;
  std::memcpy(bc3.data() + 8, block.data(), 8);
  EXPECT_EQ(Decoded(Info(FormatId::kBC3_SRGB_BLOCK), bc3.data(), 0)[3], 51 / 255.0);  // alpha linear
}

TEST(BcDecoderTest, ImageReadsAddressTheirBlockAndTexel) {
  // An 8x8 BC4 image: 2x2 blocks; block (bx, by) has both endpoints 10 * (2 by + bx) + 1, so
  // every texel of it reads that value.
  const FormatInfo& format = Info(FormatId::kBC4_UNORM_BLOCK);
  std::vector<std::byte> data(4 * 8);
  for (unsigned b = 0; b < 4; ++b) data[b * 8] = data[b * 8 + 1] = std::byte(10 * b + 1);
  SubresourceView view{&format, data.data(), 8, 8, 1, 16, 32};
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      EXPECT_EQ(ReadTexel(view, x, y, 0, kAspectColor).f[0], (10 * (2 * (y / 4) + x / 4) + 1) / 255.0);
    }
  }
}

// libsquish decodes to 8 bits: bit-replicated endpoints and truncated integer mixes. Its texels
// must lie within that rounding of the spec's values (1.5/255; measured at most 1.37/255) for
// BC1-BC3, which a misread layout could not, and it is not exact. (Debian's squish 1.15 decodes
// blocks flagged kBc4 or kBc5 as DXT1 colors, so it is no check of BC4/BC5; BC3's alpha block,
// which squish does decode, has BC4's unsigned layout.)
TEST(BcDecoderTest, LibsquishAgreesWithinItsEightBitRoundingButIsNotExact) {
  struct Case {
    FormatId format;
    int flags;
    unsigned channels;  // components squish decodes that the format has
  };
  const Case cases[] = {{FormatId::kBC1_RGBA_UNORM_BLOCK, squish::kDxt1, 4},
                        {FormatId::kBC2_UNORM_BLOCK, squish::kDxt3, 4},
                        {FormatId::kBC3_UNORM_BLOCK, squish::kDxt5, 4}};
  std::mt19937_64 random(7);
  for (const Case& c : cases) {
    const FormatInfo& format = Info(c.format);
    double worst = 0;
    std::array<uint8_t, 16> block{};
    for (int n = 0; n < 20000; ++n) {
      for (uint8_t& b : block) b = static_cast<uint8_t>(random());
      std::array<uint8_t, 64> rgba{};
      squish::Decompress(rgba.data(), block.data(), c.flags);
      for (unsigned texel = 0; texel < 16; ++texel) {
        const Rgba ours = Decoded(format, block.data(), texel);
        for (unsigned ch = 0; ch < c.channels; ++ch) {
          const double difference = std::fabs(rgba[texel * 4 + ch] - ours[ch] * 255);
          worst = std::max(worst, difference);
          ASSERT_LE(difference, 1.5) << format.name << " block " << n << " texel " << texel << " channel " << ch;
        }
      }
    }
    EXPECT_GT(worst, 0.5) << format.name << ": squish decodes exactly; it could be the decoder";
    std::printf("libsquish vs the spec, %s: at most %.3f/255\n", format.name, worst);
  }
}

}  // namespace
}  // namespace vksim::graphics
