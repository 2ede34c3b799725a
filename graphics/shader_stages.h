// The programmable stages of a draw on the stage-runner seam (spirv_exec/stage_runner.h):
// vertex shading in warps of vertices, and a FragmentStage (draw.h) that runs a fragment entry
// point on the draw's batches of 2x2 quads.
//
// Vertex outputs reach the rasterizer as ClipVertex (Position, ClipDistance, CullDistance) and
// as 32-bit words: component c of Location L is word 4 * L + c of the vertex. A fragment input
// at Location L, component c reads those words, interpolated by its decoration (Flat,
// NoPerspective, or perspective-correct). Fragment output Location k is color attachment k.
// PointSize (vertex output) and PointCoord (fragment input) serve point primitives (points.h).
// Helper lanes of a quad run with may-store clear, so they never write memory; lanes the shader
// kills or demotes come back cleared in `kept` and reach no attachment.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "graphics/clipping.h"
#include "graphics/draw.h"
#include "spirv_exec/stage_runner.h"

namespace vksim::graphics {

struct ShadedVertices {
  std::vector<ClipVertex> clip;
  uint32_t words_per_vertex = 0;
  std::vector<uint32_t> words;  // vertex v's words at v * words_per_vertex
};

// Fills the bytes of Location input `slot` of vertex `vertex` (vertex fetch).
using VertexFetch =
    std::function<void(uint32_t vertex, const spirv_exec::InterfaceSlot& slot, std::byte* out)>;

struct VertexStageLaunch {
  const spirv_exec::Program* program = nullptr;
  spirv_exec::BoundResources resources;
  const simt::MachineConfig* machine = nullptr;
  std::span<const uint32_t> vertex_index;  // VertexIndex of each vertex to shade
  uint32_t instance_index = 0;
  VertexFetch fetch;
  simt::Observer* observer = nullptr;  // the trace tool's (vulkan/capture.h); null: unobserved
};

// The words per vertex a vertex program's Location outputs need (4 per location up to the
// highest one used).
uint32_t VertexOutputWords(const spirv_exec::Program& program);

// Shades every vertex of `launch` into `out` (one entry per vertex_index element).
spirv_exec::DispatchResult RunVertexStage(const VertexStageLaunch& launch, ShadedVertices& out);

// The varyings a fragment program reads, in the order SeamFragmentStage expects them.
std::vector<VaryingSource> FragmentVaryings(const spirv_exec::Program& program);

class SeamFragmentStage : public FragmentStage {
 public:
  // `observer` (the trace tool's, or null) hears every fragment batch's launch; tiles shade on
  // several threads at once, so it must take calls from several threads.
  SeamFragmentStage(const spirv_exec::Program& program, spirv_exec::BoundResources resources,
                    const simt::MachineConfig* machine, simt::Observer* observer = nullptr);
  bool Shade(FragmentBatch& batch) override;
  bool WritesDepth() const override { return frag_depth_ != nullptr; }
  // The first fault of any batch (empty when none).
  std::string FaultReport() const;

 private:
  const spirv_exec::Program& program_;
  const spirv_exec::ProgramInfo& info_;
  spirv_exec::BoundResources resources_;
  const simt::MachineConfig* machine_;
  simt::Observer* observer_;
  const spirv_exec::InterfaceSlot* frag_depth_ = nullptr;
  mutable std::mutex fault_mutex_;
  std::string fault_;
};

}  // namespace vksim::graphics
