#include "simt/grid_scheduler.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>

namespace vksim::simt {
namespace {

// One arena per thread count, kept for the life of the process: creating an arena per
// dispatch costs more than a small dispatch itself.
tbb::task_arena& ArenaFor(uint32_t threads) {
  static std::mutex mutex;
  static std::map<uint32_t, std::unique_ptr<tbb::task_arena>> arenas;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(static_cast<int>(threads));
  return *arena;
}

}  // namespace

void RunInArena(uint32_t threads, const std::function<void()>& work) {
  if (threads == 0) {
    work();
    return;
  }
  ArenaFor(threads).execute(work);
}

bool RunWorkgroups(const Dim3& base, const Dim3& count, uint32_t threads,
                   const std::function<bool(const Dim3& id, uint32_t worker)>& run) {
  const uint64_t total = count.Volume();
  if (total == 0) return true;
  const uint64_t per_slice = uint64_t{count.x} * count.y;
  std::atomic<bool> stopped{false};

  auto run_range = [&](uint64_t begin, uint64_t end, uint32_t worker) {
    for (uint64_t i = begin; i < end; ++i) {
      if (stopped.load(std::memory_order_relaxed)) return;
      const Dim3 id{base.x + static_cast<uint32_t>(i % count.x),
                    base.y + static_cast<uint32_t>((i % per_slice) / count.x),
                    base.z + static_cast<uint32_t>(i / per_slice)};
      if (!run(id, worker)) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
    }
  };

  if (threads <= 1 || total == 1) {
    run_range(0, total, 0);
    return !stopped.load();
  }
  RunInArena(threads, [&] {
    // Chunks of several workgroups keep scheduling overhead small for tiny workgroups.
    const uint64_t grain = std::max<uint64_t>(1, total / (uint64_t{threads} * 64));
    tbb::parallel_for(tbb::blocked_range<uint64_t>(0, total, grain),
                      [&](const tbb::blocked_range<uint64_t>& r) {
                        const int slot = tbb::this_task_arena::current_thread_index();
                        run_range(r.begin(), r.end(), static_cast<uint32_t>(slot < 0 ? 0 : slot));
                      });
  });
  return !stopped.load();
}

}  // namespace vksim::simt
