// Blend factors and operations (see blend.h).
#include "graphics/blend.h"

#include <algorithm>

namespace vksim::graphics {

namespace {

float ClampTo(BlendClamp clamp, float v) {
  switch (clamp) {
    case BlendClamp::kNone:
      return v;
    case BlendClamp::kUnsignedNormalized:
      return std::clamp(v, 0.0f, 1.0f);
    case BlendClamp::kSignedNormalized:
      return std::clamp(v, -1.0f, 1.0f);
  }
  return v;
}

// Factor for component `c` (0-2 RGB, 3 alpha).
float Factor(BlendFactor factor, size_t c, const BlendInputs& in) {
  const Color& s = in.source;
  const Color& s1 = in.source1;
  const Color& d = in.destination;
  const Color& k = in.constants;
  switch (factor) {
    case BlendFactor::kZero:
      return 0;
    case BlendFactor::kOne:
      return 1;
    case BlendFactor::kSrcColor:
      return s[c];
    case BlendFactor::kOneMinusSrcColor:
      return 1 - s[c];
    case BlendFactor::kDstColor:
      return d[c];
    case BlendFactor::kOneMinusDstColor:
      return 1 - d[c];
    case BlendFactor::kSrcAlpha:
      return s[3];
    case BlendFactor::kOneMinusSrcAlpha:
      return 1 - s[3];
    case BlendFactor::kDstAlpha:
      return d[3];
    case BlendFactor::kOneMinusDstAlpha:
      return 1 - d[3];
    case BlendFactor::kConstantColor:
      return k[c];
    case BlendFactor::kOneMinusConstantColor:
      return 1 - k[c];
    case BlendFactor::kConstantAlpha:
      return k[3];
    case BlendFactor::kOneMinusConstantAlpha:
      return 1 - k[3];
    case BlendFactor::kSrcAlphaSaturate:
      return c == 3 ? 1.0f : std::min(s[3], 1 - d[3]);
    case BlendFactor::kSrc1Color:
      return s1[c];
    case BlendFactor::kOneMinusSrc1Color:
      return 1 - s1[c];
    case BlendFactor::kSrc1Alpha:
      return s1[3];
    case BlendFactor::kOneMinusSrc1Alpha:
      return 1 - s1[3];
  }
  return 0;
}

float Combine(BlendOp op, float s, float fs, float d, float fd) {
  switch (op) {
    case BlendOp::kAdd:
      return s * fs + d * fd;
    case BlendOp::kSubtract:
      return s * fs - d * fd;
    case BlendOp::kReverseSubtract:
      return d * fd - s * fs;
    case BlendOp::kMin:
      return std::min(s, d);
    case BlendOp::kMax:
      return std::max(s, d);
  }
  return s;
}

}  // namespace

Color Blend(const AttachmentBlendState& state, BlendClamp clamp, const BlendInputs& raw) {
  if (!state.blend_enable) return raw.source;
  BlendInputs in;
  for (size_t c = 0; c < 4; ++c) {
    in.source[c] = ClampTo(clamp, raw.source[c]);
    in.source1[c] = ClampTo(clamp, raw.source1[c]);
    in.destination[c] = ClampTo(clamp, raw.destination[c]);
    in.constants[c] = ClampTo(clamp, raw.constants[c]);
  }
  Color out{};
  for (size_t c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const BlendFactor src = alpha ? state.src_alpha : state.src_color;
    const BlendFactor dst = alpha ? state.dst_alpha : state.dst_color;
    const BlendOp op = alpha ? state.alpha_op : state.color_op;
    const float fs = ClampTo(clamp, Factor(src, c, in));
    const float fd = ClampTo(clamp, Factor(dst, c, in));
    out[c] = Combine(op, in.source[c], fs, in.destination[c], fd);
  }
  return out;
}

Color ApplyWriteMask(uint8_t write_mask, const Color& value, const Color& old_value) {
  Color out{};
  for (size_t c = 0; c < 4; ++c) out[c] = (write_mask >> c) & 1 ? value[c] : old_value[c];
  return out;
}

bool IsDualSourceFactor(BlendFactor factor) {
  return factor == BlendFactor::kSrc1Color || factor == BlendFactor::kOneMinusSrc1Color ||
         factor == BlendFactor::kSrc1Alpha || factor == BlendFactor::kOneMinusSrc1Alpha;
}

}  // namespace vksim::graphics
