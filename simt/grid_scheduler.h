// Spreads the workgroups of a dispatch over host worker threads with TBB. One workgroup runs
// start to finish on one thread (its warps are stepped there), so workgroup memory and barriers
// need no cross-thread synchronization. Each worker thread gets its own scratch object, created
// once per dispatch and reused for every workgroup it runs (no per-workgroup allocation).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "simt/dim3.h"

namespace vksim::simt {

// Calls run(workgroup_id, worker_index) for every workgroup in [base, base + count), on up to
// `threads` threads. `run` returns false to stop the dispatch early (a fault); workgroups not
// yet started are then skipped. worker_index is dense in [0, threads).
// Returns false when stopped early.
bool RunWorkgroups(const Dim3& base, const Dim3& count, uint32_t threads,
                   const std::function<bool(const Dim3& id, uint32_t worker)>& run);

// Runs `work` inside the process's TBB arena of `threads` threads (0: TBB's default arena), so
// that parallel loops in it use at most that many threads. One arena per thread count is kept
// for the life of the process: creating one per call costs more than a small dispatch or draw.
void RunInArena(uint32_t threads, const std::function<void()>& work);

}  // namespace vksim::simt
