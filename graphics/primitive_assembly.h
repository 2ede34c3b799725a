// Primitive assembly: the vertex stream of a draw, in draw order, cut into points, lines and
// triangles by the topology (Vulkan spec, "Primitive Topologies"), with primitive restart and
// the provoking vertex of each primitive (first vertex, or last with VK_EXT_provoking_vertex).
//
// Vertex order within a primitive follows the spec exactly, because it fixes both the winding
// (face determination) and which vertex is provoking:
//   triangle strip, first-vertex mode: triangle i = {i, i + 1 + i%2, i + 2 - i%2}, provoking i
//   triangle strip, last-vertex mode:  triangle i = {i + i%2, i + 1 - i%2, i + 2}, provoking i + 2
//   triangle fan: triangle i = {i + 1, i + 2, 0}, provoking i + 1 (first) or i + 2 (last)
// so the provoking vertex is position 0 of a primitive in first-vertex mode and its last
// position in last-vertex mode, except for fans in last-vertex mode (position 1, vertex i + 2).
// Adjacency and patch topologies are not assembled here (the ICD refuses them by name).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace vksim::graphics {

enum class Topology : uint8_t {
  kPointList,
  kLineList,
  kLineStrip,
  kTriangleList,
  kTriangleStrip,
  kTriangleFan,
};

enum class ProvokingVertexMode : uint8_t { kFirst, kLast };

// A vertex-stream element that restarts assembly (the caller maps the index type's restart
// value to it when primitive restart is enabled; shaded-vertex slots never take this value).
inline constexpr uint32_t kRestartMarker = 0xFFFFFFFFu;

struct Primitive {
  std::array<uint32_t, 3> vertex{};  // the stream's elements (shaded-vertex slots), spec order
  uint8_t vertex_count = 0;          // 1 (point), 2 (line) or 3 (triangle)
  uint8_t provoking = 0;             // position in `vertex` of the provoking vertex
  uint32_t primitive_id = 0;         // index of the primitive within the draw (PrimitiveId)
};

uint32_t VerticesPerPrimitive(Topology topology);
bool IsTriangleTopology(Topology topology);

// Appends the primitives of `stream` to `out`. A kRestartMarker element ends the current strip
// or fan (and drops an incomplete list primitive); assembly starts afresh after it. Incomplete
// primitives at the end of the stream are dropped. Primitive ids count assembled primitives
// from `first_primitive_id` on.
void AssemblePrimitives(Topology topology, ProvokingVertexMode mode,
                        std::span<const uint32_t> stream, std::vector<Primitive>& out,
                        uint32_t first_primitive_id = 0);

}  // namespace vksim::graphics
