// VKSIM_STATS_FILE (see stats.h). The file is opened, appended to and closed at each write, so
// that nothing is lost when the process ends without destructors (the benchmark's children may
// exit right after vkDestroyInstance), and several devices of one process append in turn.
#include "vulkan/stats.h"

#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace vksim::icd {

namespace {

std::atomic<uint64_t> g_warp_instructions{0};
std::atomic<uint64_t> g_lane_instructions{0};
std::atomic<uint64_t> g_dispatches{0};
std::atomic<uint64_t> g_peak_dispatch{0};              // warp instructions of the largest dispatch
std::atomic<uint64_t> g_peak_workgroup_per_warp{0};  // the most one workgroup ran, per warp

void RaiseTo(std::atomic<uint64_t>& peak, uint64_t value) {
  uint64_t seen = peak.load(std::memory_order_relaxed);
  while (seen < value && !peak.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}

}  // namespace

void AddDispatchStats(const spirv_exec::DispatchStats& stats) {
  g_warp_instructions.fetch_add(stats.warp_instructions, std::memory_order_relaxed);
  g_lane_instructions.fetch_add(stats.lane_instructions, std::memory_order_relaxed);
  g_dispatches.fetch_add(1, std::memory_order_relaxed);
  RaiseTo(g_peak_dispatch, stats.warp_instructions);
  if (stats.warps_per_workgroup != 0) {
    RaiseTo(g_peak_workgroup_per_warp, stats.peak_workgroup_warp_instructions / stats.warps_per_workgroup);
  }
}

void WriteStatsFile() {
  const char* path = std::getenv("VKSIM_STATS_FILE");
  if (path == nullptr || *path == '\0') return;
  static std::mutex mutex;
  static uint64_t written_dispatches = UINT64_MAX;  // none written yet
  std::lock_guard lock(mutex);
  const uint64_t dispatches = g_dispatches.load(std::memory_order_relaxed);
  if (dispatches == written_dispatches) return;  // nothing new since the last pair
  std::FILE* file = std::fopen(path, "a");
  if (file == nullptr) {
    std::fprintf(stderr, "vksim: cannot open VKSIM_STATS_FILE %s\n", path);
    return;
  }
  std::fprintf(file,
               "warp_instructions %" PRIu64 "\nlane_operations %" PRIu64 "\n"
               "peak_dispatch_warp_instructions %" PRIu64 "\npeak_workgroup_warp_instructions_per_warp %" PRIu64 "\n",
               g_warp_instructions.load(std::memory_order_relaxed),
               g_lane_instructions.load(std::memory_order_relaxed),
               g_peak_dispatch.load(std::memory_order_relaxed),
               g_peak_workgroup_per_warp.load(std::memory_order_relaxed));
  std::fflush(file);
  std::fclose(file);
  written_dispatches = dispatches;
}

}  // namespace vksim::icd
