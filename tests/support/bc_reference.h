// BC1-BC5 texels as the Khronos Data Format Specification's tables state them ("S3TC Compressed
// Texture Image Formats", "RGTC Compressed Texture Image Formats"), written for the tests
// independently of graphics/bc_decoder.cpp: endpoints converted to UNORM/SNORM floats first,
// then the tables' mixes ((2 RGB0 + RGB1) / 3, (6 red0 + red1) / 7, ...) in floating point, and
// the sRGB EOTF of the spec's "sRGB transfer functions" for sRGB formats. Shared by
// tests/graphics/bc_decoder_test.cpp and tests/vulkan/image_bc_test.cpp. BC6H and BC7 texels come
// from tests/support/bptc_reference.h.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "tests/support/bptc_reference.h"

namespace vksim::test::bc {

enum class Kind { kBc1Rgb, kBc1Rgba, kBc2, kBc3, kBc4, kBc5, kBc6h, kBc7 };

struct Layout {
  Kind kind;
  bool is_signed = false;  // BC4/BC5 SNORM, BC6H SFLOAT
  bool srgb = false;
};

using Rgba = std::array<double, 4>;

inline uint32_t LittleEndian(const uint8_t* b, unsigned n) {
  uint32_t v = 0;
  for (unsigned i = 0; i < n; ++i) v |= uint32_t{b[i]} << (8 * i);
  return v;
}

inline double SrgbEotf(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// "BC1 with no alpha" / "BC1 with alpha"; BC2 and BC3 colors with `always_four`.
inline Rgba SpecColor(const uint8_t* b, unsigned texel, bool with_alpha, bool always_four) {
  const uint32_t color0 = LittleEndian(b, 2), color1 = LittleEndian(b + 2, 2), bits = LittleEndian(b + 4, 4);
  const unsigned code = (bits >> (2 * texel)) & 3;
  const std::array<double, 3> rgb0{(color0 >> 11) / 31.0, ((color0 >> 5) & 63) / 63.0, (color0 & 31) / 31.0};
  const std::array<double, 3> rgb1{(color1 >> 11) / 31.0, ((color1 >> 5) & 63) / 63.0, (color1 & 31) / 31.0};
  Rgba out{0, 0, 0, 1};
  for (unsigned c = 0; c < 3; ++c) {
    if (always_four || color0 > color1) {
      const double table[4] = {rgb0[c], rgb1[c], (2 * rgb0[c] + rgb1[c]) / 3, (rgb0[c] + 2 * rgb1[c]) / 3};
      out[c] = table[code];
    } else {
      const double table[4] = {rgb0[c], rgb1[c], (rgb0[c] + rgb1[c]) / 2, 0.0};
      out[c] = table[code];
    }
  }
  if (!always_four && color0 <= color1 && code == 3 && with_alpha) out[3] = 0;
  return out;
}

// "BC4 unsigned" / "BC4 signed" (and BC3's alpha): red0 > red1 gives eight values, else six and
// MIN, MAX. A signed -128 is -1, as SNORM conversion maps it.
inline double SpecChannel(const uint8_t* b, unsigned texel, bool is_signed) {
  const int raw0 = is_signed ? static_cast<int8_t>(b[0]) : b[0];
  const int raw1 = is_signed ? static_cast<int8_t>(b[1]) : b[1];
  const auto normalized = [&](int v) { return is_signed ? std::max(v / 127.0, -1.0) : v / 255.0; };
  const double red0 = normalized(raw0), red1 = normalized(raw1);
  uint64_t bits = 0;
  for (unsigned i = 0; i < 6; ++i) bits |= uint64_t{b[2 + i]} << (8 * i);
  const unsigned code = (bits >> (3 * texel)) & 7;
  if (raw0 > raw1) {
    const double table[8] = {red0,
                             red1,
                             (6 * red0 + 1 * red1) / 7,
                             (5 * red0 + 2 * red1) / 7,
                             (4 * red0 + 3 * red1) / 7,
                             (3 * red0 + 4 * red1) / 7,
                             (2 * red0 + 5 * red1) / 7,
                             (1 * red0 + 6 * red1) / 7};
    return table[code];
  }
  const double table[8] = {red0,
                           red1,
                           (4 * red0 + 1 * red1) / 5,
                           (3 * red0 + 2 * red1) / 5,
                           (2 * red0 + 3 * red1) / 5,
                           (1 * red0 + 4 * red1) / 5,
                           is_signed ? -1.0 : 0.0,
                           1.0};
  return table[code];
}

// Texel `texel` (4y + x) of a block, as RGBA ("Conversion to RGBA" fills G, B with 0, A with 1).
inline Rgba SpecTexel(const Layout& layout, const uint8_t* b, unsigned texel) {
  Rgba out{0, 0, 0, 1};
  switch (layout.kind) {
    case Kind::kBc1Rgb: out = SpecColor(b, texel, false, false); break;
    case Kind::kBc1Rgba: out = SpecColor(b, texel, true, false); break;
    case Kind::kBc2:
      out = SpecColor(b + 8, texel, true, true);
      out[3] = ((LittleEndian(b + texel / 2, 1) >> (4 * (texel % 2))) & 15) / 15.0;
      break;
    case Kind::kBc3:
      out = SpecColor(b + 8, texel, true, true);
      out[3] = SpecChannel(b, texel, false);
      break;
    case Kind::kBc4: out[0] = SpecChannel(b, texel, layout.is_signed); break;
    case Kind::kBc5:
      out[0] = SpecChannel(b, texel, layout.is_signed);
      out[1] = SpecChannel(b + 8, texel, layout.is_signed);
      break;
    case Kind::kBc6h: return bptc::Bc6hTexel(b, static_cast<int>(texel), layout.is_signed);
    case Kind::kBc7: return bptc::Bc7Texel(b, static_cast<int>(texel), layout.srgb);
  }
  if (layout.srgb) {
    for (unsigned c = 0; c < 3; ++c) out[c] = SrgbEotf(out[c]);
  }
  return out;
}

inline unsigned BlockBytes(Kind kind) {
  return kind == Kind::kBc1Rgb || kind == Kind::kBc1Rgba || kind == Kind::kBc4 ? 8 : 16;
}

}  // namespace vksim::test::bc
