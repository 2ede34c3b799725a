// The format table: for every VkFormat vksim advertises, how its texels are laid out in memory
// and how they decode to, and encode from, the values shaders and transfers see. It is the one
// description of formats that transfers, shader image instructions, sampling and (later) the
// rasterizer's attachments share. Channel widths, names, numeric formats, block sizes and
// compatibility classes come from Khronos' generated vulkan_format_traits.hpp (Vulkan-Hpp,
// generated from vk.xml), so the table cannot drift from the registry; vksim adds only what the
// registry leaves to the implementation: where depth and stencil live inside a combined texel.
//
// A texel is read as a little-endian bit string of `texel_bytes` bytes. Non-packed formats hold
// their channels in name order from bit 0 (R8G8B8A8: R in byte 0); packed formats name their
// channels from the most significant bit (A2B10G10R10: R in bits 0-9). Internal layouts of the
// combined depth/stencil formats (their memory layout is the implementation's choice):
//   D24_UNORM_S8_UINT   4 bytes: depth in bits 0-23, stencil in bits 24-31
//   D32_SFLOAT_S8_UINT  8 bytes: depth float in bytes 0-3, stencil in byte 4, bytes 5-7 unused
// Buffer copies of one aspect use the layouts the spec prescribes for them (CopyFormatOfAspect).
#pragma once

#include <vulkan/vulkan_core.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace vksim::graphics {

enum class NumericFormat : uint8_t { kUnorm, kSnorm, kUscaled, kSscaled, kUint, kSint, kUfloat, kSfloat, kSrgb };
enum class Component : uint8_t { kR, kG, kB, kA, kDepth, kStencil };
// How a format's texel is stored.
enum class Encoding : uint8_t {
  kChannels,        // independent channels at fixed bit positions
  kSharedExponent,  // E5B9G9R9_UFLOAT_PACK32
  kAstc,            // ASTC LDR blocks (decoded by ARM's astcenc, astc_decoder.h)
};
// What a shader reads from an aspect of the format: floats or 32/64-bit integers.
enum class TexelClass : uint8_t { kFloat, kUint, kSint };

// Aspect bits, equal to VkImageAspectFlagBits.
inline constexpr uint32_t kAspectColor = VK_IMAGE_ASPECT_COLOR_BIT;
inline constexpr uint32_t kAspectDepth = VK_IMAGE_ASPECT_DEPTH_BIT;
inline constexpr uint32_t kAspectStencil = VK_IMAGE_ASPECT_STENCIL_BIT;

struct Channel {
  Component component;
  NumericFormat numeric;
  uint8_t bit_offset;  // within the texel's little-endian bit string
  uint8_t bit_width;
};

struct FormatInfo {
  VkFormat format;
  const char* name;            // "VK_FORMAT_R8G8B8A8_UNORM"
  const char* compatibility;   // the spec's compatibility class ("32-bit", "ASTC_4x4", "D24S8")
  Encoding encoding;
  uint8_t texel_bytes;         // bytes of one texel, or of one compressed block
  uint8_t block_width = 1;     // texels per block (compressed formats), else 1
  uint8_t block_height = 1;
  uint8_t channel_count = 0;
  std::array<Channel, 4> channels{};  // kChannels formats (also kSharedExponent: R, G, B)
  uint32_t aspects = 0;        // kAspect* bits
  bool packed = false;         // a _PACKnn format

  bool compressed() const { return block_width > 1 || block_height > 1; }
  bool has_depth() const { return (aspects & kAspectDepth) != 0; }
  bool has_stencil() const { return (aspects & kAspectStencil) != 0; }
  bool is_srgb() const;
  // The class of values a shader reads from `aspect` (one kAspect* bit).
  TexelClass texel_class(uint32_t aspect) const;
  // The widest channel (bits): 64-bit formats and the like need it for capability checks.
  unsigned widest_channel() const;
  // Whether every channel is of `numeric` (ignoring alpha for sRGB formats).
  bool all_channels(NumericFormat numeric) const;
};

// The table entry of `format`, or null when vksim does not support it.
const FormatInfo* LookUpFormat(VkFormat format);
// Every supported format, in VkFormat order.
std::span<const FormatInfo> SupportedFormats();

// One decoded texel as its four RGBA components. Float-class aspects fill `f`, integer-class
// ones `i` (SINT sign-extended to 64 bits); components the format lacks read (0, 0, 0, 1), the
// spec's "Conversion to RGBA". Depth decodes into f[0], stencil into i[0].
struct Texel {
  std::array<double, 4> f{0, 0, 0, 1};
  std::array<uint64_t, 4> i{0, 0, 0, 1};
};

// Decodes the texel at `texel` (uncompressed formats) of `aspect` (one kAspect* bit).
Texel DecodeTexel(const FormatInfo& format, const std::byte* texel, uint32_t aspect);
// Encodes the `aspect` channels of `value` into the texel at `texel`, leaving the bits of the
// other aspect (a combined depth/stencil texel) unchanged. Float values are clamped and rounded
// as the spec's conversions say; integer values saturate at the channel's range.
void EncodeTexel(const FormatInfo& format, const Texel& value, std::byte* texel, uint32_t aspect);

// The format that describes one aspect of `format` as buffer copies lay it out (spec, "Copying
// Data Between Buffers and Images": D24 depth as X8_D24_UNORM_PACK32, D32 depth as D32_SFLOAT,
// stencil as S8_UINT); a color or single-aspect format is its own.
const FormatInfo& CopyFormatOfAspect(const FormatInfo& format, uint32_t aspect);

// Whether views of `a` may be created on an image of `b` (same compatibility class), for
// VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT.
bool FormatsCompatible(const FormatInfo& a, const FormatInfo& b);

}  // namespace vksim::graphics
