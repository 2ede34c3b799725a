// The format table: layouts of representative formats spelled out bit by bit from the spec's
// format descriptions, and every supported format's decode/encode round trip.
#include "graphics/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

const FormatInfo& Info(FormatId format) { return LookUpFormat(format); }

template <typename T>
std::vector<std::byte> Bytes(T value) {
  std::vector<std::byte> bytes(sizeof(T));
  std::memcpy(bytes.data(), &value, sizeof(T));
  return bytes;
}

TEST(FormatTableTest, ListsEveryAdvertisedFamily) {
  // Which VkFormats are (not) supported is vulkan/format_map's test; here: the ids are dense.
  EXPECT_EQ(SupportedFormats().size(), 173u);
  EXPECT_EQ(kFormatCount, 173u);
  for (size_t i = 0; i < SupportedFormats().size(); ++i) {
    EXPECT_EQ(SupportedFormats()[i].id, static_cast<FormatId>(i)) << SupportedFormats()[i].name;
  }
  EXPECT_STREQ(Info(FormatId::kR8G8B8A8_SRGB).name, "R8G8B8A8_SRGB");
}

TEST(FormatTableTest, SizesAndBlocks) {
  EXPECT_EQ(Info(FormatId::kR8G8B8_UNORM).texel_bytes, 3);
  EXPECT_EQ(Info(FormatId::kR64G64B64A64_UINT).texel_bytes, 32);
  EXPECT_EQ(Info(FormatId::kD32_SFLOAT_S8_UINT).texel_bytes, 8);
  EXPECT_EQ(Info(FormatId::kX8_D24_UNORM_PACK32).texel_bytes, 4);
  const FormatInfo& astc = Info(FormatId::kASTC_10x6_UNORM_BLOCK);
  EXPECT_EQ(astc.texel_bytes, 16);
  EXPECT_EQ(astc.block_width, 10);
  EXPECT_EQ(astc.block_height, 6);
  EXPECT_TRUE(astc.compressed());
  EXPECT_TRUE(Info(FormatId::kASTC_4x4_SRGB_BLOCK).is_srgb());
  EXPECT_FALSE(Info(FormatId::kASTC_4x4_UNORM_BLOCK).is_srgb());
}

TEST(FormatLayoutTest, NonPackedChannelsFollowNameOrderInMemory) {
  std::byte texel[4] = {std::byte{0xFF}, std::byte{0x00}, std::byte{0x80}, std::byte{0x33}};
  Texel rgba = DecodeTexel(Info(FormatId::kR8G8B8A8_UNORM), texel, kAspectColor);
  EXPECT_EQ(rgba.f[0], 1.0);
  EXPECT_EQ(rgba.f[1], 0.0);
  EXPECT_EQ(rgba.f[2], 128 / 255.0);
  EXPECT_EQ(rgba.f[3], 0x33 / 255.0);
  Texel bgra = DecodeTexel(Info(FormatId::kB8G8R8A8_UNORM), texel, kAspectColor);
  EXPECT_EQ(bgra.f[2], 1.0);  // B first in memory
  EXPECT_EQ(bgra.f[0], 128 / 255.0);
  Texel r8 = DecodeTexel(Info(FormatId::kR8_SINT), texel, kAspectColor);
  EXPECT_EQ(static_cast<int64_t>(r8.i[0]), -1);
  EXPECT_EQ(r8.i[1], 0u);  // missing components read (0, 0, 0, 1)
  EXPECT_EQ(r8.i[3], 1u);
  Texel rg = DecodeTexel(Info(FormatId::kR8G8_SNORM), texel, kAspectColor);
  EXPECT_EQ(rg.f[0], -1 / 127.0);
  EXPECT_EQ(rg.f[3], 1.0);
}

