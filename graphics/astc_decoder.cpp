// ASTC blocks decoded by astcenc (see astc_decoder.h).
#include "graphics/astc_decoder.h"

#include <astcenc.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

struct Decoder {
  std::mutex mutex;
  astcenc_context* context = nullptr;
  astcenc_error status = ASTCENC_SUCCESS;
  ~Decoder() {
    if (context != nullptr) astcenc_context_free(context);
  }
};

Decoder& DecoderFor(unsigned width, unsigned height, bool srgb) {
  static std::mutex map_mutex;
  static std::map<std::tuple<unsigned, unsigned, bool>, std::unique_ptr<Decoder>> decoders;
  std::lock_guard lock(map_mutex);
  auto& slot = decoders[{width, height, srgb}];
  if (!slot) {
    slot = std::make_unique<Decoder>();
    astcenc_config config{};
    slot->status = astcenc_config_init(srgb ? ASTCENC_PRF_LDR_SRGB : ASTCENC_PRF_LDR, width, height,
                                       1, ASTCENC_PRE_FASTEST, ASTCENC_FLG_DECOMPRESS_ONLY, &config);
    if (slot->status == ASTCENC_SUCCESS) {
      slot->status = astcenc_context_alloc(&config, 1, &slot->context);
    }
  }
  return *slot;
}

}  // namespace

bool DecodeAstcBlock(const FormatInfo& format, const std::byte* block, std::span<Texel> texels,
                     const char** error) {
  const unsigned width = format.block_width, height = format.block_height;
  const bool srgb = format.is_srgb();
  Decoder& decoder = DecoderFor(width, height, srgb);
  astcenc_error status = decoder.status;
  std::array<float, 12 * 12 * 4> rgba{};
  std::array<uint8_t, 12 * 12 * 4> srgb_bytes{};
  if (status == ASTCENC_SUCCESS) {
    void* slice = srgb ? static_cast<void*>(srgb_bytes.data()) : static_cast<void*>(rgba.data());
    astcenc_image image{width, height, 1, srgb ? ASTCENC_TYPE_U8 : ASTCENC_TYPE_F32, &slice};
    const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
    std::lock_guard lock(decoder.mutex);
    status = astcenc_decompress_image(decoder.context, reinterpret_cast<const uint8_t*>(block), 16,
                                      &image, &identity, 0);
    astcenc_decompress_reset(decoder.context);
  }
  if (status != ASTCENC_SUCCESS) {
    if (error != nullptr) *error = astcenc_get_error_string(status);
    return false;
  }
  for (unsigned t = 0; t < width * height && t < texels.size(); ++t) {
    Texel& out = texels[t];
    for (size_t c = 0; c < 4; ++c) {
      if (srgb) {
        const double encoded = srgb_bytes[t * 4 + c] / 255.0;
        out.f[c] = c < 3 ? SrgbToLinear(encoded) : encoded;
      } else {
        out.f[c] = rgba[t * 4 + c];
      }
    }
    // astcenc's float output marks an error block with NaNs; in the LDR profiles the error color
    // is opaque magenta (Khronos Data Format Specification, ASTC "Illegal Encodings").
    if (std::isnan(out.f[0])) out.f = {1.0, 0.0, 1.0, 1.0};
  }
  return true;
}

}  // namespace vksim::graphics
