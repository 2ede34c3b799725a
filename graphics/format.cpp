// The format table (format.h), built once from the registry's traits (format_traits.inc), and the
// per-channel decode and encode of texels through the spec's conversions (texel_conversion.h).
#include "graphics/format.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

// One component as the registry describes it (format_traits.inc).
struct RegistryComponent {
  const char* name;     // "R", "G", "B", "A", "D", "S"
  const char* numeric;  // "UNORM", "SRGB", ...
  uint8_t bits;         // 0 for compressed formats
};

// One format as the registry describes it (format_traits.inc).
struct RegistryFormat {
  FormatId id;
  const char* name;
  const char* compatibility;
  uint8_t block_bytes;
  uint8_t block_width;
  uint8_t block_height;
  uint8_t packed_bits;  // 0 unless a _PACKnn format
  const char* storage_format;
  std::array<RegistryComponent, 4> components;
  uint8_t component_count;
};

#define VKSIM_COMPONENT(component, numeric, bits) RegistryComponent{#component, #numeric, bits}
#define VKSIM_REGISTRY_ROW(format, compatibility, bytes, width, height, packed, storage, ...)  \
  RegistryFormat{FormatId::k##format, #format, compatibility, bytes, width, height, packed,    \
                 storage,                                                                       \
                 {__VA_ARGS__},                                                         \
                 static_cast<uint8_t>(std::initializer_list<RegistryComponent>{__VA_ARGS__}.size())},
constexpr RegistryFormat kRegistryFormats[] = {VKSIM_FORMAT_TRAITS(VKSIM_REGISTRY_ROW)};
#undef VKSIM_REGISTRY_ROW
#undef VKSIM_COMPONENT
static_assert(std::size(kRegistryFormats) == kFormatCount);

Component ComponentNamed(std::string_view name) {
  if (name == "R") return Component::kR;
  if (name == "G") return Component::kG;
  if (name == "B") return Component::kB;
  if (name == "A") return Component::kA;
  if (name == "D") return Component::kDepth;
  return Component::kStencil;  // "S": the traits name no other component for these formats
}

NumericFormat NumericNamed(std::string_view name) {
  if (name == "UNORM") return NumericFormat::kUnorm;
  if (name == "SNORM") return NumericFormat::kSnorm;
  if (name == "USCALED") return NumericFormat::kUscaled;
  if (name == "SSCALED") return NumericFormat::kSscaled;
  if (name == "UINT") return NumericFormat::kUint;
  if (name == "SINT") return NumericFormat::kSint;
  if (name == "UFLOAT") return NumericFormat::kUfloat;
  if (name == "SFLOAT") return NumericFormat::kSfloat;
  return NumericFormat::kSrgb;  // "SRGB"
}

uint32_t AspectOf(Component c) {
  switch (c) {
    case Component::kR:
    case Component::kG:
    case Component::kB:
    case Component::kA:
      return kAspectColor;
    case Component::kDepth:
      return kAspectDepth;
    case Component::kStencil:
      return kAspectStencil;
  }
  return kAspectColor;
}

size_t IndexOf(Component c) {
  switch (c) {
    case Component::kR: return 0;
    case Component::kG: return 1;
    case Component::kB: return 2;
    case Component::kA: return 3;
    case Component::kDepth:
    case Component::kStencil:
      return 0;
  }
  return 0;
}

Encoding EncodingOf(const RegistryFormat& registry) {
  const std::string_view name = registry.name;
  if (registry.id == FormatId::kE5B9G9R9_UFLOAT_PACK32) return Encoding::kSharedExponent;
  if (name.starts_with("ASTC_")) return Encoding::kAstc;
  if (name.starts_with("BC1_")) return Encoding::kBc1;
  if (name.starts_with("BC2_")) return Encoding::kBc2;
  if (name.starts_with("BC3_")) return Encoding::kBc3;
  if (name.starts_with("BC4_")) return Encoding::kBc4;
  if (name.starts_with("BC5_")) return Encoding::kBc5;
  if (name.starts_with("BC6H_")) return Encoding::kBc6h;
  if (name.starts_with("BC7_")) return Encoding::kBc7;
  return Encoding::kChannels;
}

