// Sampling checked against a reference written independently from the spec's text: the wrapping
// patterns spelled out as sequences, filtering as tent-weighted sums over every texel of the
// level, level selection from the spec's rounding rule, per mode and per format class
// (float, UNORM, sRGB, integer, depth compare).
#include "graphics/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace vksim::graphics {
namespace {

struct TestTexture {
  std::vector<std::vector<std::byte>> storage;
  SampledImage image;
  // Levels of `format`, level l of size max(1, w >> l) x max(1, h >> l), texel (i, j) of level l
  // encoded from value(l, i, j).
  TestTexture(FormatId format, uint32_t w, uint32_t h, uint32_t levels,
              const std::function<Texel(uint32_t, uint32_t, uint32_t)>& value) {
    image.format = &LookUpFormat(format);
    image.aspect = image.format->has_depth() ? kAspectDepth : kAspectColor;
    image.level_count = levels;
    storage.resize(levels);
    for (uint32_t l = 0; l < levels; ++l) {
      const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
      storage[l].resize(size_t{lw} * lh * image.format->texel_bytes);
      image.levels[l] = {image.format, storage[l].data(), lw, lh, 1,
                         size_t{lw} * image.format->texel_bytes, storage[l].size()};
      for (uint32_t j = 0; j < lh; ++j) {
        for (uint32_t i = 0; i < lw; ++i) WriteTexel(image.levels[l], i, j, 0, image.aspect, value(l, i, j));
      }
    }
  }
};

Texel Value(double v) {
  Texel t;
  t.f = {v, v, v, 1};
  return t;
}

TEST(WrapTest, AddressModesFollowTheSpecsPatterns) {
  // Size 4, i from -9 to 9.
  const int64_t repeat[] = {3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
  const int64_t mirrored[] = {0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  const int64_t mirror_clamp[] = {3, 3, 3, 3, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3};
  for (int64_t i = -9; i <= 9; ++i) {
    const size_t n = static_cast<size_t>(i + 9);
    EXPECT_EQ(WrapTexel(i, 4, AddressMode::kRepeat), repeat[n]) << i;
    EXPECT_EQ(WrapTexel(i, 4, AddressMode::kMirroredRepeat), mirrored[n]) << i;
    EXPECT_EQ(WrapTexel(i, 4, AddressMode::kMirrorClampToEdge), mirror_clamp[n]) << i;
    EXPECT_EQ(WrapTexel(i, 4, AddressMode::kClampToEdge), std::clamp<int64_t>(i, 0, 3));
    EXPECT_EQ(WrapTexel(i, 4, AddressMode::kClampToBorder), std::clamp<int64_t>(i, -1, 4));
  }
}

// Regression: a dimension of size 0 divided by zero in REPEAT and MIRRORED_REPEAT (SIGFPE) and
// clamped to an empty range in the others. Now every coordinate stays outside (-1).
TEST(WrapTest, AZeroSizeDimensionWrapsEveryCoordinateOutside) {
  for (AddressMode mode : {AddressMode::kRepeat, AddressMode::kMirroredRepeat, AddressMode::kClampToEdge,
                           AddressMode::kClampToBorder, AddressMode::kMirrorClampToEdge}) {
    for (int64_t i : {-5, -1, 0, 1, 7}) EXPECT_EQ(WrapTexel(i, 0, mode), -1) << static_cast<int>(mode) << " " << i;
  }
}

TEST(WrapTest, SamplingAZeroSizeViewReadsTheBorderWithoutTouchingMemory) {
  // A texel buffer of no elements viewed as a sampled image (what a zero-range view gives), and
  // a view without levels: both sample and gather to transparent black, linear and nearest.
  const FormatInfo& format = LookUpFormat(FormatId::kR8G8B8A8_UNORM);
  SampledImage empty;
  empty.format = &format;
  empty.dimensions = 2;
  empty.levels[0] = {&format, nullptr, 0, 0, 1, 0, 0};
  SampledImage no_levels = empty;
  no_levels.level_count = 0;
  for (const SampledImage* image : {&empty, &no_levels}) {
    for (Filter filter : {Filter::kNearest, Filter::kLinear}) {
      SamplerState sampler;
      sampler.mag_filter = sampler.min_filter = filter;
      SampleCoordinates at;
      at.coord = {0.3, 0.6, 0};
      const Texel t = Sample(sampler, *image, at, 0.0);
      EXPECT_EQ(t.f, (std::array<double, 4>{0, 0, 0, 0}));
      EXPECT_EQ(Gather(sampler, *image, at, 1).f, (std::array<double, 4>{0, 0, 0, 0}));
    }
  }
}

// f(i, j) at texel centers, tent-filtered over the whole level with clamp-to-edge: the reference
// for bilinear filtering (weights max(0, 1 - |u - 0.5 - i|) per axis).
double TentReference(const std::function<double(int, int)>& f, int w, int h, double u, double v) {
  double sum = 0;
  for (int j = -2; j < h + 2; ++j) {
    for (int i = -2; i < w + 2; ++i) {
      const double wi = std::max(0.0, 1 - std::abs(u - 0.5 - i));
      const double wj = std::max(0.0, 1 - std::abs(v - 0.5 - j));
      if (wi * wj == 0) continue;
      sum += wi * wj * f(std::clamp(i, 0, w - 1), std::clamp(j, 0, h - 1));
    }
  }
  return sum;
}

TEST(FilterTest, NearestAndLinearMatchTheReferenceForEachFormatClass) {
  const int w = 5, h = 3;
  // k / 255 is exact in UNORM8 and UNORM16 (k * 257 / 65535); float32 stores its rounding.
  for (FormatId format : {FormatId::kR32_SFLOAT, FormatId::kR8_UNORM, FormatId::kR16_UNORM}) {
    auto f = [format](int i, int j) {
      const double v = ((i * 37 + j * 91) % 255) / 255.0;
      return format == FormatId::kR32_SFLOAT ? static_cast<double>(static_cast<float>(v)) : v;
    };
    TestTexture tex(format, w, h, 1, [&](uint32_t, uint32_t i, uint32_t j) { return Value(f(int(i), int(j))); });
    SamplerState s;
    s.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
    for (double sx : {0.0, 0.13, 0.5, 0.61, 0.999, 1.2}) {
      for (double ty : {-0.1, 0.25, 0.77}) {
        SampleCoordinates at;
        at.coord = {sx, ty, 0};
        s.mag_filter = Filter::kNearest;
        const int ni = std::clamp(static_cast<int>(std::floor(sx * w)), 0, w - 1);
        const int nj = std::clamp(static_cast<int>(std::floor(ty * h)), 0, h - 1);
        EXPECT_NEAR(Sample(s, tex.image, at, 0).f[0], f(ni, nj), 1e-12);
        s.mag_filter = Filter::kLinear;
        EXPECT_NEAR(Sample(s, tex.image, at, 0).f[0], TentReference(f, w, h, sx * w, ty * h), 1e-9)
            << LookUpFormat(format).name << " " << sx << "," << ty;
      }
    }
  }
}

TEST(FilterTest, SrgbIsFilteredAfterConversionToLinear) {
  TestTexture tex(FormatId::kR8G8B8A8_SRGB, 2, 1, 1, [](uint32_t, uint32_t i, uint32_t) {
    Texel t;
    t.f = {i == 0 ? 0.0 : 1.0, 0.2, 0.2, i == 0 ? 0.0 : 1.0};
    return t;
  });
  SamplerState s;
  s.mag_filter = Filter::kLinear;
  s.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
  SampleCoordinates at;
  at.coord = {0.5, 0.5, 0};
  const Texel t = Sample(s, tex.image, at, 0);
  EXPECT_NEAR(t.f[0], 0.5, 1e-9);
  EXPECT_NEAR(t.f[3], 0.5, 1e-9);
}

TEST(FilterTest, BorderColorsReplaceTexelsOutside) {
  TestTexture tex(FormatId::kR8G8B8A8_UNORM, 2, 2, 1, [](uint32_t, uint32_t, uint32_t) { return Value(0.5); });
  SamplerState s;
  s.address = {AddressMode::kClampToBorder, AddressMode::kClampToBorder, AddressMode::kClampToBorder};
  SampleCoordinates at;
  at.coord = {-0.1, 0.5, 0};
  for (auto [border, expected] : {std::pair{BorderColor::kTransparentBlack, std::array<double, 4>{0, 0, 0, 0}},
                                  std::pair{BorderColor::kOpaqueBlack, std::array<double, 4>{0, 0, 0, 1}},
                                  std::pair{BorderColor::kOpaqueWhite, std::array<double, 4>{1, 1, 1, 1}}}) {
    s.border = border;
    EXPECT_EQ(Sample(s, tex.image, at, 0).f, expected);
  }
  // Linear at the edge: half border, half texel.
  s.border = BorderColor::kOpaqueWhite;
  s.mag_filter = Filter::kLinear;
  at.coord = {0.0, 0.5, 0};
  EXPECT_NEAR(Sample(s, tex.image, at, 0).f[0], (1 + 128 / 255.0) / 2, 1e-9);
}

TEST(LodTest, LevelSelectionBiasAndClampsFollowTheSpec) {
  TestTexture tex(FormatId::kR32_SFLOAT, 8, 8, 4, [](uint32_t l, uint32_t, uint32_t) { return Value(l * 10.0); });
  SamplerState s;
  SampleCoordinates at;
  at.coord = {0.3, 0.6, 0};
  auto sample = [&](double lod) { return Sample(s, tex.image, at, lod).f[0]; };
  // Nearest: level = ceil(lambda + 0.5) - 1, clamped to [0, q].
  s.mipmap_mode = MipmapMode::kNearest;
  EXPECT_EQ(sample(0.5), 0.0);
  EXPECT_EQ(sample(0.51), 10.0);
  EXPECT_EQ(sample(1.49), 10.0);
  EXPECT_EQ(sample(2.6), 30.0);
  EXPECT_EQ(sample(9.0), 30.0);
  EXPECT_EQ(sample(-3.0), 0.0);
  // Linear: between floor(lambda) and the next level.
  s.mipmap_mode = MipmapMode::kLinear;
  EXPECT_NEAR(sample(1.25), 12.5, 1e-12);
  EXPECT_NEAR(sample(2.9), 29.0, 1e-12);
  EXPECT_NEAR(sample(3.5), 30.0, 1e-12);
  // Bias, then the clamps.
  s.mip_lod_bias = 1.0;
  EXPECT_NEAR(sample(0.5), 15.0, 1e-12);
  s.mip_lod_bias = 0;
  s.min_lod = 2.0;
  EXPECT_NEAR(sample(0.0), 20.0, 1e-12);
  s.min_lod = 0;
  s.max_lod = 1.0;
  EXPECT_NEAR(sample(3.0), 10.0, 1e-12);
  // Gradients: a derivative of one level-0 texel per pixel is lambda 0; of four, lambda 2.
  EXPECT_NEAR(LodFromGradients(tex.image, {0.5, 0.5, 0}, {1.0 / 8, 0, 0}, {0, 1.0 / 8, 0}), 0.0, 1e-12);
  EXPECT_NEAR(LodFromGradients(tex.image, {0.5, 0.5, 0}, {4.0 / 8, 0, 0}, {0, 1.0 / 8, 0}), 2.0, 1e-12);
}

TEST(LodTest, MagnificationAndMinificationPickTheirFilters) {
  TestTexture tex(FormatId::kR32_SFLOAT, 2, 1, 1, [](uint32_t, uint32_t i, uint32_t) { return Value(i); });
  SamplerState s;
  s.mag_filter = Filter::kLinear;
  s.min_filter = Filter::kNearest;
  s.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
  SampleCoordinates at;
  at.coord = {0.5, 0.5, 0};
  EXPECT_NEAR(Sample(s, tex.image, at, 0.0).f[0], 0.5, 1e-12);  // lambda <= 0: magnification
  EXPECT_EQ(Sample(s, tex.image, at, 0.1).f[0], 1.0);            // minification: nearest
}

TEST(CoordinateTest, UnnormalizedCoordinatesAndOffsets) {
  TestTexture tex(FormatId::kR32_SFLOAT, 6, 2, 1, [](uint32_t, uint32_t i, uint32_t j) { return Value(i + 10.0 * j); });
  SamplerState s;
  s.unnormalized = true;
  s.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
  SampleCoordinates at;
  at.coord = {2.5, 1.2, 0};
  EXPECT_EQ(Sample(s, tex.image, at, 0).f[0], 12.0);
  at.offset = {2, -1, 0};
  EXPECT_EQ(Sample(s, tex.image, at, 0).f[0], 4.0);
  s.mag_filter = Filter::kLinear;
  at.offset = {0, 0, 0};
  at.coord = {3.0, 0.5, 0};
  EXPECT_NEAR(Sample(s, tex.image, at, 0).f[0], 2.5, 1e-12);
}

TEST(DepthCompareTest, ComparesEachTexelThenFilters) {
  // D16 texels 0.2 0.4 / 0.6 0.8; reference 0.5 with LESS passes where 0.5 < texel.
  const double d[2][2] = {{0.2, 0.4}, {0.6, 0.8}};
  TestTexture tex(FormatId::kD16_UNORM, 2, 2, 1, [&](uint32_t, uint32_t i, uint32_t j) { return Value(d[j][i]); });
  SamplerState s;
  s.compare_enable = true;
  s.compare_op = CompareOp::kLess;
  s.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
  SampleCoordinates at;
  at.coord = {0.25, 0.75, 0};
  EXPECT_EQ(Sample(s, tex.image, at, 0, 0.5).f[0], 1.0);  // texel 0.6
  at.coord = {0.25, 0.25, 0};
  EXPECT_EQ(Sample(s, tex.image, at, 0, 0.5).f[0], 0.0);  // texel 0.2
  s.mag_filter = Filter::kLinear;
  at.coord = {0.5, 0.5, 0};
  EXPECT_NEAR(Sample(s, tex.image, at, 0, 0.5).f[0], 0.5, 1e-12);  // two of four pass
  EXPECT_EQ(Sample(s, tex.image, at, 0, 7.0).f[0], 0.0);  // UNORM depth clamps Dref to 1
  s.compare_op = CompareOp::kGreaterOrEqual;
  EXPECT_NEAR(Sample(s, tex.image, at, 0, 7.0).f[0], 1.0, 1e-12);
  for (CompareOp op : {CompareOp::kNever, CompareOp::kAlways}) {
    s.compare_op = op;
    EXPECT_EQ(Sample(s, tex.image, at, 0, 0.5).f[0], op == CompareOp::kAlways ? 1.0 : 0.0);
  }
}

TEST(GatherTest, ReturnsTheFootprintInSpecOrder) {
  TestTexture tex(FormatId::kR8G8_UINT, 2, 2, 1, [](uint32_t, uint32_t i, uint32_t j) {
    Texel t;
    t.i = {i + 2 * j, 7, 0, 1};
    return t;
  });
  SamplerState s;
  s.address = {AddressMode::kRepeat, AddressMode::kRepeat, AddressMode::kRepeat};
  SampleCoordinates at;
  at.coord = {0.5, 0.5, 0};
  const Texel g = Gather(s, tex.image, at, 0);
  EXPECT_EQ(g.i, (std::array<uint64_t, 4>{2, 3, 1, 0}));  // i0j1, i1j1, i1j0, i0j0
  EXPECT_EQ(Gather(s, tex.image, at, 1).i, (std::array<uint64_t, 4>{7, 7, 7, 7}));
}

TEST(FetchTest, OutOfBoundsReadsZeroAndSwizzlesApply) {
  TestTexture tex(FormatId::kR8G8B8A8_UNORM, 3, 2, 2, [](uint32_t l, uint32_t i, uint32_t) {
    Texel t;
    t.f = {i / 255.0, 1.0, 0.0, l == 0 ? 1.0 : 0.5};
    return t;
  });
  EXPECT_EQ(Fetch(tex.image, {2, 1, 0}, 0, 0).f[0], 2 / 255.0);
  for (auto [ij, layer, level] : {std::tuple{std::array<int64_t, 3>{3, 0, 0}, 0, 0},
                                  std::tuple{std::array<int64_t, 3>{0, -1, 0}, 0, 0},
                                  std::tuple{std::array<int64_t, 3>{0, 0, 0}, 1, 0},
                                  std::tuple{std::array<int64_t, 3>{0, 0, 0}, 0, 2},
                                  std::tuple{std::array<int64_t, 3>{1, 0, 0}, 0, 1}}) {
    EXPECT_EQ(Fetch(tex.image, ij, layer, level).f, (std::array<double, 4>{0, 0, 0, 0}));
  }
  tex.image.swizzle = {Swizzle::kA, Swizzle::kR, Swizzle::kOne, Swizzle::kZero};
  EXPECT_EQ(Fetch(tex.image, {0, 0, 0}, 0, 1).f, (std::array<double, 4>{128 / 255.0, 0, 1, 0}));
}

}  // namespace
}  // namespace vksim::graphics
