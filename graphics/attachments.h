// Per-fragment operations on attachments in memory (Vulkan spec, "Fragment Operations" and
// "Framebuffer Operations"): the depth test and write against a depth attachment, and blending,
// write masks and format conversion into a color attachment. Attachments are SubresourceViews
// (image_access.h), so the rasterizer reads and writes texels the way transfers and shader image
// instructions do, through the one format table.
//
// Color: a fragment output is four 32-bit words, read as the attachment's texel class (floats
// for UNORM/SNORM/SRGB/float formats, unsigned or signed integers for UINT/SINT). Float-class
// attachments blend in linear space (an SRGB attachment's value decodes to linear and the
// result encodes back, spec "Blending" with sRGB), with the clamps of blend.h for fixed point;
// integer attachments are never blended. Components the write mask clears keep the attachment's
// value. The conversion to the texel (rounding, clamping, sRGB encode) is EncodeTexel's.
// Depth: depth.h converts and compares; the attachment's depth representation comes from its
// format (D16/X8_D24/D24S8 unorm, D32 float). Stencil: stencil.h; a stencil attachment is the
// stencil aspect of S8_UINT, D24_UNORM_S8_UINT or D32_SFLOAT_S8_UINT (a combined format is
// passed as both the depth and the stencil target, with the same view: writes of one aspect
// keep the other's bits). Multisampled attachments hold one plane per sample
// (SubresourceView::sample_pitch); every operation here addresses one sample.
#pragma once

#include <array>
#include <cstdint>

#include "graphics/blend.h"
#include "graphics/depth.h"
#include "graphics/image_access.h"
#include "graphics/stencil.h"

namespace vksim::graphics {

struct ColorTarget {
  SubresourceView view;
  uint32_t layer = 0;  // the z of the view that this rendering writes
  AttachmentBlendState blend;
};

// Whether a color format can be blended (float class: UNORM, SNORM, SRGB, float formats).
bool IsBlendable(const FormatInfo& format);
BlendClamp BlendClampOf(const FormatInfo& format);

// Writes fragment outputs into one color target: what WriteColorFragment does, with what it
// decides from the target alone (the texel class, the blend clamp, whether the old texel is
// read, which channels exist) decided once, for a draw's many fragments. Formats whose channels
// are all 8-bit UNORM or SRGB bytes (R8G8B8A8, B8G8R8A8, R8, R8G8, ...) are encoded and decoded
// byte by byte, with the same per-channel conversions (FloatToUnorm, LinearToSrgb, ...) that
// EncodeTexel and DecodeTexel apply, so the bits are the same.
class ColorTargetWriter {
 public:
  explicit ColorTargetWriter(const ColorTarget& target);
  void Write(uint32_t x, uint32_t y, uint32_t sample, const std::array<uint32_t, 4>& output,
             const std::array<uint32_t, 4>& output1, const Color& blend_constants) const;

 private:
  Texel ReadOld(const SubresourceView& view, uint32_t x, uint32_t y, const std::byte* texel) const;
  void Encode(const Texel& value, std::byte* texel) const;

  const ColorTarget* target_;
  TexelClass texel_class_ = TexelClass::kFloat;
  BlendClamp clamp_ = BlendClamp::kNone;
  bool reads_old_ = true;
  // Byte formats: channel i is byte byte_channel_[i].byte, of component index .component.
  struct ByteChannel {
    uint8_t byte = 0, component = 0;
    bool srgb = false;
  };
  bool byte_channels_ = false;
  uint8_t channel_count_ = 0;
  std::array<ByteChannel, 4> byte_channel_{};
};

// Writes one fragment's output (and its second output, for dual-source factors) at (x, y).
void WriteColorFragment(const ColorTarget& target, uint32_t x, uint32_t y,
                        const std::array<uint32_t, 4>& output,
                        const std::array<uint32_t, 4>& output1, const Color& blend_constants);
// The same for sample `sample` of a multisampled target.
void WriteColorFragment(const ColorTarget& target, uint32_t x, uint32_t y, uint32_t sample,
                        const std::array<uint32_t, 4>& output,
                        const std::array<uint32_t, 4>& output1, const Color& blend_constants);

struct DepthTarget {
  SubresourceView view;
  uint32_t layer = 0;
  DepthState state;
};

struct StencilTarget {
  SubresourceView view;  // a format with a stencil aspect
  uint32_t layer = 0;
  StencilState state;
};

DepthRepresentation DepthRepresentationOf(const FormatInfo& format);

// Whether the depth of `format` is a whole 32-bit float at the texel's start (D32_SFLOAT,
// D32_SFLOAT_S8_UINT): then it is read and written as one float, which is exactly what
// DecodeTexel and EncodeTexel do with it channel by channel.
bool IsWholeFloatDepth(const FormatInfo& format);
// The stored depth of texel (x, y, layer) of one sample plane, and its write; `whole_float` is
// IsWholeFloatDepth(*view.format), which takes the one-float path.
double ReadDepthTexel(const SubresourceView& view, bool whole_float, uint32_t x, uint32_t y,
                      uint32_t layer);
void WriteDepthTexel(const SubresourceView& view, bool whole_float, uint32_t x, uint32_t y,
                     uint32_t layer, double value);

// The depth test of a fragment of window depth `z` at (x, y), with its write when it passes.
// Returns whether the fragment passed.
bool TestAndWriteDepth(const DepthTarget& target, uint32_t x, uint32_t y, double z);

}  // namespace vksim::graphics
