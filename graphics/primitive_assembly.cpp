// Primitive assembly (see primitive_assembly.h): one pass over each restart-free run of the
// vertex stream, with the spec's per-topology vertex order.
#include "graphics/primitive_assembly.h"

namespace vksim::graphics {

uint32_t VerticesPerPrimitive(Topology topology) {
  switch (topology) {
    case Topology::kPointList:
      return 1;
    case Topology::kLineList:
    case Topology::kLineStrip:
      return 2;
    case Topology::kTriangleList:
    case Topology::kTriangleStrip:
    case Topology::kTriangleFan:
      return 3;
  }
  return 3;
}

bool IsTriangleTopology(Topology topology) { return VerticesPerPrimitive(topology) == 3; }

namespace {

// Assembles one run of the stream that holds no restart marker.
void AssembleRun(Topology topology, ProvokingVertexMode mode, std::span<const uint32_t> run,
                 std::vector<Primitive>& out, uint32_t& next_id) {
  const bool last = mode == ProvokingVertexMode::kLast;
  auto emit = [&](std::array<uint32_t, 3> v, uint8_t count) {
    Primitive p;
    p.vertex = v;
    p.vertex_count = count;
    p.provoking = last ? static_cast<uint8_t>(count - 1) : 0;
    p.primitive_id = next_id++;
    out.push_back(p);
  };
  const size_t n = run.size();
  switch (topology) {
    case Topology::kPointList:
      for (size_t i = 0; i < n; ++i) emit({run[i], 0, 0}, 1);
      return;
    case Topology::kLineList:
      for (size_t i = 0; i + 1 < n; i += 2) emit({run[i], run[i + 1], 0}, 2);
      return;
    case Topology::kLineStrip:
      for (size_t i = 0; i + 1 < n; ++i) emit({run[i], run[i + 1], 0}, 2);
      return;
    case Topology::kTriangleList:
      for (size_t i = 0; i + 2 < n; i += 3) emit({run[i], run[i + 1], run[i + 2]}, 3);
      return;
    case Topology::kTriangleStrip:
      for (size_t i = 0; i + 2 < n; ++i) {
        const size_t odd = i % 2;
        if (last) {
          emit({run[i + odd], run[i + 1 - odd], run[i + 2]}, 3);
        } else {
          emit({run[i], run[i + 1 + odd], run[i + 2 - odd]}, 3);
        }
      }
      return;
    case Topology::kTriangleFan:
      // Last-vertex mode keeps the order {i + 1, i + 2, 0} and names position 1 provoking.
      for (size_t i = 0; i + 2 < n; ++i) {
        emit({run[i + 1], run[i + 2], run[0]}, 3);
        if (last) out.back().provoking = 1;
      }
      return;
  }
}

}  // namespace

void AssemblePrimitives(Topology topology, ProvokingVertexMode mode,
                        std::span<const uint32_t> stream, std::vector<Primitive>& out,
                        uint32_t first_primitive_id) {
  uint32_t next_id = first_primitive_id;
  size_t run_start = 0;
  for (size_t i = 0; i <= stream.size(); ++i) {
    if (i == stream.size() || stream[i] == kRestartMarker) {
      AssembleRun(topology, mode, stream.subspan(run_start, i - run_start), out, next_id);
      run_start = i + 1;
    }
  }
}

}  // namespace vksim::graphics
