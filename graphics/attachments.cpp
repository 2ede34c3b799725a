// Color and depth attachment operations (see attachments.h).
#include "graphics/attachments.h"

#include <bit>

#include "graphics/multisample.h"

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

void WriteColorFragment(const ColorTarget& target, uint32_t x, uint32_t y, uint32_t sample,
                        const std::array<uint32_t, 4>& output,
                        const std::array<uint32_t, 4>& output1, const Color& blend_constants) {
  const SubresourceView view = SamplePlane(target.view, sample);
  const FormatInfo& format = *view.format;
  const uint8_t mask = target.blend.write_mask;
  if ((mask & kWriteAll) == 0) return;
  // Without blending, a write mask that keeps none of the format's channels replaces the texel
  // whole: the old value is not needed (its components are all overwritten or absent).
  const Texel old = !target.blend.blend_enable && (mask & ChannelMask(format)) == ChannelMask(format)
                        ? Texel{}
                        : ReadTexel(view, x, y, target.layer, kAspectColor);
  Texel value = old;
  switch (format.texel_class(kAspectColor)) {
    case TexelClass::kFloat: {
      BlendInputs in;
      for (size_t c = 0; c < 4; ++c) {
        in.source[c] = std::bit_cast<float>(output[c]);
        in.source1[c] = std::bit_cast<float>(output1[c]);
        in.destination[c] = static_cast<float>(old.f[c]);
      }
      in.constants = blend_constants;
      const Color blended = Blend(target.blend, BlendClampOf(format), in);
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
  WriteTexel(view, x, y, target.layer, kAspectColor, value);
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
