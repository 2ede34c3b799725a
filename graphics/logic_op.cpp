// Logical operations (see logic_op.h).
#include "graphics/logic_op.h"

#include <bit>
#include <cstring>

#include "graphics/multisample.h"

namespace vksim::graphics {

uint64_t ApplyLogicOp(LogicOp op, uint64_t s, uint64_t d) {
  switch (op) {
    case LogicOp::kClear: return 0;
    case LogicOp::kAnd: return s & d;
    case LogicOp::kAndReverse: return s & ~d;
    case LogicOp::kCopy: return s;
    case LogicOp::kAndInverted: return ~s & d;
    case LogicOp::kNoOp: return d;
    case LogicOp::kXor: return s ^ d;
    case LogicOp::kOr: return s | d;
    case LogicOp::kNor: return ~(s | d);
    case LogicOp::kEquivalent: return ~(s ^ d);
    case LogicOp::kInvert: return ~d;
    case LogicOp::kOrReverse: return s | ~d;
    case LogicOp::kCopyInverted: return ~s;
    case LogicOp::kOrInverted: return ~s | d;
    case LogicOp::kNand: return ~(s & d);
    case LogicOp::kSet: return ~uint64_t{0};
  }
  return d;
}

bool LogicOpApplies(const FormatInfo& format) {
  if (format.encoding != Encoding::kChannels || format.compressed() || format.is_srgb()) return false;
  for (uint32_t c = 0; c < format.channel_count; ++c) {
    switch (format.channels[c].numeric) {
      case NumericFormat::kUnorm:
      case NumericFormat::kSnorm:
      case NumericFormat::kUint:
      case NumericFormat::kSint:
        break;
      case NumericFormat::kUscaled:
      case NumericFormat::kSscaled:
      case NumericFormat::kUfloat:
      case NumericFormat::kSfloat:
      case NumericFormat::kSrgb:
        return false;
    }
  }
  return format.channel_count > 0;
}

void WriteLogicOpFragment(const ColorTarget& target, uint32_t x, uint32_t y, uint32_t sample,
                          const std::array<uint32_t, 4>& output, LogicOp op) {
  const FormatInfo& format = *target.view.format;
  if (!LogicOpApplies(format)) {
    ColorTarget unblended = target;
    unblended.blend.blend_enable = false;
    WriteColorFragment(unblended, x, y, sample, output, output, Color{});
    return;
  }
  const SubresourceView view = SamplePlane(target.view, sample);
  Texel source;
  for (size_t c = 0; c < 4; ++c) {
    source.f[c] = std::bit_cast<float>(output[c]);
    source.i[c] = format.texel_class(kAspectColor) == TexelClass::kSint
                      ? static_cast<uint64_t>(int64_t{static_cast<int32_t>(output[c])})
                      : output[c];
  }
  std::byte* texel = view.BlockAt(x, y, target.layer);
  constexpr size_t kMaxTexelBytes = 32;
  std::byte encoded[kMaxTexelBytes] = {};
  std::memcpy(encoded, texel, format.texel_bytes);
  EncodeTexel(format, source, encoded, kAspectColor);
  // The bits of the channels the write mask lets through.
  std::byte written[kMaxTexelBytes] = {};
  for (uint32_t c = 0; c < format.channel_count; ++c) {
    const Channel& channel = format.channels[c];
    const auto component = static_cast<uint32_t>(channel.component);  // R, G, B, A = 0..3
    if (((target.blend.write_mask >> component) & 1) == 0) continue;
    for (uint32_t bit = channel.bit_offset; bit < channel.bit_offset + channel.bit_width; ++bit) {
      written[bit / 8] |= std::byte{static_cast<uint8_t>(1u << (bit % 8))};
    }
  }
  for (size_t i = 0; i < format.texel_bytes; ++i) {
    const auto s = static_cast<uint64_t>(encoded[i]), d = static_cast<uint64_t>(texel[i]);
    const auto m = static_cast<uint64_t>(written[i]);
    texel[i] = static_cast<std::byte>(((ApplyLogicOp(op, s, d) & m) | (d & ~m)) & 0xFF);
  }
}

}  // namespace vksim::graphics
