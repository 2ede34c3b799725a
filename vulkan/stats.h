// Process-wide execution statistics for benchmarks: when VKSIM_STATS_FILE names a file, the
// totals of spirv_exec::DispatchStats over every dispatch of the process are appended to it as
// lines "warp_instructions N" and "lane_operations N" (the format bench/side_by_side reads;
// it keeps the last value of each key), at every vkDestroyDevice and vkDestroyInstance that
// follows new work. Totals are cumulative, so the last pair written is the process total.
// Two more lines give the watchdog's margins (README, environment variables):
// "peak_dispatch_warp_instructions N", the largest dispatch so far (VKSIM_INSTRUCTION_BUDGET
// bounds it), and "peak_workgroup_warp_instructions_per_warp N", the most one workgroup ran
// divided by its warps (VKSIM_WORKGROUP_BUDGET bounds it).
#pragma once

#include "spirv_exec/compute_runner.h"

namespace vksim::icd {

// Adds one dispatch's counts (any thread; relaxed atomics, no lock).
void AddDispatchStats(const spirv_exec::DispatchStats& stats);
// Appends the totals to $VKSIM_STATS_FILE, if set and anything changed since the last write.
void WriteStatsFile();

}  // namespace vksim::icd
