// A timeline of one launch in the Chrome trace event format (the JSON that Perfetto and
// chrome://tracing open): one track per host thread, a slice per workgroup the thread ran, and
// inside it a slice per stretch a warp ran without stopping (until a barrier, its end or a
// fault). Times are host wall-clock microseconds from the launch's start, so the timeline shows
// where host time went; it is the one output that differs between runs. At most `max_slices`
// slices are kept (the rest are counted as dropped), so a huge grid cannot exhaust memory.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "simt/observer.h"

namespace vksim::trace {

class TimelineRecorder : public simt::Observer {
 public:
  explicit TimelineRecorder(size_t max_slices = 200000);
  ~TimelineRecorder() override;

  void OnLaunchBegin(const simt::LaunchInfo& launch) override;
  void OnLaunchEnd(const simt::LaunchInfo& launch) override;
  void OnWorkgroupBegin(const simt::Dim3& workgroup) override;
  void OnWorkgroupEnd(const simt::Dim3& workgroup) override;
  void OnWarpResume(const simt::WarpId& warp) override;
  void OnWarpPause(const simt::WarpId& warp, simt::WarpPause why) override;
  void OnInstruction(const simt::WarpId&, uint32_t, simt::LaneMask) override {}
  void OnMemoryAccess(const simt::WarpId&, uint32_t, const simt::MemoryAccess&) override {}
  void OnBarrier(const simt::WarpId&, uint32_t) override {}
  void OnDivergence(const simt::WarpId&, uint32_t, simt::LaneMask, std::span<const simt::LaneMask>) override {}
  void OnReconvergence(const simt::WarpId&, uint32_t, simt::LaneMask) override {}

  // The trace events ({"traceEvents": [...], ...}); call after the launch ended.
  nlohmann::json ChromeTrace() const;
  size_t slices() const;
  size_t dropped() const;

 private:
  struct Slice {
    std::string name;
    const char* category;
    double begin_us, end_us;
    nlohmann::json args;
  };
  struct Track;
  Track& Local();
  double Now() const;

  size_t max_slices_;
  std::chrono::steady_clock::time_point start_;
  std::string launch_label_;
  mutable std::mutex mutex_;
  std::unordered_map<std::thread::id, std::unique_ptr<Track>> tracks_;
  std::vector<std::thread::id> track_order_;
  size_t slices_ = 0;
  size_t dropped_ = 0;
};

}  // namespace vksim::trace
