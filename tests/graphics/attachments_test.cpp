// Attachment operation tests: blending into UNORM, SRGB (in linear space: the spec's sRGB
// transfer functions written out here), float and integer attachments with write masks, and
// the depth test and write on D16, D32 and D24S8 (stencil bits untouched) against the spec's
// conversions computed independently.
#include "graphics/attachments.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

namespace vksim::graphics {
namespace {

struct Storage {
  std::vector<std::byte> bytes;
  SubresourceView view;
  explicit Storage(FormatId format, uint32_t w = 4, uint32_t h = 4) {
    view.format = &LookUpFormat(format);
    EXPECT_NE(view.format, nullptr);
    view.width = w;
    view.height = h;
    view.depth = 1;
    view.row_pitch = w * view.format->texel_bytes;
    view.slice_pitch = view.row_pitch * h;
    bytes.resize(view.slice_pitch);
    view.data = bytes.data();
  }
  template <typename T>
  T At(uint32_t x, uint32_t y) const {
    T value;
    std::memcpy(&value, bytes.data() + y * view.row_pitch + x * view.format->texel_bytes,
                sizeof(T));
    return value;
  }
  template <typename T>
  void Set(uint32_t x, uint32_t y, T value) {
    std::memcpy(bytes.data() + y * view.row_pitch + x * view.format->texel_bytes, &value,
                sizeof(T));
  }
};

std::array<uint32_t, 4> Floats(float r, float g, float b, float a) {
  return {std::bit_cast<uint32_t>(r), std::bit_cast<uint32_t>(g), std::bit_cast<uint32_t>(b),
          std::bit_cast<uint32_t>(a)};
}

AttachmentBlendState AlphaBlend() {
  AttachmentBlendState blend;
  blend.blend_enable = true;
  blend.src_color = BlendFactor::kSrcAlpha;
  blend.dst_color = BlendFactor::kOneMinusSrcAlpha;
  blend.src_alpha = BlendFactor::kOne;
  blend.dst_alpha = BlendFactor::kZero;
  return blend;
}

TEST(AttachmentsTest, UnormBlendRoundsToNearest) {
  Storage s(FormatId::kR8G8B8A8_UNORM);
  s.Set<uint32_t>(1, 2, 0xff0000ffu);  // A = 255, B = 0, G = 0, R = 255
  const ColorTarget target{s.view, 0, AlphaBlend()};
  WriteColorFragment(target, 1, 2, Floats(0, 1, 2.0f, 0.25f), {}, {});
  // R = 0 * 0.25 + 1 * 0.75, G = 1 * 0.25, B = clamp(2) * 0.25, A = 0.25.
  const uint32_t texel = s.At<uint32_t>(1, 2);
  EXPECT_EQ(texel & 0xff, static_cast<uint32_t>(std::lround(0.75 * 255)));
  EXPECT_EQ((texel >> 8) & 0xff, static_cast<uint32_t>(std::lround(0.25 * 255)));
  EXPECT_EQ((texel >> 16) & 0xff, static_cast<uint32_t>(std::lround(0.25 * 255)));
  EXPECT_EQ(texel >> 24, static_cast<uint32_t>(std::lround(0.25 * 255)));
  EXPECT_EQ(s.At<uint32_t>(0, 0), 0u);  // nothing else written
}

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double LinearToSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

TEST(AttachmentsTest, SrgbBlendsInLinearSpace) {
  Storage s(FormatId::kR8G8B8A8_SRGB);
  s.Set<uint32_t>(0, 0, 0xff808080u);
  const ColorTarget target{s.view, 0, AlphaBlend()};
  WriteColorFragment(target, 0, 0, Floats(1, 0, 0.5f, 0.5f), {}, {});
  const double dst = SrgbToLinear(128 / 255.0);
  const uint32_t texel = s.At<uint32_t>(0, 0);
  auto expect = [&](double src, uint32_t shift) {
    const double linear = src * 0.5 + dst * 0.5;
    const double code = LinearToSrgb(static_cast<float>(linear)) * 255;
    EXPECT_NEAR(static_cast<double>((texel >> shift) & 0xff), code, 0.6) << shift;
  };
  expect(1, 0);
  expect(0, 8);
  expect(0.5, 16);
  EXPECT_EQ(texel >> 24, static_cast<uint32_t>(std::lround(0.5 * 255)));  // alpha is linear
}

TEST(AttachmentsTest, FloatAttachmentsAreNotClampedAndMasksKeepComponents) {
  Storage s(FormatId::kR32G32B32A32_SFLOAT);
  AttachmentBlendState blend;
  blend.blend_enable = true;
  blend.src_color = blend.src_alpha = BlendFactor::kConstantColor;
  blend.dst_color = blend.dst_alpha = BlendFactor::kOne;
  blend.write_mask = kWriteR | kWriteA;
  s.Set<std::array<float, 4>>(3, 3, {1, 2, 3, 4});
  WriteColorFragment(ColorTarget{s.view, 0, blend}, 3, 3, Floats(10, 10, 10, -10), {},
                     {2, 2, 2, 2});
  const auto value = s.At<std::array<float, 4>>(3, 3);
  EXPECT_EQ(value[0], 21.0f);
  EXPECT_EQ(value[1], 2.0f);
  EXPECT_EQ(value[2], 3.0f);
  EXPECT_EQ(value[3], -16.0f);
}

TEST(AttachmentsTest, IntegerAttachmentsTakeTheBitsUnblended) {
  Storage u(FormatId::kR32G32_UINT);
  AttachmentBlendState blend = AlphaBlend();  // ignored: integer formats never blend
  blend.write_mask = kWriteG;
  u.Set<std::array<uint32_t, 2>>(0, 1, {7, 8});
  WriteColorFragment(ColorTarget{u.view, 0, blend}, 0, 1, {0xdeadbeefu, 0xfeedfaceu, 1, 2}, {}, {});
  EXPECT_EQ((u.At<std::array<uint32_t, 2>>(0, 1)), (std::array<uint32_t, 2>{7, 0xfeedfaceu}));
  Storage i(FormatId::kR8_SINT);
  blend.write_mask = kWriteAll;
  WriteColorFragment(ColorTarget{i.view, 0, blend}, 2, 0, {static_cast<uint32_t>(-5), 0, 0, 0}, {},
                     {});
  EXPECT_EQ(i.At<int8_t>(2, 0), -5);
  WriteColorFragment(ColorTarget{i.view, 0, blend}, 2, 0, {static_cast<uint32_t>(-500), 0, 0, 0},
                     {}, {});
  EXPECT_EQ(i.At<int8_t>(2, 0), -128);  // saturates (EncodeTexel's integer rule)
  EXPECT_FALSE(IsBlendable(*i.view.format));
  EXPECT_TRUE(IsBlendable(LookUpFormat(FormatId::kR8G8B8A8_SRGB)));
}

TEST(AttachmentsTest, DepthTestAndWriteOnEachRepresentation) {
  DepthState less;
  less.test_enable = less.write_enable = true;
  less.compare_op = CompareOp::kLess;
  {
    Storage d(FormatId::kD16_UNORM);
    d.Set<uint16_t>(1, 1, 40000);
    const DepthTarget target{d.view, 0, less};
    EXPECT_FALSE(TestAndWriteDepth(target, 1, 1, 0.7));  // 0.7 * 65535 = 45874.5 -> 45875 > 40000
    EXPECT_EQ(d.At<uint16_t>(1, 1), 40000);
    EXPECT_TRUE(TestAndWriteDepth(target, 1, 1, 0.5));
    EXPECT_EQ(d.At<uint16_t>(1, 1), static_cast<uint16_t>(std::lround(0.5 * 65535)));
  }
  {
    Storage d(FormatId::kD32_SFLOAT);
    d.Set<float>(0, 0, 0.25f);
    DepthState equal = less;
    equal.compare_op = CompareOp::kEqual;
    EXPECT_TRUE(TestAndWriteDepth(DepthTarget{d.view, 0, equal}, 0, 0, static_cast<double>(0.25f)));
    EXPECT_FALSE(TestAndWriteDepth(DepthTarget{d.view, 0, equal}, 0, 0, 0.2500001));
    EXPECT_TRUE(TestAndWriteDepth(DepthTarget{d.view, 0, less}, 0, 0, 0.1));
    EXPECT_EQ(d.At<float>(0, 0), 0.1f);
  }
  {
    Storage d(FormatId::kD24_UNORM_S8_UINT);
    d.Set<uint32_t>(2, 3, 0xab000000u | 0xffffffu);  // stencil 0xab, depth 1.0
    EXPECT_TRUE(TestAndWriteDepth(DepthTarget{d.view, 0, less}, 2, 3, 0.5));
    const uint32_t texel = d.At<uint32_t>(2, 3);
    EXPECT_EQ(texel >> 24, 0xabu);
    EXPECT_EQ(texel & 0xffffff, static_cast<uint32_t>(std::lround(0.5 * 16777215)));
    EXPECT_EQ(DepthRepresentationOf(*d.view.format).unorm_bits, 24u);
  }
  {
    // Test disabled: passes, writes nothing.
    Storage d(FormatId::kD32_SFLOAT);
    DepthState off = less;
    off.test_enable = false;
    EXPECT_TRUE(TestAndWriteDepth(DepthTarget{d.view, 0, off}, 0, 0, 0.5));
    EXPECT_EQ(d.At<float>(0, 0), 0.0f);
  }
}

}  // namespace
}  // namespace vksim::graphics
