// BC6H and BC7 block decoding (BPTC; Vulkan's "Block-Compressed Image Formats", defined by the
// Khronos Data Format Specification, section "BPTC Compressed Texture Image Formats"). Every BC7
// mode (0-7: subsets, partitions, rotation, index selection, endpoint and shared P-bits) and every
// BC6H mode (the fourteen of the spec's "Block formats for BC6H block modes", transformed and
// plain endpoints, one or two subsets, unsigned and signed) is decoded by the spec's rules:
//
// - BC7: endpoints are the stored bits (plus the P-bit below them) as the high bits of a byte,
//   the top bits replicated into the rest; each channel is interpolated with the 6-bit factor of
//   "BPTC interpolation factors" as ((64 - w) e0 + w e1 + 32) >> 6 (the integer rounding of the
//   Direct3D 11 functional specification, which the Data Format Specification leaves implicit);
//   the rotation bits swap alpha with a colour channel; the 8-bit result is UNORM (sRGB formats:
//   then the sRGB EOTF on R, G, B). The reserved mode (low byte 0) decodes to (0, 0, 0, 0).
// - BC6H: the mode's bit fields fill the endpoints, which are sign-extended and (transformed
//   modes) offset from endpoint 0 wrapped at the endpoint bits, unquantized with the spec's
//   pseudocode, interpolated as BC7's, then scaled by 31/64 (unsigned) or 31/32 with the sign put
//   back (signed) into a half float. Reserved modes (19, 23, 27, 31) decode to (0, 0, 0, 1).
//
// The spec's own tables are transcribed in bptc_decoder.cpp (partition tables packed as one bit
// or two bits per texel, texel 4y + x at bit (4y + x) or 2(4y + x)); the Data Format
// Specification 1.3 text omits the last field, b3[3], of BC6H modes 0 and 2 (82 bits are needed
// before the indices; the Direct3D layout ends both modes with it), added here.
#pragma once

#include <cstddef>

#include "graphics/format.h"

namespace vksim::graphics {

// Texel `texel` (4y + x) of a BC7 block (16 bytes), RGBA; `srgb` for BC7_SRGB_BLOCK.
Texel DecodeBc7Texel(const std::byte* block, unsigned texel, bool srgb);
// Texel `texel` of a BC6H block (16 bytes): RGB half-float values, alpha 1.
Texel DecodeBc6hTexel(const std::byte* block, unsigned texel, bool is_signed);

}  // namespace vksim::graphics
