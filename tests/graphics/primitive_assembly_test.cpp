// Primitive assembly tests: every topology in both provoking-vertex modes against the spec's
// vertex lists written out by hand, primitive restart, incomplete primitives, primitive ids.
#include "graphics/primitive_assembly.h"

#include <gtest/gtest.h>

namespace vksim::graphics {
namespace {

struct Expected {
  std::array<uint32_t, 3> vertex;
  uint32_t provoking_vertex;  // the stream element (not position) that must be provoking
};

void Check(Topology topology, ProvokingVertexMode mode, const std::vector<uint32_t>& stream,
           const std::vector<Expected>& expected) {
  std::vector<Primitive> out;
  AssemblePrimitives(topology, mode, stream, out);
  ASSERT_EQ(out.size(), expected.size());
  for (size_t i = 0; i < out.size(); ++i) {
    for (uint32_t k = 0; k < out[i].vertex_count; ++k)
      EXPECT_EQ(out[i].vertex[k], expected[i].vertex[k]) << i;
    EXPECT_EQ(out[i].vertex[out[i].provoking], expected[i].provoking_vertex) << i;
    EXPECT_EQ(out[i].primitive_id, i);
    EXPECT_EQ(out[i].vertex_count, VerticesPerPrimitive(topology));
  }
}

const auto kFirst = ProvokingVertexMode::kFirst;
const auto kLast = ProvokingVertexMode::kLast;

TEST(PrimitiveAssemblyTest, Lists) {
  Check(Topology::kPointList, kFirst, {4, 5, 6}, {{{4}, 4}, {{5}, 5}, {{6}, 6}});
  Check(Topology::kLineList, kFirst, {0, 1, 2, 3, 4}, {{{0, 1}, 0}, {{2, 3}, 2}});
  Check(Topology::kLineList, kLast, {0, 1, 2, 3}, {{{0, 1}, 1}, {{2, 3}, 3}});
  Check(Topology::kTriangleList, kFirst, {0, 1, 2, 3, 4, 5, 6, 7},
        {{{0, 1, 2}, 0}, {{3, 4, 5}, 3}});
  Check(Topology::kTriangleList, kLast, {0, 1, 2, 3, 4, 5}, {{{0, 1, 2}, 2}, {{3, 4, 5}, 5}});
}

TEST(PrimitiveAssemblyTest, Strips) {
  Check(Topology::kLineStrip, kFirst, {0, 1, 2}, {{{0, 1}, 0}, {{1, 2}, 1}});
  Check(Topology::kLineStrip, kLast, {0, 1, 2}, {{{0, 1}, 1}, {{1, 2}, 2}});
  // Spec: {i, i + (1 + i % 2), i + (2 - i % 2)}, provoking i.
  Check(Topology::kTriangleStrip, kFirst, {0, 1, 2, 3, 4},
        {{{0, 1, 2}, 0}, {{1, 3, 2}, 1}, {{2, 3, 4}, 2}});
  // VK_EXT_provoking_vertex: {i + i % 2, i + 1 - i % 2, i + 2}, provoking i + 2.
  Check(Topology::kTriangleStrip, kLast, {0, 1, 2, 3, 4},
        {{{0, 1, 2}, 2}, {{2, 1, 3}, 3}, {{2, 3, 4}, 4}});
}

TEST(PrimitiveAssemblyTest, Fans) {
  // Spec: {i + 1, i + 2, 0}, provoking i + 1 (first) or i + 2 (last).
  Check(Topology::kTriangleFan, kFirst, {0, 1, 2, 3}, {{{1, 2, 0}, 1}, {{2, 3, 0}, 2}});
  Check(Topology::kTriangleFan, kLast, {0, 1, 2, 3}, {{{1, 2, 0}, 2}, {{2, 3, 0}, 3}});
}

TEST(PrimitiveAssemblyTest, RestartStartsAfreshAndDropsIncompletePrimitives) {
  const uint32_t R = kRestartMarker;
  Check(Topology::kTriangleStrip, kFirst, {0, 1, 2, 3, R, 4, 5, 6},
        {{{0, 1, 2}, 0}, {{1, 3, 2}, 1}, {{4, 5, 6}, 4}});
  Check(Topology::kTriangleFan, kFirst, {0, 1, 2, R, 3, 4, 5, 6},
        {{{1, 2, 0}, 1}, {{4, 5, 3}, 4}, {{5, 6, 3}, 5}});
  // Lists: the partial triangle before a restart is dropped (primitiveTopologyListRestart).
  Check(Topology::kTriangleList, kFirst, {0, 1, R, 2, 3, 4}, {{{2, 3, 4}, 2}});
  Check(Topology::kTriangleStrip, kFirst, {R, R, 0, 1, R}, {});
  Check(Topology::kLineStrip, kFirst, {0, 1, R, 2, 3}, {{{0, 1}, 0}, {{2, 3}, 2}});
  Check(Topology::kTriangleList, kFirst, {}, {});
}

TEST(PrimitiveAssemblyTest, PrimitiveIdsContinueFromTheFirst) {
  std::vector<Primitive> out;
  AssemblePrimitives(Topology::kTriangleList, kFirst, std::vector<uint32_t>{0, 1, 2, 3, 4, 5}, out,
                     10);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].primitive_id, 10u);
  EXPECT_EQ(out[1].primitive_id, 11u);
}

}  // namespace
}  // namespace vksim::graphics
