// ASTC LDR decoding through ARM's reference codec (astcenc, Debian's libastcenc-dev), instead of
// a decoder of our own. One decompress-only astcenc context per block footprint and profile
// (LDR for *_UNORM_BLOCK, LDR_SRGB for *_SRGB_BLOCK) is made on first use and shared; a mutex
// serializes its use, because an astcenc context decodes one image at a time.
//
// Results are RGBA floats: UNORM formats give astcenc's decoded UNORM16 values rounded to
// float16, the precision of Vulkan's default ASTC decode mode; sRGB formats give the 8-bit values astcenc returns (the top 8 bits of
// each UNORM16 color, as the ASTC specification says for sRGB), converted to linear with the sRGB
// EOTF (alpha stays linear). Invalid blocks decode to the LDR error color, opaque magenta.
#pragma once

#include <cstddef>
#include <span>

#include "graphics/format.h"

namespace vksim::graphics {

// Decodes the 16-byte ASTC block at `block` into block_width * block_height texels, row by
// row. `texels` must hold that many. False when astcenc itself failed (message in `error`).
bool DecodeAstcBlock(const FormatInfo& format, const std::byte* block, std::span<Texel> texels,
                     const char** error = nullptr);

}  // namespace vksim::graphics
