// The stage runner for compute: run a Program's entry point over a grid of workgroups with
// these resources. The Vulkan layer (and tools) call this; it never sees Vulkan objects.
#pragma once

#include <cstdint>

#include "simt/dim3.h"
#include "simt/fault.h"
#include "simt/machine_config.h"
#include "simt/observer.h"
#include "spirv_exec/resources.h"
#include "spirv_exec/program.h"

namespace vksim::spirv_exec {

struct DispatchRequest {
  const Program* program = nullptr;
  spirv_exec::BoundResources resources;
  simt::Dim3 base_group{0, 0, 0};  // vkCmdDispatchBase
  simt::Dim3 group_count{1, 1, 1};
  simt::Observer* observer = nullptr;            // null: unobserved, no cost
  const simt::MachineConfig* machine = nullptr;  // null: DefaultMachineConfig()
  uint64_t launch_id = 0;        // what the observer hears of the dispatch (simt::LaunchInfo)
  const char* label = nullptr;   // null: "dispatch"
};

struct DispatchStats {
  uint64_t invocations = 0;
  uint64_t warp_instructions = 0;  // instructions issued, counted once per warp
  uint64_t lane_instructions = 0;  // the same, counted once per active lane
  // The most warp instructions one workgroup executed (what VKSIM_WORKGROUP_BUDGET bounds,
  // as workgroup_budget_per_warp x warps_per_workgroup), and that workgroup's warp count.
  uint64_t peak_workgroup_warp_instructions = 0;
  uint32_t warps_per_workgroup = 0;
};

struct DispatchResult {
  simt::Fault fault;  // kind == kNone on success
  DispatchStats stats;
};

DispatchResult RunCompute(const DispatchRequest& request);

}  // namespace vksim::spirv_exec
