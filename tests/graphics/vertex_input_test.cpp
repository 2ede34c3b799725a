// Vertex input tests: attribute extraction for float, normalized, scaled, integer and packed
// formats against the spec's conversion formulas written out here, missing components from
// (0, 0, 0, 1), per-instance elements with divisors, out-of-range elements that read
// (0, 0, 0, 1) without touching memory, and index streams that shade a repeated index once
// and turn the restart value into a restart.
#include "graphics/vertex_input.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "graphics/primitive_assembly.h"

namespace vksim::graphics {
namespace {

float F(uint32_t w) { return std::bit_cast<float>(w); }

TEST(VertexInputTest, FormatsDecodeByTheSpecsConversions) {
  std::vector<std::byte> buffer(64);
  const float xyz[3] = {1.5f, -2.0f, 0.25f};
  std::memcpy(buffer.data(), xyz, 12);
  const uint8_t rgba[4] = {0, 51, 255, 128};
  std::memcpy(buffer.data() + 12, rgba, 4);
  const int16_t scaled[2] = {-300, 7};
  std::memcpy(buffer.data() + 16, scaled, 4);
  const uint8_t ints[2] = {200, 3};
  std::memcpy(buffer.data() + 20, ints, 2);
  // A2B10G10R10_SNORM: R = -512 (bits 0-9), G = 511, B = 0, A = 1 (2-bit signed: 1).
  const uint32_t packed = (0x200u) | (0x1ffu << 10) | (0u << 20) | (1u << 30);
  std::memcpy(buffer.data() + 24, &packed, 4);
  VertexBinding binding{buffer.data(), buffer.size(), 0, false, 1};
  auto fetch = [&](FormatId format, uint32_t offset) {
    return FetchAttribute(VertexAttribute{0, 0, &LookUpFormat(format), offset}, binding, 0);
  };
  const auto f3 = fetch(FormatId::kR32G32B32_SFLOAT, 0);
  EXPECT_EQ(F(f3[0]), 1.5f);
  EXPECT_EQ(F(f3[1]), -2.0f);
  EXPECT_EQ(F(f3[2]), 0.25f);
  EXPECT_EQ(F(f3[3]), 1.0f);  // missing alpha
  const auto unorm = fetch(FormatId::kR8G8B8A8_UNORM, 12);
  EXPECT_EQ(F(unorm[1]), 51.0f / 255.0f);
  EXPECT_EQ(F(unorm[2]), 1.0f);
  EXPECT_FLOAT_EQ(F(unorm[3]), 128.0f / 255.0f);
  const auto sscaled = fetch(FormatId::kR16G16_SSCALED, 16);
  EXPECT_EQ(F(sscaled[0]), -300.0f);
  EXPECT_EQ(F(sscaled[1]), 7.0f);
  EXPECT_EQ(F(sscaled[2]), 0.0f);
  const auto uints = fetch(FormatId::kR8G8_UINT, 20);
  EXPECT_EQ(uints[0], 200u);
  EXPECT_EQ(uints[1], 3u);
  EXPECT_EQ(uints[3], 1u);  // integer formats fill alpha with integer 1
  const auto snorm = fetch(FormatId::kA2B10G10R10_SNORM_PACK32, 24);
  EXPECT_EQ(F(snorm[0]), -1.0f);  // max(-512 / 511, -1)
  EXPECT_EQ(F(snorm[1]), 1.0f);
  EXPECT_EQ(F(snorm[3]), 1.0f);
}

TEST(VertexInputTest, ElementsStridesInstancesAndBounds) {
  std::vector<float> values{10, 11, 12, 13, 14, 15, 16, 17};
  const std::byte* data = reinterpret_cast<const std::byte*>(values.data());
  VertexBinding per_vertex{data, 32, 8, false, 1};
  const VertexAttribute second{0, 0, &LookUpFormat(FormatId::kR32_SFLOAT), 4};
  EXPECT_EQ(F(FetchAttribute(second, per_vertex, AttributeElement(per_vertex, 2, 0, 0))[0]), 15.0f);
  VertexBinding per_instance{data, 32, 4, true, 2};
  EXPECT_EQ(AttributeElement(per_instance, 99, 5, 1), 1u + 5 / 2);
  per_instance.divisor = 0;
  EXPECT_EQ(AttributeElement(per_instance, 99, 5, 3), 3u);
  // Element 3 of stride 8 with offset 4 ends exactly at byte 32: inside. Element 4: outside.
  EXPECT_EQ(F(FetchAttribute(second, per_vertex, 3)[0]), 17.0f);
  const auto outside = FetchAttribute(second, per_vertex, 4);
  EXPECT_EQ(F(outside[0]), 0.0f);
  EXPECT_EQ(F(outside[3]), 1.0f);
  EXPECT_EQ(F(FetchAttribute(second, per_vertex, uint64_t{1} << 40)[0]), 0.0f);  // no overflow
  // A bound range shorter than one attribute.
  EXPECT_EQ(F(FetchAttribute(second, VertexBinding{data, 6, 8, false, 1}, 0)[0]), 0.0f);
  EXPECT_EQ(FetchAttribute(VertexAttribute{0, 0, &LookUpFormat(FormatId::kR32_UINT), 0},
                           VertexBinding{}, 0)[3],
            1u);
}

TEST(VertexInputTest, IndexStreamsShadeRepeatedIndicesOnce) {
  const std::vector<uint32_t> indices{5, 6, 7, 7, 6, 8, 0xffff, 5, 9, 0xffff};
  const VertexStream s = IndexedStream(indices, 100, true, 0xffff);
  EXPECT_EQ(s.vertex_index, (std::vector<uint32_t>{105, 106, 107, 108, 109}));
  EXPECT_EQ(s.slots,
            (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, kRestartMarker, 0, 4, kRestartMarker}));
  EXPECT_EQ(s.repeated, 3u);
  // Restart off: the restart value is an ordinary index.
  const VertexStream plain = IndexedStream(indices, 0, false, 0xffff);
  EXPECT_EQ(plain.vertex_index.size(), 6u);
  EXPECT_EQ(plain.slots[6], 4u);  // 0xffff is the fifth distinct index
  // A negative vertex offset.
  EXPECT_EQ(IndexedStream(std::vector<uint32_t>{3}, -2, false, 0).vertex_index[0], 1u);
  const VertexStream seq = SequentialStream(7, 3);
  EXPECT_EQ(seq.vertex_index, (std::vector<uint32_t>{7, 8, 9}));
  EXPECT_EQ(seq.slots, (std::vector<uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace vksim::graphics
