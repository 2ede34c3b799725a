// Color and depth attachment operations (see attachments.h).
#include "graphics/attachments.h"

#include <bit>
#include <cstring>

#include "graphics/multisample.h"
#include "graphics/texel_conversion.h"

namespace vksim::graphics {

namespace {

// The kWrite* bits of the components `format` has (its color channels).
uint8_t ChannelMask(const FormatInfo& format) {
  uint8_t mask = 0;
  for (uint8_t i = 0; i < format.channel_count; ++i) {
    switch (format.channels[i].component) {
      case Component::kR: mask |= kWriteR; break;
      case Component::kG: mask |= kWriteG; break;
      case Component::kB: mask |= kWriteB; break;
      case Component::kA: mask |= kWriteA; break;
      case Component::kDepth:
      case Component::kStencil: break;
    }
  }
  return mask;
}

}  // namespace

bool IsBlendable(const FormatInfo& format) {
  return format.texel_class(kAspectColor) == TexelClass::kFloat;
}

BlendClamp BlendClampOf(const FormatInfo& format) {
  if (format.all_channels(NumericFormat::kUnorm) || format.all_channels(NumericFormat::kSrgb)) {
    return BlendClamp::kUnsignedNormalized;
  }
  if (format.all_channels(NumericFormat::kSnorm)) return BlendClamp::kSignedNormalized;
  return BlendClamp::kNone;
}

void WriteColorFragment(const ColorTarget& target, uint32_t x, uint32_t y,
                        const std::array<uint32_t, 4>& output,
                        const std::array<uint32_t, 4>& output1, const Color& blend_constants) {
  WriteColorFragment(target, x, y, 0, output, output1, blend_constants);
}

ColorTargetWriter::ColorTargetWriter(const ColorTarget& target) : target_(&target) {
  const FormatInfo& format = *target.view.format;
  texel_class_ = format.texel_class(kAspectColor);
  clamp_ = BlendClampOf(format);
  // Without blending, a write mask that keeps none of the format's channels replaces the texel
  // whole: the old value is not needed (its components are all overwritten or absent).
  const uint8_t mask = target.blend.write_mask;
  reads_old_ = target.blend.blend_enable || (mask & ChannelMask(format)) != ChannelMask(format);
  byte_channels_ = format.encoding == Encoding::kChannels && format.channel_count > 0 &&
                   !format.compressed();
  channel_count_ = format.channel_count;
  for (uint8_t i = 0; i < format.channel_count && byte_channels_; ++i) {
    const Channel& ch = format.channels[i];
    const bool color = ch.component != Component::kDepth && ch.component != Component::kStencil;
    const bool unorm_byte = ch.bit_width == 8 && ch.bit_offset % 8 == 0 &&
                            (ch.numeric == NumericFormat::kUnorm || ch.numeric == NumericFormat::kSrgb);
    if (!color || !unorm_byte) {
      byte_channels_ = false;
      break;
    }
    byte_channel_[i] = ByteChannel{static_cast<uint8_t>(ch.bit_offset / 8),
                                   static_cast<uint8_t>(ch.component),
                                   ch.numeric == NumericFormat::kSrgb};
  }
}

Texel ColorTargetWriter::ReadOld(const SubresourceView& view, uint32_t x, uint32_t y,
                                 const std::byte* texel) const {
  if (!byte_channels_) return ReadTexel(view, x, y, target_->layer, kAspectColor);
  Texel out;
  for (uint8_t i = 0; i < channel_count_; ++i) {
    const ByteChannel& ch = byte_channel_[i];
    const double unorm = UnormToFloat(std::to_integer<uint64_t>(texel[ch.byte]), 8);
    out.f[ch.component] = ch.srgb ? SrgbToLinear(unorm) : unorm;
  }
  return out;
}

void ColorTargetWriter::Encode(const Texel& value, std::byte* texel) const {
  if (!byte_channels_) {
    EncodeTexel(*target_->view.format, value, texel, kAspectColor);
    return;
  }
  for (uint8_t i = 0; i < channel_count_; ++i) {
    const ByteChannel& ch = byte_channel_[i];
    const double f = value.f[ch.component];
    texel[ch.byte] = static_cast<std::byte>(FloatToUnorm(ch.srgb ? LinearToSrgb(f) : f, 8));
  }
}

void ColorTargetWriter::Write(uint32_t x, uint32_t y, uint32_t sample,
                              const std::array<uint32_t, 4>& output,
                              const std::array<uint32_t, 4>& output1,
                              const Color& blend_constants) const {
  const ColorTarget& target = *target_;
  const uint8_t mask = target.blend.write_mask;
  if ((mask & kWriteAll) == 0) return;
  const SubresourceView view = SamplePlane(target.view, sample);
  std::byte* texel = view.BlockAt(x, y, target.layer);
  const Texel old = reads_old_ ? ReadOld(view, x, y, texel) : Texel{};
  Texel value = old;
  switch (texel_class_) {
    case TexelClass::kFloat: {
      BlendInputs in;
      for (size_t c = 0; c < 4; ++c) {
        in.source[c] = std::bit_cast<float>(output[c]);
        in.source1[c] = std::bit_cast<float>(output1[c]);
        in.destination[c] = static_cast<float>(old.f[c]);
      }
      in.constants = blend_constants;
      const Color blended = Blend(target.blend, clamp_, in);
      for (size_t c = 0; c < 4; ++c) {
        if ((mask >> c) & 1) value.f[c] = blended[c];
      }
      break;
    }
    case TexelClass::kUint:
      for (size_t c = 0; c < 4; ++c) {
        if ((mask >> c) & 1) value.i[c] = output[c];
      }
      break;
    case TexelClass::kSint:
      for (size_t c = 0; c < 4; ++c) {
        if ((mask >> c) & 1)
          value.i[c] = static_cast<uint64_t>(int64_t{static_cast<int32_t>(output[c])});
      }
      break;
  }
  Encode(value, texel);
}

void WriteColorFragment(const ColorTarget& target, uint32_t x, uint32_t y, uint32_t sample,
                        const std::array<uint32_t, 4>& output,
                        const std::array<uint32_t, 4>& output1, const Color& blend_constants) {
  ColorTargetWriter(target).Write(x, y, sample, output, output1, blend_constants);
}

DepthRepresentation DepthRepresentationOf(const FormatInfo& format) {
  for (uint32_t c = 0; c < format.channel_count; ++c) {
    const Channel& channel = format.channels[c];
    if (channel.component != Component::kDepth) continue;
    if (channel.numeric == NumericFormat::kUnorm)
      return DepthRepresentation{false, channel.bit_width};
    return DepthRepresentation{true, 0};
  }
  return DepthRepresentation{true, 0};
}

bool IsWholeFloatDepth(const FormatInfo& format) {
  for (uint8_t i = 0; i < format.channel_count; ++i) {
    const Channel& ch = format.channels[i];
    if (ch.component == Component::kDepth) {
      return ch.numeric == NumericFormat::kSfloat && ch.bit_width == 32 && ch.bit_offset == 0;
    }
  }
  return false;
}

double ReadDepthTexel(const SubresourceView& view, bool whole_float, uint32_t x, uint32_t y,
                      uint32_t layer) {
  if (!whole_float) return ReadTexel(view, x, y, layer, kAspectDepth).f[0];
  float value;
  std::memcpy(&value, view.BlockAt(x, y, layer), sizeof(value));
  return value;
}

void WriteDepthTexel(const SubresourceView& view, bool whole_float, uint32_t x, uint32_t y,
                     uint32_t layer, double value) {
  if (!whole_float) {
    Texel texel;
    texel.f[0] = value;
    WriteTexel(view, x, y, layer, kAspectDepth, texel);
    return;
  }
  const float f = static_cast<float>(value);
  std::memcpy(view.BlockAt(x, y, layer), &f, sizeof(f));
}

bool TestAndWriteDepth(const DepthTarget& target, uint32_t x, uint32_t y, double z) {
  if (!target.state.test_enable) return true;
  const double fragment =
      DepthToAttachment(target.state, DepthRepresentationOf(*target.view.format), z);
  const Texel stored = ReadTexel(target.view, x, y, target.layer, kAspectDepth);
  const DepthOutcome outcome = DepthTest(target.state, fragment, stored.f[0]);
  if (outcome.write) {
    Texel value;
    value.f[0] = fragment;
    WriteTexel(target.view, x, y, target.layer, kAspectDepth, value);
  }
  return outcome.pass;
}

}  // namespace vksim::graphics
