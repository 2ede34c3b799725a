// The texture unit's graphics implementation (graphics/texture_unit.h): results as the 32-bit
// words a shader reads per format class, stores converted by the format, robust access (reads
// outside give zero, writes outside are dropped and touch no byte outside the image, guarded
// here by canary bytes), atomic texel addresses, size and level queries, texel buffers.
#include "graphics/texture_unit.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <vector>

namespace vksim::graphics {
namespace {

constexpr std::byte kCanary{0xa5};

// A 2-D image of `layers` layers and one level, with canary bytes before and after it.
struct GuardedImage {
  std::vector<std::byte> bytes;
  SampledImage image;
  static constexpr size_t kGuard = 64;
  GuardedImage(FormatId format, uint32_t w, uint32_t h, uint32_t layers) {
    const FormatInfo& info = LookUpFormat(format);
    const size_t layer_bytes = size_t{w} * h * info.texel_bytes;
    bytes.assign(layer_bytes * layers + 2 * kGuard, kCanary);
    std::memset(bytes.data() + kGuard, 0, layer_bytes * layers);
    image.format = &info;
    image.layer_count = layers;
    image.layer_pitch = layer_bytes;
    image.levels[0] = {&info, bytes.data() + kGuard, w, h, 1, size_t{w} * info.texel_bytes, layer_bytes};
  }
  bool CanariesIntact() const {
    for (size_t i = 0; i < kGuard; ++i) {
      if (bytes[i] != kCanary || bytes[bytes.size() - 1 - i] != kCanary) return false;
    }
    return true;
  }
};

simt::TexelWords Floats(float r, float g, float b, float a) {
  return {{std::bit_cast<uint32_t>(r), std::bit_cast<uint32_t>(g), std::bit_cast<uint32_t>(b),
           std::bit_cast<uint32_t>(a)}};
}

float F(uint32_t w) { return std::bit_cast<float>(w); }

TEST(TextureUnitTest, StoresAreConvertedByTheFormatAndLoadAsFloats) {
  GuardedImage g(FormatId::kR8G8B8A8_UNORM, 4, 3, 1);
  const TextureImage tex(g.image);
  tex.Store({1, 2, 0}, 0, Floats(0.5f, 2.0f, -1.0f, 1.0f));  // clamped to [0, 1], rounded
  const simt::TexelWords got = tex.Load({1, 2, 0}, 0, 0);
  EXPECT_FLOAT_EQ(F(got.words[0]), 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(F(got.words[1]), 1.0f);
  EXPECT_FLOAT_EQ(F(got.words[2]), 0.0f);
  EXPECT_FLOAT_EQ(F(got.words[3]), 1.0f);
  EXPECT_EQ(std::to_integer<int>(g.bytes[GuardedImage::kGuard + (2 * 4 + 1) * 4]), 128);
}

TEST(TextureUnitTest, IntegerFormatsLoadIntegersAndSaturateStores) {
  GuardedImage g(FormatId::kR16G16_SINT, 2, 2, 1);
  const TextureImage tex(g.image);
  tex.Store({0, 1, 0}, 0, {{static_cast<uint32_t>(-5), 40000u, 0, 0}});
  const simt::TexelWords got = tex.Load({0, 1, 0}, 0, 0);
  EXPECT_EQ(static_cast<int32_t>(got.words[0]), -5);
  EXPECT_EQ(static_cast<int32_t>(got.words[1]), 32767);  // saturated
  EXPECT_EQ(got.words[2], 0u);
  EXPECT_EQ(got.words[3], 1u);  // missing alpha of an integer format reads 1
}

TEST(TextureUnitTest, OutOfBoundsReadsZeroAndWritesTouchNothing) {
  GuardedImage g(FormatId::kR32G32B32A32_SFLOAT, 3, 2, 2);
  const TextureImage tex(g.image);
  for (int32_t layer : {0, 1}) tex.Store({2, 1, 0}, layer, Floats(1, 2, 3, 4));
  const std::array<std::array<int32_t, 3>, 6> outside{
      {{-1, 0, 0}, {3, 0, 0}, {0, -1, 0}, {0, 2, 0}, {1 << 30, 0, 0}, {0, -(1 << 30), 0}}};
  for (const auto& texel : outside) {
    tex.Store(texel, 0, Floats(9, 9, 9, 9));
    EXPECT_EQ(tex.Load(texel, 0, 0).words, (std::array<uint32_t, 4>{})) << texel[0] << "," << texel[1];
    EXPECT_EQ(tex.AtomicTexel(texel, 0), nullptr);
  }
  for (int32_t layer : {-1, 2, 1000}) {
    tex.Store({0, 0, 0}, layer, Floats(9, 9, 9, 9));
    EXPECT_EQ(tex.Load({0, 0, 0}, layer, 0).words, (std::array<uint32_t, 4>{}));
  }
  EXPECT_EQ(tex.Load({0, 0, 0}, 0, 1).words, (std::array<uint32_t, 4>{}));   // no level 1
  EXPECT_EQ(tex.Load({0, 0, 0}, 0, -1).words, (std::array<uint32_t, 4>{}));
  EXPECT_TRUE(g.CanariesIntact());
  EXPECT_FLOAT_EQ(F(tex.Load({2, 1, 0}, 1, 0).words[3]), 4.0f);
  // Nothing else was written: every texel but (2, 1) of each layer is still zero.
  for (int32_t layer : {0, 1}) {
    for (int32_t j = 0; j < 2; ++j) {
      for (int32_t i = 0; i < 3; ++i) {
        if (i == 2 && j == 1) continue;
        EXPECT_EQ(tex.Load({i, j, 0}, layer, 0).words, (std::array<uint32_t, 4>{})) << i << "," << j;
      }
    }
  }
}

TEST(TextureUnitTest, AtomicTexelsAreR32Only) {
  GuardedImage r32(FormatId::kR32_UINT, 4, 4, 1);
  const TextureImage tex(r32.image);
  EXPECT_EQ(tex.AtomicTexel({3, 2, 0}, 0), r32.bytes.data() + GuardedImage::kGuard + (2 * 4 + 3) * 4);
  GuardedImage rgba(FormatId::kR8G8B8A8_UINT, 4, 4, 1);
  EXPECT_EQ(TextureImage(rgba.image).AtomicTexel({0, 0, 0}, 0), nullptr);
}

TEST(TextureUnitTest, SampleGatherAndQueries) {
  GuardedImage g(FormatId::kR32_SFLOAT, 2, 2, 1);
  const TextureImage tex(g.image);
  tex.Store({0, 0, 0}, 0, Floats(1, 0, 0, 0));
  tex.Store({1, 0, 0}, 0, Floats(3, 0, 0, 0));
  tex.Store({0, 1, 0}, 0, Floats(5, 0, 0, 0));
  tex.Store({1, 1, 0}, 0, Floats(7, 0, 0, 0));
  SamplerState state;
  state.mag_filter = state.min_filter = Filter::kLinear;
  state.address = {AddressMode::kClampToEdge, AddressMode::kClampToEdge, AddressMode::kClampToEdge};
  const TextureSampler sampler(state);
  simt::SampleRequest at;
  at.coord = {0.5f, 0.5f, 0};
  at.lod_source = simt::LodSource::kExplicit;
  EXPECT_FLOAT_EQ(F(tex.Sample(sampler, at).words[0]), 4.0f);  // the mean of the four
  at.coord = {0.25f, 0.25f, 0};
  EXPECT_FLOAT_EQ(F(tex.Sample(sampler, at).words[0]), 1.0f);  // texel center
  at.offset = {1, 0, 0};
  EXPECT_FLOAT_EQ(F(tex.Sample(sampler, at).words[0]), 3.0f);
  at.offset = {};
  at.coord = {0.5f, 0.5f, 0};
  const simt::TexelWords gathered = tex.Gather(sampler, at, 0);  // i0j1, i1j1, i1j0, i0j0
  EXPECT_FLOAT_EQ(F(gathered.words[0]), 5.0f);
  EXPECT_FLOAT_EQ(F(gathered.words[1]), 7.0f);
  EXPECT_FLOAT_EQ(F(gathered.words[2]), 3.0f);
  EXPECT_FLOAT_EQ(F(gathered.words[3]), 1.0f);
  EXPECT_EQ(tex.Size(0).width, 2u);
  EXPECT_EQ(tex.Size(0).height, 2u);
  EXPECT_EQ(tex.Size(1).width, 0u);
  EXPECT_EQ(tex.Levels(), 1u);
  EXPECT_EQ(tex.Samples(), 1u);
  at.lod = 3.0f;
  EXPECT_EQ(tex.QueryLod(sampler, at), (std::array<float, 2>{0.0f, 3.0f}));
}

TEST(TextureUnitTest, TexelBuffersAreOneDimensional) {
  std::vector<std::byte> bytes(4 * 5);
  const TextureImage buffer = TextureImage::TexelBuffer(LookUpFormat(FormatId::kR32_UINT), bytes.data(), 5);
  buffer.Store({4, 0, 0}, 0, {{42, 0, 0, 0}});
  EXPECT_EQ(buffer.Load({4, 0, 0}, 0, 0).words[0], 42u);
  EXPECT_EQ(buffer.Load({5, 0, 0}, 0, 0).words[0], 0u);
  EXPECT_EQ(buffer.Load({4, 7, 0}, 0, 0).words[0], 42u);  // a 1-D image ignores t
  EXPECT_EQ(buffer.Size(0).width, 5u);
  EXPECT_EQ(buffer.Size(0).height, 1u);
  uint32_t last = 0;
  std::memcpy(&last, bytes.data() + 16, 4);
  EXPECT_EQ(last, 42u);
}

}  // namespace
}  // namespace vksim::graphics