FormatInfo BuildInfo(const RegistryFormat& registry) {
  FormatInfo info{};
  info.id = registry.id;
  info.name = registry.name;
  info.compatibility = registry.compatibility;
  info.texel_bytes = registry.block_bytes;
  info.block_width = registry.block_width;
  info.block_height = registry.block_height;
  info.packed = registry.packed_bits != 0;
  info.storage_format = registry.storage_format;
  info.encoding = EncodingOf(registry);
  info.channel_count = registry.component_count;
  unsigned next_offset = registry.packed_bits;
  for (uint8_t i = 0; i < info.channel_count; ++i) {
    Channel& ch = info.channels[i];
    ch.component = ComponentNamed(registry.components[i].name);
    ch.numeric = NumericNamed(registry.components[i].numeric);
    // sRGB formats encode only R, G and B; alpha is linear (spec, "sRGB formats").
    if (ch.numeric == NumericFormat::kSrgb && ch.component == Component::kA) {
      ch.numeric = NumericFormat::kUnorm;
    }
    ch.bit_width = registry.components[i].bits;
    if (info.packed) {
      next_offset -= ch.bit_width;
      ch.bit_offset = static_cast<uint8_t>(next_offset);
    } else {
      ch.bit_offset = static_cast<uint8_t>(next_offset);
      next_offset += ch.bit_width;
    }
    info.aspects |= AspectOf(ch.component);
  }
  if (info.compressed()) info.aspects = kAspectColor;
  // What the registry leaves to the implementation (format.h): X8_D24 keeps depth in the low
  // 24 bits, D32_SFLOAT_S8_UINT takes 8 bytes so that texels stay 4-byte aligned.
  if (registry.id == FormatId::kX8_D24_UNORM_PACK32) info.channels[0].bit_offset = 0;
  if (registry.id == FormatId::kE5B9G9R9_UFLOAT_PACK32) {
    // Traits list B, G, R from the top; the stored mantissas are R 0-8, G 9-17, B 18-26.
    info.channel_count = 3;
    info.channels[0] = {Component::kR, NumericFormat::kUfloat, 0, 9};
    info.channels[1] = {Component::kG, NumericFormat::kUfloat, 9, 9};
    info.channels[2] = {Component::kB, NumericFormat::kUfloat, 18, 9};
  }
  if (registry.id == FormatId::kD32_SFLOAT_S8_UINT) info.texel_bytes = 8;
  return info;
}

struct Table {
  std::vector<FormatInfo> formats;
  Table() {
    for (const RegistryFormat& registry : kRegistryFormats) formats.push_back(BuildInfo(registry));
  }
};

const Table& TheTable() {
  static const Table table;
  return table;
}

uint64_t ReadBits(const std::byte* texel, unsigned offset, unsigned width) {
  const unsigned first = offset / 8, last = (offset + width - 1) / 8;
  uint64_t bits = 0;
  for (unsigned b = last + 1; b-- > first;) bits = (bits << 8) | std::to_integer<uint64_t>(texel[b]);
  return (bits >> (offset % 8)) & UintMax(width);
}

void WriteBits(std::byte* texel, unsigned offset, unsigned width, uint64_t value) {
  // Channels of the supported formats never straddle more than 8 bytes. Each byte the channel
  // touches keeps its bits outside [offset, offset + width).
  const unsigned first = offset / 8, last = (offset + width - 1) / 8;
  for (unsigned b = first; b <= last; ++b) {
    const unsigned low = b * 8;  // first bit of this byte in the texel
    const unsigned from = std::max(offset, low) - low, to = std::min(offset + width, low + 8) - low;
    const unsigned mask = ((1u << (to - from)) - 1u) << from;
    const unsigned byte_bits =
        static_cast<unsigned>((value >> (low + from - offset)) << from) & mask;
    texel[b] = static_cast<std::byte>((std::to_integer<unsigned>(texel[b]) & ~mask) | byte_bits);
  }
}

double DecodeFloatChannel(const Channel& ch, uint64_t bits) {
  switch (ch.numeric) {
    case NumericFormat::kUnorm: return UnormToFloat(bits, ch.bit_width);
    case NumericFormat::kSrgb: return SrgbToLinear(UnormToFloat(bits, ch.bit_width));
    case NumericFormat::kSnorm: return SnormToFloat(bits, ch.bit_width);
    case NumericFormat::kUscaled: return static_cast<double>(bits);
    case NumericFormat::kSscaled: return static_cast<double>(SignExtend(bits, ch.bit_width));
    case NumericFormat::kUfloat:
      return UnsignedSmallFloatToFloat(static_cast<uint32_t>(bits), ch.bit_width - 5u);
    case NumericFormat::kSfloat:
      if (ch.bit_width == 16) return HalfBitsToFloat(static_cast<uint16_t>(bits));
      if (ch.bit_width == 32) return std::bit_cast<float>(static_cast<uint32_t>(bits));
      return std::bit_cast<double>(bits);
    case NumericFormat::kUint:
    case NumericFormat::kSint:
      break;  // integer channels decode into Texel::i
  }
  return 0.0;
}

