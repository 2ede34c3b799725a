// The launch timeline (timeline.h): each host thread appends slices to its own track; the
// slice bound is one shared counter.
#include "trace/timeline.h"

namespace vksim::trace {
namespace {

std::string Dims(const simt::Dim3& d) {
  return "(" + std::to_string(d.x) + "," + std::to_string(d.y) + "," + std::to_string(d.z) + ")";
}

const char* PauseName(simt::WarpPause why) {
  switch (why) {
    case simt::WarpPause::kBarrier: return "barrier";
    case simt::WarpPause::kDone: return "done";
    case simt::WarpPause::kFault: return "fault";
  }
  return "?";
}

}  // namespace

struct TimelineRecorder::Track {
  uint32_t index = 0;
  std::vector<Slice> slices;
  simt::Dim3 workgroup{};
  double workgroup_begin = 0;
  double warp_begin = 0;
  uint64_t warp_stretches = 0;
};

TimelineRecorder::TimelineRecorder(size_t max_slices)
    : max_slices_(max_slices), start_(std::chrono::steady_clock::now()) {}

TimelineRecorder::~TimelineRecorder() = default;

double TimelineRecorder::Now() const {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_).count();
}

TimelineRecorder::Track& TimelineRecorder::Local() {
  // A thread's track is found under the lock; launches are few and workgroups coarse, so the
  // lock is taken once per workgroup event, not per instruction.
  std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<Track>& track = tracks_[std::this_thread::get_id()];
  if (!track) {
    track = std::make_unique<Track>();
    track->index = static_cast<uint32_t>(track_order_.size());
    track_order_.push_back(std::this_thread::get_id());
  }
  return *track;
}

void TimelineRecorder::OnLaunchBegin(const simt::LaunchInfo& launch) {
  start_ = std::chrono::steady_clock::now();
  launch_label_ = std::string(launch.label) + " #" + std::to_string(launch.id) + " grid " + Dims(launch.group_count);
}

void TimelineRecorder::OnLaunchEnd(const simt::LaunchInfo&) {}

void TimelineRecorder::OnWorkgroupBegin(const simt::Dim3& workgroup) {
  Track& t = Local();
  t.workgroup = workgroup;
  t.workgroup_begin = Now();
  t.warp_stretches = 0;
}

void TimelineRecorder::OnWorkgroupEnd(const simt::Dim3& workgroup) {
  Track& t = Local();
  std::lock_guard<std::mutex> lock(mutex_);
  if (slices_ >= max_slices_) {
    ++dropped_;
    return;
  }
  ++slices_;
  t.slices.push_back(Slice{"workgroup " + Dims(workgroup), "workgroup", t.workgroup_begin, Now(),
                           {{"warp_stretches", t.warp_stretches}}});
}

void TimelineRecorder::OnWarpResume(const simt::WarpId&) {
  Track& t = Local();
  t.warp_begin = Now();
}

void TimelineRecorder::OnWarpPause(const simt::WarpId& warp, simt::WarpPause why) {
  Track& t = Local();
  const double end = Now();
  ++t.warp_stretches;
  std::lock_guard<std::mutex> lock(mutex_);
  if (slices_ >= max_slices_) {
    ++dropped_;
    return;
  }
  ++slices_;
  t.slices.push_back(Slice{"warp " + std::to_string(warp.warp), "warp", t.warp_begin, end,
                           {{"workgroup", Dims(warp.workgroup)}, {"stopped_at", PauseName(why)}}});
}

size_t TimelineRecorder::slices() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slices_;
}

size_t TimelineRecorder::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

nlohmann::json TimelineRecorder::ChromeTrace() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json events = nlohmann::json::array();
  events.push_back({{"name", "process_name"}, {"ph", "M"}, {"pid", 1}, {"args", {{"name", "vksim " + launch_label_}}}});
  for (const std::thread::id& id : track_order_) {
    const Track& t = *tracks_.at(id);
    events.push_back({{"name", "thread_name"},
                      {"ph", "M"},
                      {"pid", 1},
                      {"tid", t.index},
                      {"args", {{"name", "host thread " + std::to_string(t.index)}}}});
    for (const Slice& s : t.slices) {
      events.push_back({{"name", s.name},
                        {"cat", s.category},
                        {"ph", "X"},
                        {"pid", 1},
                        {"tid", t.index},
                        {"ts", s.begin_us},
                        {"dur", s.end_us - s.begin_us},
                        {"args", s.args}});
    }
  }
  return {{"traceEvents", events}, {"displayTimeUnit", "ns"}, {"otherData", {{"dropped_slices", dropped_}}}};
}

}  // namespace vksim::trace
