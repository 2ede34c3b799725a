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

}  // namespace

void AddDispatchStats(const spirv_exec::DispatchStats& stats) {
  g_warp_instructions.fetch_add(stats.warp_instructions, std::memory_order_relaxed);
  g_lane_instructions.fetch_add(stats.lane_instructions, std::memory_order_relaxed);
  g_dispatches.fetch_add(1, std::memory_order_relaxed);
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
  std::fprintf(file, "warp_instructions %" PRIu64 "\nlane_operations %" PRIu64 "\n",
               g_warp_instructions.load(std::memory_order_relaxed),
               g_lane_instructions.load(std::memory_order_relaxed));
  std::fflush(file);
  std::fclose(file);
  written_dispatches = dispatches;
}

}  // namespace vksim::icd
