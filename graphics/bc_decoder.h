// BC1-BC5 block decoding, and the entry point for every BC format (S3TC and RGTC; Vulkan's
// "Block-Compressed Image Formats", defined by the Khronos Data Format Specification, sections "S3TC Compressed Texture Image Formats" and
// "RGTC Compressed Texture Image Formats"). Each texel is computed exactly as the specification's
// formulas write it: endpoints are UNORM (5/6/8-bit) or SNORM (8-bit) values and the interpolated
// ones are the rational mixes the tables give ((2 RGB0 + RGB1) / 3, ((7 - k) red0 + k red1) / 7,
// ...), each rounded once to double. sRGB formats apply the sRGB EOTF to the decoded R, G, B
// (the interpolation happens on the encoded values); alpha stays linear.
//
// Why not libsquish (Debian's libsquish-dev, the first choice): squish decodes to 8-bit
// RGBA, expanding 5/6-bit endpoints by bit replication and truncating (2c0 + c1) / 3 to an
// integer, so its texels differ from the specification's values by up to about 1.4/255 (measured
// in tests/graphics/bc_decoder_test.cpp, which keeps squish as an independent check of the BC1-BC3
// layouts: every texel must lie within 1.5/255 of it), and the packaged squish 1.15 decodes
// blocks flagged BC4 or BC5 as if they were DXT1 colors (no BC4/BC5 decoding at all).
//
// Choices the specification leaves open, made here: a signed endpoint of -128 is -1.0 before
// interpolating (as SNORM conversion maps it); the signed comparison red0 > red1 uses the raw
// two's-complement values. BC6H and BC7 blocks are decoded by graphics/bptc_decoder.h, through the
// same entry point.
#pragma once

#include <cstddef>
#include <cstdint>

#include "graphics/format.h"

namespace vksim::graphics {

// Whether `format` is one of the BC1-BC7 encodings (BC6H and BC7 by bptc_decoder.h).
bool IsBcEncoding(Encoding encoding);

// Texel (x, y) (each 0..3) of the BC block at `block` (8 or 16 bytes by the format), as RGBA:
// channels the format lacks read 0 (G, B) and 1 (A), the spec's "Conversion to RGBA".
Texel DecodeBcTexel(const FormatInfo& format, const std::byte* block, uint32_t x, uint32_t y);

}  // namespace vksim::graphics
