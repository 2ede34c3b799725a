// Process-wide execution statistics for benchmarks: when VKSIM_STATS_FILE names a file, the
// totals of spirv_exec::DispatchStats over every dispatch of the process are appended to it as
// two lines, "warp_instructions N" and "lane_operations N" (the format bench/side_by_side reads;
// it keeps the last value of each key), at every vkDestroyDevice and vkDestroyInstance that
// follows new work. Totals are cumulative, so the last pair written is the process total.
#pragma once

#include "spirv_exec/compute_runner.h"

namespace vksim::icd {

// Adds one dispatch's counts (any thread; relaxed atomics, no lock).
void AddDispatchStats(const spirv_exec::DispatchStats& stats);
// Appends the totals to $VKSIM_STATS_FILE, if set and anything changed since the last write.
void WriteStatsFile();

}  // namespace vksim::icd