TEST(FormatLayoutTest, PackedChannelsFollowNameOrderFromTheTopBit) {
  // A2B10G10R10: R in bits 0-9, G 10-19, B 20-29, A 30-31.
  const uint32_t word = 0x3FFu | (0x200u << 10) | (0u << 20) | (2u << 30);
  auto bytes = Bytes(word);
  Texel t = DecodeTexel(Info(FormatId::kA2B10G10R10_UNORM_PACK32), bytes.data(), kAspectColor);
  EXPECT_EQ(t.f[0], 1.0);
  EXPECT_EQ(t.f[1], 512 / 1023.0);
  EXPECT_EQ(t.f[2], 0.0);
  EXPECT_EQ(t.f[3], 2 / 3.0);
  Texel argb = DecodeTexel(Info(FormatId::kA2R10G10B10_UINT_PACK32), bytes.data(), kAspectColor);
  EXPECT_EQ(argb.i[2], 0x3FFu);  // B in the low bits
  // R5G6B5: R in bits 11-15, G 5-10, B 0-4.
  auto bytes565 = Bytes(static_cast<uint16_t>((31u << 11) | (1u << 5) | 0u));
  Texel c565 = DecodeTexel(Info(FormatId::kR5G6B5_UNORM_PACK16), bytes565.data(), kAspectColor);
  EXPECT_EQ(c565.f[0], 1.0);
  EXPECT_EQ(c565.f[1], 1 / 63.0);
  EXPECT_EQ(c565.f[2], 0.0);
  // A1R5G5B5: A is bit 15.
  auto bytes1555 = Bytes(static_cast<uint16_t>(0x8000u | 31u));
  Texel c1555 = DecodeTexel(Info(FormatId::kA1R5G5B5_UNORM_PACK16), bytes1555.data(), kAspectColor);
  EXPECT_EQ(c1555.f[3], 1.0);
  EXPECT_EQ(c1555.f[2], 1.0);
  EXPECT_EQ(c1555.f[0], 0.0);
  // R4G4: R in bits 4-7.
  std::byte r4g4[1] = {std::byte{0xF0}};
  EXPECT_EQ(DecodeTexel(Info(FormatId::kR4G4_UNORM_PACK8), r4g4, kAspectColor).f[0], 1.0);
  // B10G11R11: R in bits 0-10, G 11-21, B 22-31 (spec's format description).
  const uint32_t rgb = (15u << 6) | ((14u << 6) << 11) | ((16u << 5) << 22);
  auto bytes111110 = Bytes(rgb);
  Texel f = DecodeTexel(Info(FormatId::kB10G11R11_UFLOAT_PACK32), bytes111110.data(), kAspectColor);
  EXPECT_EQ(f.f[0], 1.0);
  EXPECT_EQ(f.f[1], 0.5);
  EXPECT_EQ(f.f[2], 2.0);
  EXPECT_EQ(f.f[3], 1.0);
  // Regression: R has 11 bits (Debian 12's vk.xml says 10, which read R from bits 1-10): the
  // lowest mantissa bit of R counts, and G's field starts at bit 11.
  const uint32_t odd = (15u << 6) | 1u;  // 1 + 1/64
  EXPECT_EQ(DecodeTexel(Info(FormatId::kB10G11R11_UFLOAT_PACK32), Bytes(odd).data(), kAspectColor).f[0],
            1.0 + 1.0 / 64);
  EXPECT_EQ(Info(FormatId::kB10G11R11_UFLOAT_PACK32).channels[2].bit_width, 11);
  EXPECT_EQ(Info(FormatId::kB10G11R11_UFLOAT_PACK32).channels[2].bit_offset, 0);
}

TEST(FormatLayoutTest, SrgbAlphaIsLinear) {
  std::byte texel[4] = {std::byte{188}, std::byte{0}, std::byte{255}, std::byte{188}};
  Texel t = DecodeTexel(Info(FormatId::kR8G8B8A8_SRGB), texel, kAspectColor);
  EXPECT_DOUBLE_EQ(t.f[0], SrgbToLinear(188 / 255.0));
  EXPECT_EQ(t.f[2], 1.0);
  EXPECT_EQ(t.f[3], 188 / 255.0);
}

TEST(FormatLayoutTest, DepthAndStencilAspectsAreSeparate) {
  const FormatInfo& d24s8 = Info(FormatId::kD24_UNORM_S8_UINT);
  EXPECT_EQ(d24s8.aspects, kAspectDepth | kAspectStencil);
  auto bytes = Bytes(0xAB000000u | 0x7FFFFFu);
  Texel depth = DecodeTexel(d24s8, bytes.data(), kAspectDepth);
  EXPECT_EQ(depth.f[0], static_cast<double>(0x7FFFFF) / 0xFFFFFF);
  Texel stencil = DecodeTexel(d24s8, bytes.data(), kAspectStencil);
  EXPECT_EQ(stencil.i[0], 0xABu);
  // Writing the stencil aspect leaves depth alone, and the other way round.
  Texel s;
  s.i[0] = 0x12;
  EncodeTexel(d24s8, s, bytes.data(), kAspectStencil);
  uint32_t word = 0;
  std::memcpy(&word, bytes.data(), 4);
  EXPECT_EQ(word, 0x127FFFFFu);
  Texel d;
  d.f[0] = 1.0;
  EncodeTexel(d24s8, d, bytes.data(), kAspectDepth);
  std::memcpy(&word, bytes.data(), 4);
  EXPECT_EQ(word, 0x12FFFFFFu);
  // X8_D24: depth in the low 24 bits, the top byte untouched.
  auto x8 = Bytes(0xCD000000u);
  d.f[0] = 0.5;
  EncodeTexel(Info(FormatId::kX8_D24_UNORM_PACK32), d, x8.data(), kAspectDepth);
  std::memcpy(&word, x8.data(), 4);
  EXPECT_EQ(word, 0xCD000000u | 0x800000u);
  // Buffer copies of one aspect use the spec's layouts.
  EXPECT_EQ(CopyFormatOfAspect(d24s8, kAspectDepth).id, FormatId::kX8_D24_UNORM_PACK32);
  EXPECT_EQ(CopyFormatOfAspect(d24s8, kAspectStencil).id, FormatId::kS8_UINT);
  EXPECT_EQ(CopyFormatOfAspect(Info(FormatId::kD32_SFLOAT_S8_UINT), kAspectDepth).id,
            FormatId::kD32_SFLOAT);
  EXPECT_EQ(CopyFormatOfAspect(Info(FormatId::kD16_UNORM), kAspectDepth).id, FormatId::kD16_UNORM);
}

