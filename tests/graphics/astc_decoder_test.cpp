// ASTC decoding: constant-color ("void-extent") blocks, whose decoded value the ASTC
// specification fixes bit for bit, and compressed images whose blocks must decode to what
// astcenc's own whole-image decompressor returns, for every 2-D block size.
#include "graphics/astc_decoder.h"

#include <astcenc.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

// A 2-D LDR void-extent block: bits 0-8 = 0x1FC, bit 9 = 0 (LDR), bits 10-11 = 3, the extent
// coordinates all ones (no extent), then R, G, B, A as UNORM16 in bits 64-127.
std::array<std::byte, 16> VoidExtentBlock(uint16_t r, uint16_t g, uint16_t b, uint16_t a) {
  const uint64_t low = 0xFFFFFFFFFFFFFDFCull;
  const uint64_t high = uint64_t{r} | (uint64_t{g} << 16) | (uint64_t{b} << 32) | (uint64_t{a} << 48);
  std::array<std::byte, 16> block;
  std::memcpy(block.data(), &low, 8);
  std::memcpy(block.data() + 8, &high, 8);
  return block;
}

// Vulkan's default ASTC decode mode is float16: the UNORM16 color c decodes to c / 65535
// rounded to a float16 (VK_EXT_astc_decode_mode, "decodeMode"), 0xFFFF to exactly 1.
double Float16Of(double value) { return HalfBitsToFloat(FloatToHalfBits(value)); }

TEST(AstcDecoderTest, VoidExtentBlocksDecodeToTheirUnorm16ColorInFloat16) {
  const FormatInfo& format = LookUpFormat(FormatId::kASTC_6x5_UNORM_BLOCK);
  const auto block = VoidExtentBlock(0xFFFF, 0x0000, 0x8000, 0x4000);
  std::vector<Texel> texels(30);
  ASSERT_TRUE(DecodeAstcBlock(format, block.data(), texels));
  for (const Texel& t : texels) {
    EXPECT_EQ(t.f[0], 1.0);
    EXPECT_EQ(t.f[1], 0.0);
    EXPECT_EQ(t.f[2], Float16Of(0x8000 / 65535.0));
    EXPECT_EQ(t.f[3], Float16Of(0x4000 / 65535.0));
    EXPECT_NE(t.f[3], 0x4000 / 65535.0);
  }
}

TEST(AstcDecoderTest, SrgbBlocksDecodeToLinear) {
  // In sRGB mode the ASTC spec takes the top 8 bits of each UNORM16 color as the sRGB value.
  const FormatInfo& format = LookUpFormat(FormatId::kASTC_4x4_SRGB_BLOCK);
  const auto block = VoidExtentBlock((188 << 8) | 0xC0, 0xFFFF, 0, 0x8000);
  std::vector<Texel> texels(16);
  ASSERT_TRUE(DecodeAstcBlock(format, block.data(), texels));
  EXPECT_EQ(texels[5].f[0], SrgbToLinear(188 / 255.0));
  EXPECT_EQ(texels[5].f[1], 1.0);
  EXPECT_EQ(texels[5].f[2], 0.0);
  EXPECT_EQ(texels[5].f[3], 128 / 255.0);  // alpha stays linear
}

TEST(AstcDecoderTest, ReservedBlocksDecodeToTheErrorColor) {
  std::array<std::byte, 16> reserved{};  // block mode 0 is reserved
  const FormatInfo& format = LookUpFormat(FormatId::kASTC_4x4_UNORM_BLOCK);
  std::vector<Texel> texels(16);
  ASSERT_TRUE(DecodeAstcBlock(format, reserved.data(), texels));
  EXPECT_EQ(texels[0].f, (std::array<double, 4>{1, 0, 1, 1}));
}

class AstcEveryBlockSizeTest : public ::testing::TestWithParam<FormatId> {};

