// Texel access and vkCmdBlitImage's scaled copy against a reference written from the spec's
// "Image Copies With Scaling" text: destination texel centers mapped into the source region,
// then nearest or bilinear sampling with clamp-to-edge, then the destination format's encode.
#include "graphics/image_access.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace vksim::graphics {
namespace {

struct TestImage {
  std::vector<std::byte> bytes;
  SubresourceView view;
  TestImage(FormatId format, uint32_t width, uint32_t height) {
    const FormatInfo* info = &LookUpFormat(format);
    const uint32_t bw = (width + info->block_width - 1) / info->block_width;
    const uint32_t bh = (height + info->block_height - 1) / info->block_height;
    bytes.resize(size_t{bw} * bh * info->texel_bytes);
    view = {info, bytes.data(), width, height, 1, size_t{bw} * info->texel_bytes,
            bytes.size()};
  }
};

double Source(int i, int j, int c) { return ((i * 7 + j * 13 + c * 29) % 256) / 255.0; }

double Reference(int sw, int sh, double u, double v, int c, bool linear) {
  auto at = [&](int i, int j) { return Source(std::clamp(i, 0, sw - 1), std::clamp(j, 0, sh - 1), c); };
  if (!linear) return at(static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)));
  const double fu = u - 0.5, fv = v - 0.5;
  const int i = static_cast<int>(std::floor(fu)), j = static_cast<int>(std::floor(fv));
  const double a = fu - i, b = fv - j;
  return (1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
         a * b * at(i + 1, j + 1);
}

TEST(BlitTest, ScaledFlippedFormatConvertingMatchesTheSpecsMapping) {
  const int sw = 16, sh = 12, dw = 7, dh = 5;
  TestImage src(FormatId::kR8G8B8A8_UNORM, sw, sh);
  for (int j = 0; j < sh; ++j) {
    for (int i = 0; i < sw; ++i) {
      Texel t;
      for (int c = 0; c < 4; ++c) t.f[static_cast<size_t>(c)] = Source(i, j, c);
      WriteTexel(src.view, static_cast<uint32_t>(i), static_cast<uint32_t>(j), 0, kAspectColor, t);
    }
  }
  for (bool linear : {false, true}) {
    TestImage dst(FormatId::kR32G32B32A32_SFLOAT, dw, dh);
    // Source (1, 0)-(15, 11) onto destination (7, 0)-(0, 5): scaled down and flipped in x.
    BlitRegion(src.view, {1, 0, 0}, {15, 11, 1}, dst.view, {dw, 0, 0}, {0, dh, 1}, kAspectColor,
               linear ? BlitFilter::kLinear : BlitFilter::kNearest);
    for (int y = 0; y < dh; ++y) {
      for (int x = 0; x < dw; ++x) {
        const double u = 1 + (x + 0.5 - dw) * (15.0 - 1.0) / (0 - dw);
        const double v = 0 + (y + 0.5) * 11.0 / dh;
        const Texel got = ReadTexel(dst.view, static_cast<uint32_t>(x), static_cast<uint32_t>(y), 0, kAspectColor);
        for (int c = 0; c < 4; ++c) {
          const double want = Reference(sw, sh, u, v, c, linear);
          ASSERT_NEAR(got.f[static_cast<size_t>(c)], want, 1e-6) << x << "," << y << " " << c << " " << linear;
        }
      }
    }
  }
}

TEST(BlitTest, SrgbSourcesAreFilteredInLinearSpace) {
  TestImage src(FormatId::kR8_SRGB, 2, 1);
  src.bytes[0] = std::byte{0};
  src.bytes[1] = std::byte{255};
  TestImage dst(FormatId::kR32_SFLOAT, 1, 1);
  BlitRegion(src.view, {0, 0, 0}, {2, 1, 1}, dst.view, {0, 0, 0}, {1, 1, 1}, kAspectColor,
             BlitFilter::kLinear);
  EXPECT_NEAR(ReadTexel(dst.view, 0, 0, 0, kAspectColor).f[0], 0.5, 1e-6);  // not sRGB 0.5
}

TEST(ImageAccessTest, CompressedTexelsComeFromTheirBlock) {
  TestImage image(FormatId::kASTC_4x4_UNORM_BLOCK, 8, 4);
  // Two void-extent blocks: black, then white.
  const uint64_t header = 0xFFFFFFFFFFFFFDFCull, white = ~uint64_t{0};
  std::memcpy(image.bytes.data(), &header, 8);
  std::memcpy(image.bytes.data() + 16, &header, 8);
  std::memcpy(image.bytes.data() + 24, &white, 8);
  EXPECT_EQ(ReadTexel(image.view, 3, 3, 0, kAspectColor).f[0], 0.0);
  EXPECT_EQ(ReadTexel(image.view, 4, 0, 0, kAspectColor).f[0], 1.0);
  EXPECT_EQ(ReadTexel(image.view, 7, 2, 0, kAspectColor).f[3], 1.0);
}

}  // namespace
}  // namespace vksim::graphics
