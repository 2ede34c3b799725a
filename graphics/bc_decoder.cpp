// BC1-BC5 texels by the Khronos Data Format Specification's formulas (see bc_decoder.h). A
// block's bytes are little-endian: BC1's color block holds color0 (bytes 0-1), color1 (2-3) and
// sixteen 2-bit codes (4-7, texel 4y + x at bit 2(4y + x)); BC2 puts sixteen 4-bit alphas before
// such a block, BC3 an alpha block; an alpha (BC4 red) block holds two 8-bit endpoints and sixteen
// 3-bit codes from bit 16; BC5 is a red block then a green one.
#include "graphics/bc_decoder.h"

#include <algorithm>
#include <array>

#include "graphics/bptc_decoder.h"
#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

uint64_t LittleEndian(const std::byte* bytes, unsigned count) {
  uint64_t value = 0;
  for (unsigned b = count; b-- > 0;) value = (value << 8) | std::to_integer<uint64_t>(bytes[b]);
  return value;
}

// w0 * e0 + w1 * e1 over divisor * scale: an endpoint mix of integer endpoint values whose
// maximum is `scale`, rounded once.
double Mix(int64_t e0, int64_t e1, int64_t w0, int64_t w1, int64_t divisor, int64_t scale) {
  return static_cast<double>(w0 * e0 + w1 * e1) / static_cast<double>(divisor * scale);
}

struct ColorTexel {
  std::array<double, 3> rgb;
  bool transparent_black;  // BC1's three-color mode, code 3
};

// BC1's color block: four colors when color0 > color1 (or always, in BC2 and BC3), else three
// colors and black.
ColorTexel DecodeColorBlock(const std::byte* block, unsigned texel, bool always_four_colors) {
  const auto color0 = static_cast<uint16_t>(LittleEndian(block, 2));
  const auto color1 = static_cast<uint16_t>(LittleEndian(block + 2, 2));
  const unsigned code = static_cast<unsigned>(LittleEndian(block + 4, 4) >> (2 * texel)) & 3u;
  const std::array<int64_t, 3> e0{color0 >> 11, (color0 >> 5) & 63, color0 & 31};
  const std::array<int64_t, 3> e1{color1 >> 11, (color1 >> 5) & 63, color1 & 31};
  constexpr std::array<int64_t, 3> kScale{31, 63, 31};
  const bool four_colors = always_four_colors || color0 > color1;
  if (!four_colors && code == 3) return {{0, 0, 0}, true};
  // (weight of RGB0, weight of RGB1, divisor) per code: RGB0, RGB1, then the mixes.
  constexpr std::array<std::array<int64_t, 3>, 4> kFour{{{1, 0, 1}, {0, 1, 1}, {2, 1, 3}, {1, 2, 3}}};
  constexpr std::array<std::array<int64_t, 3>, 3> kThree{{{1, 0, 1}, {0, 1, 1}, {1, 1, 2}}};
  const std::array<int64_t, 3>& w = four_colors ? kFour[code] : kThree[code];
  ColorTexel out{{}, false};
  for (size_t c = 0; c < 3; ++c) out.rgb[c] = Mix(e0[c], e1[c], w[0], w[1], w[2], kScale[c]);
  return out;
}

// BC3's alpha block and BC4/BC5's channel blocks: eight values when value0 > value1, else six
// and the range's two ends.
double DecodeChannelBlock(const std::byte* block, unsigned texel, bool is_signed) {
  const auto raw0 = std::to_integer<uint8_t>(block[0]), raw1 = std::to_integer<uint8_t>(block[1]);
  const int64_t v0 = is_signed ? static_cast<int8_t>(raw0) : raw0;
  const int64_t v1 = is_signed ? static_cast<int8_t>(raw1) : raw1;
  const unsigned code = static_cast<unsigned>(LittleEndian(block, 8) >> (16 + 3 * texel)) & 7u;
  const int64_t scale = is_signed ? 127 : 255;
  // -128 converts to -1.0 as SNORM does (bc_decoder.h); the comparison keeps the raw values.
  const int64_t e0 = std::max<int64_t>(v0, -127), e1 = std::max<int64_t>(v1, -127);
  if (code == 0) return Mix(e0, e1, 1, 0, 1, scale);
  if (code == 1) return Mix(e0, e1, 0, 1, 1, scale);
  if (v0 > v1) return Mix(e0, e1, 8 - code, code - 1, 7, scale);
  if (code <= 5) return Mix(e0, e1, 6 - code, code - 1, 5, scale);
  if (code == 6) return is_signed ? -1.0 : 0.0;
  return 1.0;
}

double DecodeExplicitAlpha(const std::byte* block, unsigned texel) {
  return static_cast<double>((LittleEndian(block, 8) >> (4 * texel)) & 15u) / 15.0;
}

bool IsSigned(const FormatInfo& format) { return format.channels[0].numeric == NumericFormat::kSnorm; }

}  // namespace

bool IsBcEncoding(Encoding encoding) {
  switch (encoding) {
    case Encoding::kBc1:
    case Encoding::kBc2:
    case Encoding::kBc3:
    case Encoding::kBc4:
    case Encoding::kBc5:
    case Encoding::kBc6h:
    case Encoding::kBc7:
      return true;
    case Encoding::kChannels:
    case Encoding::kSharedExponent:
    case Encoding::kAstc:
      return false;
  }
  return false;
}

Texel DecodeBcTexel(const FormatInfo& format, const std::byte* block, uint32_t x, uint32_t y) {
  const unsigned texel = 4 * (y & 3u) + (x & 3u);
  Texel out;  // (0, 0, 0, 1) where the format has no channel
  auto set_color = [&](const ColorTexel& color, double alpha) {
    for (size_t c = 0; c < 3; ++c) out.f[c] = color.rgb[c];
    out.f[3] = alpha;
  };
  switch (format.encoding) {
    case Encoding::kBc1: {
      const ColorTexel color = DecodeColorBlock(block, texel, false);
      const bool has_alpha = format.channel_count == 4;
      set_color(color, has_alpha && color.transparent_black ? 0.0 : 1.0);
      break;
    }
    case Encoding::kBc2:
      set_color(DecodeColorBlock(block + 8, texel, true), DecodeExplicitAlpha(block, texel));
      break;
    case Encoding::kBc3:
      set_color(DecodeColorBlock(block + 8, texel, true), DecodeChannelBlock(block, texel, false));
      break;
    case Encoding::kBc4:
      out.f[0] = DecodeChannelBlock(block, texel, IsSigned(format));
      break;
    case Encoding::kBc5:
      out.f[0] = DecodeChannelBlock(block, texel, IsSigned(format));
      out.f[1] = DecodeChannelBlock(block + 8, texel, IsSigned(format));
      break;
    case Encoding::kBc6h:
      return DecodeBc6hTexel(block, texel, format.channels[0].numeric == NumericFormat::kSfloat);
    case Encoding::kBc7:
      return DecodeBc7Texel(block, texel, format.is_srgb());
    case Encoding::kChannels:
    case Encoding::kSharedExponent:
    case Encoding::kAstc:
      break;  // not BC: callers dispatch on IsBcEncoding
  }
  if (format.is_srgb()) {
    for (size_t c = 0; c < 3; ++c) out.f[c] = SrgbToLinear(out.f[c]);
  }
  return out;
}

}  // namespace vksim::graphics
