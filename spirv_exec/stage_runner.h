// The stage-runner seam: run a Program's entry point over a set of invocations. Compute runs
// a grid of workgroups; vertex and fragment stages run warps the caller describes, lane by
// lane (simt/workgroup_runner.h, WarpInvocations): the launched lanes, the lanes that may
// store (fragment helper lanes may not), per-lane input values for ProgramInfo::inputs placed
// in invocation memory, and per-lane outputs for ProgramInfo::outputs read back after the run,
// with the lanes whose outputs count (not demoted, not killed). Graphics builds its stages on
// this call: vertex warps of up to 32 vertices, fragment warps of 2x2 quads (lanes 4q..4q+3 =
// pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1)), so derivatives are differences in a quad.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "simt/workgroup_runner.h"
#include "spirv_exec/compute_runner.h"
#include "spirv_exec/program.h"
#include "spirv_exec/resources.h"

namespace vksim::spirv_exec {

using StageWarp = simt::WarpInvocations;

struct StageLaunch {
  const Program* program = nullptr;
  BoundResources resources;
  // Compute: the grid of workgroups.
  simt::Dim3 base_group{0, 0, 0};
  simt::Dim3 group_count{1, 1, 1};
  // Vertex and fragment: the warps, with values laid out by InterfaceLayout.
  std::span<StageWarp> warps;
  simt::Observer* observer = nullptr;
  const simt::MachineConfig* machine = nullptr;
  uint64_t launch_id = 0;  // what the observer hears of the launch (simt::LaunchInfo)
  const char* label = nullptr;  // null: "dispatch" for compute, "warps" for the other stages
};

DispatchResult RunStage(const StageLaunch& launch);

// RunStage's vertex and fragment half for a caller that runs warp after warp of one launch on
// one thread (graphics: the fragment batches of a tile). The resources are bound and the warp
// state set up once (simt::WarpSession); each Run is a launch of its own (budget, counters,
// observer events) that runs `warps` in order on the calling thread. `launch.warps` is not used.
class StageSession {
 public:
  explicit StageSession(const StageLaunch& launch);
  ~StageSession();
  StageSession(const StageSession&) = delete;
  StageSession& operator=(const StageSession&) = delete;
  DispatchResult Run(std::span<StageWarp> warps);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Where a warp's values of `slots` lie (slot-major: slot s of lane l at
// InterfaceOffset(slots, s, width) + l * slots[s].bytes); InterfaceOffset(slots, slots.size(),
// width) is the bytes a warp needs for all of them.
uint64_t InterfaceOffset(std::span<const InterfaceSlot> slots, size_t slot, uint32_t width);

}  // namespace vksim::spirv_exec
