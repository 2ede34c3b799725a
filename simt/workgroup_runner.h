// Runs a kernel over a grid of workgroups on the machine: each workgroup's warps are launched
// from the workgroup size, stepped until every warp is done (barriers, barrier-deadlock
// reports, the workgroup-wide watchdog), and the first fault wins. The executor resolves the
// roots bound by the launch (buffers, parameters) into views; the machine places workgroup and
// per-invocation memory itself.
#pragma once

#include <cstdint>
#include <vector>

#include "simt/dim3.h"
#include "simt/fault.h"
#include "simt/kernel.h"
#include "simt/machine_config.h"
#include "simt/observer.h"
#include "simt/resources.h"
#include "simt/warp.h"

namespace vksim::simt {

struct GridLaunch {
  const Kernel* kernel = nullptr;
  // One view per kernel root (kernel->roots): what the launch binds to descriptor and
  // push-constant roots; entries of other roots are ignored (the machine places them).
  std::vector<RootView> bound_roots;
  const DeviceAddressMap* addresses = nullptr;  // null: no buffer device addresses
  Dim3 base_group{0, 0, 0};
  Dim3 group_count{1, 1, 1};
  Observer* observer = nullptr;            // null: unobserved, no cost
  const MachineConfig* machine = nullptr;  // null: DefaultMachineConfig()
};

struct GridResult {
  Fault fault;  // kind == kNone on success
  uint64_t warp_instructions = 0;  // instructions issued, counted once per warp
  uint64_t lane_instructions = 0;  // the same, counted once per active lane
  uint64_t peak_workgroup_warp_instructions = 0;  // the most one workgroup ran (the watchdog's)
};

GridResult RunGrid(const GridLaunch& launch);

}  // namespace vksim::simt