TEST_P(AstcEveryBlockSizeTest, BlocksMatchAstcencsWholeImageDecode) {
  const FormatInfo& format = LookUpFormat(GetParam());
  const bool srgb = format.is_srgb();
  const unsigned bw = format.block_width, bh = format.block_height;
  const unsigned blocks_x = 2, blocks_y = 2, width = bw * blocks_x, height = bh * blocks_y;
  std::vector<uint8_t> source(width * height * 4);
  for (unsigned y = 0; y < height; ++y) {
    for (unsigned x = 0; x < width; ++x) {
      uint8_t* p = &source[(y * width + x) * 4];
      p[0] = static_cast<uint8_t>(x * 255 / width);
      p[1] = static_cast<uint8_t>(y * 255 / height);
      p[2] = static_cast<uint8_t>((x + y) * 4);
      p[3] = static_cast<uint8_t>(255 - x * 3);
    }
  }
  const astcenc_profile profile = srgb ? ASTCENC_PRF_LDR_SRGB : ASTCENC_PRF_LDR;
  astcenc_config config{};
  ASSERT_EQ(astcenc_config_init(profile, bw, bh, 1, ASTCENC_PRE_MEDIUM, 0, &config), ASTCENC_SUCCESS);
  astcenc_context* context = nullptr;
  ASSERT_EQ(astcenc_context_alloc(&config, 1, &context), ASTCENC_SUCCESS);
  const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
  void* source_slice = source.data();
  astcenc_image source_image{width, height, 1, ASTCENC_TYPE_U8, &source_slice};
  std::vector<uint8_t> compressed(blocks_x * blocks_y * 16);
  ASSERT_EQ(astcenc_compress_image(context, &source_image, &identity, compressed.data(),
                                   compressed.size(), 0), ASTCENC_SUCCESS);
  // astcenc's own decode: float16-precision floats for UNORM, 8-bit values for sRGB.
  std::vector<float> reference(width * height * 4);
  std::vector<uint8_t> reference_bytes(width * height * 4);
  void* reference_slice = srgb ? static_cast<void*>(reference_bytes.data())
                               : static_cast<void*>(reference.data());
  astcenc_image reference_image{width, height, 1, srgb ? ASTCENC_TYPE_U8 : ASTCENC_TYPE_F32,
                                &reference_slice};
  ASSERT_EQ(astcenc_decompress_image(context, compressed.data(), compressed.size(),
                                     &reference_image, &identity, 0), ASTCENC_SUCCESS);
  astcenc_context_free(context);

  std::vector<Texel> texels(bw * bh);
  double total_error = 0;
  for (unsigned by = 0; by < blocks_y; ++by) {
    for (unsigned bx = 0; bx < blocks_x; ++bx) {
      const auto* block = reinterpret_cast<const std::byte*>(&compressed[(by * blocks_x + bx) * 16]);
      ASSERT_TRUE(DecodeAstcBlock(format, block, texels));
      for (unsigned ty = 0; ty < bh; ++ty) {
        for (unsigned tx = 0; tx < bw; ++tx) {
          const size_t at = ((by * bh + ty) * width + bx * bw + tx) * 4;
          const Texel& got = texels[ty * bw + tx];
          for (size_t c = 0; c < 4; ++c) {
            const double want = srgb ? reference_bytes[at + c] / 255.0 : reference[at + c];
            const double expected = srgb && c < 3 ? SrgbToLinear(want) : want;
            ASSERT_EQ(got.f[c], expected) << format.name << " block " << bx << "," << by;
          }
          // And the compressor kept the picture (on average; single texels may be far off).
          total_error += std::abs((srgb ? LinearToSrgb(got.f[0]) : got.f[0]) - source[at] / 255.0);
        }
      }
    }
  }
  EXPECT_LT(total_error / (width * height), 0.1);  // loose: 2 bpp at 12x12 blocks
}

std::vector<FormatId> AstcFormats() {
  std::vector<FormatId> formats;
  for (const FormatInfo& f : SupportedFormats()) {
    if (f.encoding == Encoding::kAstc) formats.push_back(f.id);
  }
  return formats;
}

INSTANTIATE_TEST_SUITE_P(AllLdr, AstcEveryBlockSizeTest, ::testing::ValuesIn(AstcFormats()),
                         [](const auto& param_info) {
                           return std::string(LookUpFormat(param_info.param).name);
                         });

}  // namespace
}  // namespace vksim::graphics
