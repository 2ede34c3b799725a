// The simulated machine's shape and the host resources it may use. Defaults come from the
// environment once per process:
//   VKSIM_WARP_SIZE           lanes per warp (= subgroup size): 4..64, a power of two; default 32
//   VKSIM_THREADS             host worker threads for workgroups; default: all cores
//   VKSIM_INSTRUCTION_BUDGET  watchdog: warp instructions one dispatch may execute before the
//                             device is lost; default 2^32 (minutes of work: it stops grids too
//                             large to finish, each of whose workgroups is short)
//   VKSIM_WORKGROUP_BUDGET    watchdog: warp instructions one workgroup may execute per warp it
//                             has (pooled over its warps, which wait for each other at barriers);
//                             default 2^23: under a second of a one-warp spin loop, ~10 s of a
//                             1024-invocation one on a 2-core machine; 26x the longest
//                             legitimate workgroup in the tests, samples and benchmarks (README)
//   VKSIM_ROBUST_ACCESS       "contain" (default): out-of-bounds loads read zero, stores are
//                             dropped; "fault": the first one loses the device with a report
//   VKSIM_PRECISION           "precise" (default): basic operations correctly rounded, no fused
//                             multiply-adds the shader did not write, functions within 1 ULP;
//                             "fast": the optimizer may fuse multiply-adds and fp32 functions are
//                             evaluated in single precision (within the Vulkan spec's bounds)
#pragma once

#include <cstdint>

namespace vksim::simt {

enum class Precision : uint8_t { kPrecise, kFast };

struct MachineConfig {
  uint32_t warp_width = 32;
  uint32_t worker_threads = 0;  // 0: all hardware threads
  uint64_t instruction_budget = uint64_t{1} << 32;         // warp instructions per dispatch
  uint64_t workgroup_budget_per_warp = uint64_t{1} << 23;  // per workgroup: this x its warps
  Precision precision = Precision::kPrecise;
  bool fault_on_out_of_bounds = false;
};

// The process-wide configuration read from the environment (invalid values are reported on
// stderr once and replaced by the defaults).
const MachineConfig& DefaultMachineConfig();

bool IsValidWarpWidth(uint32_t width);

}  // namespace vksim::simt