TEST(FormatLayoutTest, IntegerWritesSaturateFloatWritesRound) {
  std::byte texel[8] = {};
  Texel v;
  v.i = {300, static_cast<uint64_t>(-5), 0, 1};
  EncodeTexel(Info(FormatId::kR8G8_SINT), v, texel, kAspectColor);
  EXPECT_EQ(std::to_integer<int>(texel[0]), 127);
  EXPECT_EQ(static_cast<int8_t>(std::to_integer<uint8_t>(texel[1])), -5);
  EncodeTexel(Info(FormatId::kR8_UINT), v, texel, kAspectColor);
  EXPECT_EQ(std::to_integer<int>(texel[0]), 255);
  v.f = {0.25, -2.0, 2.0, 0.5};
  EncodeTexel(Info(FormatId::kR8G8B8A8_UNORM), v, texel, kAspectColor);
  EXPECT_EQ(std::to_integer<int>(texel[0]), 64);   // 63.75 rounds to 64
  EXPECT_EQ(std::to_integer<int>(texel[1]), 0);
  EXPECT_EQ(std::to_integer<int>(texel[2]), 255);
  EXPECT_EQ(std::to_integer<int>(texel[3]), 128);
}

bool HasNan(const Texel& t) {
  for (double f : t.f) {
    if (std::isnan(f)) return true;
  }
  return false;
}

// Every uncompressed format: decoding random texels and encoding the result gives a texel
// that decodes to the same value (and, outside the few formats with two encodings of one
// value, the same bits).
TEST(FormatRoundTripTest, EveryFormatDecodesAndEncodesConsistently) {
  std::mt19937_64 rng(3);
  for (const FormatInfo& format : SupportedFormats()) {
    if (format.compressed()) continue;
    for (uint32_t aspect : {kAspectColor, kAspectDepth, kAspectStencil}) {
      if ((format.aspects & aspect) == 0) continue;
      for (int trial = 0; trial < 2000; ++trial) {
        std::byte bits[32];
        for (auto& b : bits) b = static_cast<std::byte>(rng());
        const Texel value = DecodeTexel(format, bits, aspect);
        if (HasNan(value)) continue;
        std::byte encoded[32] = {};
        std::memcpy(encoded, bits, sizeof(bits));
        EncodeTexel(format, value, encoded, aspect);
        const Texel again = DecodeTexel(format, encoded, aspect);
        ASSERT_EQ(again.f, value.f) << format.name;
        ASSERT_EQ(again.i, value.i) << format.name;
      }
    }
  }
}

TEST(FormatCompatibilityTest, ClassesComeFromTheRegistry) {
  EXPECT_TRUE(FormatsCompatible(Info(FormatId::kR8G8B8A8_UNORM), Info(FormatId::kR32_UINT)));
  EXPECT_TRUE(FormatsCompatible(Info(FormatId::kR8G8B8A8_SRGB), Info(FormatId::kB10G11R11_UFLOAT_PACK32)));
  EXPECT_FALSE(FormatsCompatible(Info(FormatId::kR8G8B8A8_UNORM), Info(FormatId::kR16_UINT)));
  EXPECT_FALSE(FormatsCompatible(Info(FormatId::kD32_SFLOAT), Info(FormatId::kR32_SFLOAT)));
  EXPECT_TRUE(FormatsCompatible(Info(FormatId::kASTC_5x5_UNORM_BLOCK), Info(FormatId::kASTC_5x5_SRGB_BLOCK)));
  EXPECT_FALSE(FormatsCompatible(Info(FormatId::kASTC_5x5_UNORM_BLOCK), Info(FormatId::kASTC_6x5_UNORM_BLOCK)));
}

}  // namespace
}  // namespace vksim::graphics