uint64_t EncodeChannel(const Channel& ch, const Texel& value, size_t index) {
  const double f = value.f[index];
  const unsigned w = ch.bit_width;
  switch (ch.numeric) {
    case NumericFormat::kUnorm: return FloatToUnorm(f, w);
    case NumericFormat::kSrgb: return FloatToUnorm(LinearToSrgb(f), w);
    case NumericFormat::kSnorm: return FloatToSnorm(f, w);
    case NumericFormat::kUscaled:
      if (std::isnan(f)) return 0;
      return static_cast<uint64_t>(std::clamp(std::round(f), 0.0, static_cast<double>(UintMax(w))));
    case NumericFormat::kSscaled: {
      if (std::isnan(f)) return 0;
      const double c = std::clamp(std::round(f), static_cast<double>(SintMin(w)),
                                  static_cast<double>(SintMax(w)));
      return static_cast<uint64_t>(static_cast<int64_t>(c)) & UintMax(w);
    }
    case NumericFormat::kUfloat: return FloatToUnsignedSmallFloat(f, w - 5u);
    case NumericFormat::kSfloat:
      if (w == 16) return FloatToHalfBits(f);
      if (w == 32) return std::bit_cast<uint32_t>(static_cast<float>(f));
      return std::bit_cast<uint64_t>(f);
    case NumericFormat::kUint: return std::min(value.i[index], UintMax(w));
    case NumericFormat::kSint: {
      const int64_t v = std::clamp(static_cast<int64_t>(value.i[index]), SintMin(w), SintMax(w));
      return static_cast<uint64_t>(v) & UintMax(w);
    }
  }
  return 0;
}

}  // namespace

bool FormatInfo::is_srgb() const {
  return encoding != Encoding::kSharedExponent && channel_count > 0 &&
         channels[0].numeric == NumericFormat::kSrgb;
}

TexelClass FormatInfo::texel_class(uint32_t aspect) const {
  for (uint8_t i = 0; i < channel_count; ++i) {
    if (AspectOf(channels[i].component) != aspect) continue;
    if (channels[i].numeric == NumericFormat::kUint) return TexelClass::kUint;
    if (channels[i].numeric == NumericFormat::kSint) return TexelClass::kSint;
    return TexelClass::kFloat;
  }
  return TexelClass::kFloat;
}

unsigned FormatInfo::widest_channel() const {
  unsigned widest = 0;
  for (uint8_t i = 0; i < channel_count; ++i) widest = std::max<unsigned>(widest, channels[i].bit_width);
  return widest;
}

bool FormatInfo::all_channels(NumericFormat numeric) const {
  if (channel_count == 0) return false;
  for (uint8_t i = 0; i < channel_count; ++i) {
    const bool srgb_alpha = numeric == NumericFormat::kSrgb && channels[i].component == Component::kA;
    if (channels[i].numeric != numeric && !srgb_alpha) return false;
  }
  return true;
}

const FormatInfo& LookUpFormat(FormatId format) {
  return TheTable().formats[static_cast<size_t>(format)];
}

std::span<const FormatInfo> SupportedFormats() { return TheTable().formats; }

Texel DecodeTexel(const FormatInfo& format, const std::byte* texel, uint32_t aspect) {
  Texel out;
  if (format.encoding == Encoding::kSharedExponent) {
    uint32_t packed = 0;
    std::memcpy(&packed, texel, sizeof(packed));
    const auto rgb = SharedExponentToFloat(packed);
    out.f = {rgb[0], rgb[1], rgb[2], 1.0};
    return out;
  }
  for (uint8_t i = 0; i < format.channel_count; ++i) {
    const Channel& ch = format.channels[i];
    if (AspectOf(ch.component) != aspect) continue;
    const uint64_t bits = ReadBits(texel, ch.bit_offset, ch.bit_width);
    const size_t index = IndexOf(ch.component);
    if (ch.numeric == NumericFormat::kUint) {
      out.i[index] = bits;
    } else if (ch.numeric == NumericFormat::kSint) {
      out.i[index] = static_cast<uint64_t>(SignExtend(bits, ch.bit_width));
    } else {
      out.f[index] = DecodeFloatChannel(ch, bits);
    }
  }
  return out;
}

void EncodeTexel(const FormatInfo& format, const Texel& value, std::byte* texel, uint32_t aspect) {
  if (format.encoding == Encoding::kSharedExponent) {
    const uint32_t packed = FloatToSharedExponent(value.f[0], value.f[1], value.f[2]);
    std::memcpy(texel, &packed, sizeof(packed));
    return;
  }
  for (uint8_t i = 0; i < format.channel_count; ++i) {
    const Channel& ch = format.channels[i];
    if (AspectOf(ch.component) != aspect) continue;
    WriteBits(texel, ch.bit_offset, ch.bit_width, EncodeChannel(ch, value, IndexOf(ch.component)));
  }
}

const FormatInfo& CopyFormatOfAspect(const FormatInfo& format, uint32_t aspect) {
  if (!(format.has_depth() && format.has_stencil())) return format;
  if (aspect == kAspectStencil) return LookUpFormat(FormatId::kS8_UINT);
  return format.id == FormatId::kD24_UNORM_S8_UINT ? LookUpFormat(FormatId::kX8_D24_UNORM_PACK32)
                                                   : LookUpFormat(FormatId::kD32_SFLOAT);
}

bool FormatsCompatible(const FormatInfo& a, const FormatInfo& b) {
  return std::strcmp(a.compatibility, b.compatibility) == 0;
}

}  // namespace vksim::graphics
