// Color blending and color write masks (Vulkan spec, "Framebuffer Operations": "Blending",
// "Blend Factors", "Blend Operations", "Color Write Mask").
//
// For each color attachment with blending enabled, the source color (the shader's output, and
// its second output for the SRC1 factors), the destination color (the attachment's value) and the
// blend constants are combined as
//   RGB = op(s_rgb * f_src_rgb, d_rgb * f_dst_rgb),  A = op(s_a * f_src_a, d_a * f_dst_a)
// with MIN and MAX ignoring the factors. For a fixed-point attachment the sources, destination,
// constants and factors are clamped first, to [0, 1] (UNORM, SRGB) or [-1, 1] (SNORM); a
// floating-point attachment clamps nothing. Integer attachments are never blended (the caller
// passes blending off). The write mask then keeps the attachment's old value in each
// component whose bit is clear. Arithmetic is in single precision, as the attachments' widest
// blendable format is 32-bit float.
#pragma once

#include <array>
#include <cstdint>

namespace vksim::graphics {

// In VkBlendFactor order.
enum class BlendFactor : uint8_t {
  kZero,
  kOne,
  kSrcColor,
  kOneMinusSrcColor,
  kDstColor,
  kOneMinusDstColor,
  kSrcAlpha,
  kOneMinusSrcAlpha,
  kDstAlpha,
  kOneMinusDstAlpha,
  kConstantColor,
  kOneMinusConstantColor,
  kConstantAlpha,
  kOneMinusConstantAlpha,
  kSrcAlphaSaturate,
  kSrc1Color,
  kOneMinusSrc1Color,
  kSrc1Alpha,
  kOneMinusSrc1Alpha,
};

// In VkBlendOp order (the core ops; advanced blend is not offered).
enum class BlendOp : uint8_t { kAdd, kSubtract, kReverseSubtract, kMin, kMax };

using Color = std::array<float, 4>;

// Bits of VkColorComponentFlagBits.
inline constexpr uint8_t kWriteR = 1, kWriteG = 2, kWriteB = 4, kWriteA = 8, kWriteAll = 15;

struct AttachmentBlendState {
  bool blend_enable = false;
  BlendFactor src_color = BlendFactor::kOne, dst_color = BlendFactor::kZero;
  BlendOp color_op = BlendOp::kAdd;
  BlendFactor src_alpha = BlendFactor::kOne, dst_alpha = BlendFactor::kZero;
  BlendOp alpha_op = BlendOp::kAdd;
  uint8_t write_mask = kWriteAll;
};

// What clamping a fixed-point attachment applies before blending.
enum class BlendClamp : uint8_t { kNone, kUnsignedNormalized, kSignedNormalized };

struct BlendInputs {
  Color source{};   // the fragment's output for this attachment
  Color source1{};  // its second output (dual-source factors)
  Color destination{};
  Color constants{};
};

// The blended color (before the write mask); the source itself when blending is off.
Color Blend(const AttachmentBlendState& state, BlendClamp clamp, const BlendInputs& in);

// `value` where the write mask allows, `old_value` elsewhere.
Color ApplyWriteMask(uint8_t write_mask, const Color& value, const Color& old_value);

// Whether a factor reads the second source (needs dualSrcBlend).
bool IsDualSourceFactor(BlendFactor factor);

}  // namespace vksim::graphics
