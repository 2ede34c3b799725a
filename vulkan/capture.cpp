// Capture mode (capture.h): the settings are parsed once; each dispatch takes an index from a
// process-wide counter, and a chosen one runs with the trace library's observers attached and
// writes their reports when it ends.
#include "vulkan/capture.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <utility>

#include "spirv_exec/introspection.h"
#include "trace/instruction_trace.h"
#include "trace/observer_list.h"
#include "trace/report.h"
#include "trace/statistics.h"
#include "trace/timeline.h"

namespace vksim::icd {
namespace {

struct CaptureSettings {
  bool enabled = false;
  std::string dir;
  std::string pipeline;
  std::string shader;  // hex prefix, lower case
  uint64_t first_dispatch = 0, last_dispatch = ~uint64_t{0};
  uint64_t first_draw = 0, last_draw = ~uint64_t{0};
  uint64_t max = 16;
  bool listing = true, json = true, html = true, timeline = false, trace = false;
};

std::optional<uint64_t> Number(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::strtoull(text.c_str(), nullptr, 10);
}

// Parses VKSIM_CAPTURE; returns an error message, or "" on success.
std::string Parse(const std::string& text, CaptureSettings& s) {
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) return "'" + item + "' is not key=value";
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "dir") {
      s.dir = value;
    } else if (key == "pipeline") {
      s.pipeline = value;
    } else if (key == "shader") {
      s.shader = value.rfind("0x", 0) == 0 ? value.substr(2) : value;
      for (char& c : s.shader) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (s.shader.empty() || s.shader.size() > 16 || s.shader.find_first_not_of("0123456789abcdef") != std::string::npos) {
        return "shader=" + value + " is not a hex hash prefix";
      }
    } else if (key == "dispatch" || key == "draw") {
      const size_t dash = value.find('-');
      const std::optional<uint64_t> first = Number(value.substr(0, dash));
      const std::optional<uint64_t> last = dash == std::string::npos ? first : Number(value.substr(dash + 1));
      if (!first || !last || *last < *first) return key + "=" + value + " is not N or N-M";
      (key == "draw" ? s.first_draw : s.first_dispatch) = *first;
      (key == "draw" ? s.last_draw : s.last_dispatch) = *last;
    } else if (key == "max") {
      const std::optional<uint64_t> max = Number(value);
      if (!max || *max == 0) return "max=" + value + " is not a positive integer";
      s.max = *max;
    } else if (key == "outputs") {
      s.listing = s.json = s.html = s.timeline = s.trace = false;
      size_t p = 0;
      while (p <= value.size()) {
        size_t q = value.find('+', p);
        if (q == std::string::npos) q = value.size();
        const std::string o = value.substr(p, q - p);
        p = q + 1;
        if (o == "listing") s.listing = true;
        else if (o == "json") s.json = true;
        else if (o == "html") s.html = true;
        else if (o == "timeline") s.timeline = true;
        else if (o == "trace") s.trace = true;
        else return "outputs: unknown output '" + o + "' (listing, json, html, timeline, trace)";
      }
    } else {
      return "unknown key '" + key + "' (dir, pipeline, shader, dispatch, draw, max, outputs)";
    }
  }
  if (s.dir.empty()) return "dir=FOLDER is missing";
  std::error_code ec;
  std::filesystem::create_directories(s.dir, ec);
  if (ec) return "cannot create the folder '" + s.dir + "': " + ec.message();
  return "";
}

const CaptureSettings& Settings() {
  static const CaptureSettings settings = [] {
    CaptureSettings s;
    const char* text = std::getenv("VKSIM_CAPTURE");
    if (text == nullptr || *text == '\0') return s;
    const std::string error = Parse(text, s);
    if (!error.empty()) {
      std::fprintf(stderr, "vksim: ignoring VKSIM_CAPTURE=%s: %s\n", text, error.c_str());
      return CaptureSettings{};
    }
    s.enabled = true;
    return s;
  }();
  return settings;
}

std::atomic<uint64_t> next_dispatch{0};
std::atomic<uint64_t> next_draw{0};
std::atomic<uint64_t> captured{0};

void Write(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) std::fprintf(stderr, "vksim: capture: cannot write %s\n", path.c_str());
}

class Capture : public DispatchCapture {
 public:
  // What a capture needs of the program, whichever executor runs it.
  struct Subject {
    trace::ProgramListing listing;
    uint32_t instruction_count = 0;
    uint32_t warp_width = 32;
    simt::Dim3 workgroup_size{1, 1, 1};
  };

  // `base`: the files' name before the extension ("dispatch-3", "draw-0.fragment"); `label`: what it was.
  Capture(const CaptureSettings& settings, Subject subject, std::string label, std::string base,
          simt::Dim3 group_count, bool timeline)
      : settings_(settings),
        base_(settings.dir + "/" + std::move(base)),
        timeline_on_(timeline && settings.timeline),
        listing_(std::move(subject.listing)),
        statistics_(subject.instruction_count, subject.warp_width),
        instruction_trace_(listing_, subject.warp_width, trace::TraceSelection{{trace::WarpKey{}}, ~uint64_t{0}, 2000}) {
    dispatch_.label = std::move(label);
    dispatch_.group_count = group_count;
    dispatch_.workgroup_size = subject.workgroup_size;
    dispatch_.warp_width = subject.warp_width;
    observers_.Add(&statistics_);
    if (timeline_on_) observers_.Add(&timeline_);
    if (settings.trace) observers_.Add(&instruction_trace_);
  }

  simt::Observer* observer() override { return &observers_; }

  void Finish(const std::string& fault) override {
    const trace::DispatchStatistics stats = statistics_.Result();
    const std::string& base = base_;
    if (settings_.listing) {
      std::string text = trace::FormatListing(listing_, dispatch_, stats);
      if (!fault.empty()) text = "the dispatch faulted: " + fault + "\n" + text;
      Write(base + ".txt", text);
    }
    if (settings_.json) {
      nlohmann::json j = trace::StatisticsJson(listing_, dispatch_, stats);
      if (!fault.empty()) j["fault"] = fault;
      Write(base + ".json", j.dump(1) + "\n");
    }
    if (settings_.html) Write(base + ".html", trace::FormatHtml(listing_, dispatch_, stats));
    if (timeline_on_) Write(base + ".timeline.json", timeline_.ChromeTrace().dump() + "\n");
    if (settings_.trace) Write(base + ".trace.txt", instruction_trace_.Format());
  }

 private:
  const CaptureSettings& settings_;
  std::string base_;
  bool timeline_on_;
  trace::ProgramListing listing_;
  trace::DispatchDescription dispatch_;
  trace::StatisticsCollector statistics_;
  trace::TimelineRecorder timeline_;
  trace::InstructionTrace instruction_trace_;
  trace::ObserverList observers_;
};

// Counts the dispatch (or draw); its index when the settings choose it.
std::optional<uint64_t> Choose(const CaptureSettings& s, const std::string& pipeline_name, bool draw = false) {
  if (!s.enabled) return std::nullopt;
  const uint64_t index = (draw ? next_draw : next_dispatch).fetch_add(1);
  if (index < (draw ? s.first_draw : s.first_dispatch) || index > (draw ? s.last_draw : s.last_dispatch)) {
    return std::nullopt;
  }
  if (!s.pipeline.empty() && pipeline_name.find(s.pipeline) == std::string::npos) return std::nullopt;
  if (!s.shader.empty() && pipeline_name.find("module 0x" + s.shader) == std::string::npos) return std::nullopt;
  if (captured.fetch_add(1) >= s.max) return std::nullopt;
  return index;
}

Capture::Subject SubjectOf(const spirv_exec::Program& program) {
  const spirv_exec::ProgramInfo& info = spirv_exec::GetProgramInfo(program);
  return Capture::Subject{trace::ListProgram(program), spirv_exec::InstructionCount(program), info.warp_width,
                          info.workgroup_size};
}

std::string DispatchLabel(uint64_t index, const std::string& pipeline_name) {
  return "dispatch " + std::to_string(index) + " of the process, pipeline " + pipeline_name;
}

}  // namespace

std::unique_ptr<DispatchCapture> StartCapture(const spirv_exec::Program& program, const std::string& pipeline_name,
                                              simt::Dim3 group_count) {
  const CaptureSettings& s = Settings();
  const std::optional<uint64_t> index = Choose(s, pipeline_name);
  if (!index) return nullptr;
  return std::make_unique<Capture>(s, SubjectOf(program), DispatchLabel(*index, pipeline_name),
                                   "dispatch-" + std::to_string(*index), group_count, true);
}

std::unique_ptr<DispatchCapture> StartPtxCapture(const ptx_exec::Program& program, std::string_view ptx_text,
                                                 const std::string& pipeline_name, simt::Dim3 group_count) {
  const CaptureSettings& s = Settings();
  const std::optional<uint64_t> index = Choose(s, pipeline_name);
  if (!index) return nullptr;
  const ptx_exec::PtxProgramInfo& info = ptx_exec::GetPtxProgramInfo(program);
  const auto count = static_cast<uint32_t>(ptx_exec::DescribePtxInstructions(program).size());
  return std::make_unique<Capture>(
      s, Capture::Subject{trace::ListPtxProgram(program, ptx_text), count, info.warp_width, info.block_size},
      DispatchLabel(*index, pipeline_name), "dispatch-" + std::to_string(*index), group_count, true);
}

namespace {

class StageCaptures final : public DrawCapture {
 public:
  StageCaptures(std::unique_ptr<Capture> vertex, std::unique_ptr<Capture> fragment)
      : vertex_(std::move(vertex)), fragment_(std::move(fragment)) {}
  simt::Observer* vertex_observer() override { return vertex_->observer(); }
  simt::Observer* fragment_observer() override { return fragment_ ? fragment_->observer() : nullptr; }
  void Finish(const std::string& fault) override {
    vertex_->Finish(fault);
    if (fragment_) fragment_->Finish(fault);
  }

 private:
  std::unique_ptr<Capture> vertex_, fragment_;
};

}  // namespace

std::unique_ptr<DrawCapture> StartDrawCapture(const spirv_exec::Program& vertex, const spirv_exec::Program* fragment,
                                              const std::string& pipeline_name) {
  const CaptureSettings& s = Settings();
  const std::optional<uint64_t> index = Choose(s, pipeline_name, true);
  if (!index) return nullptr;
  const std::string draw = "draw " + std::to_string(*index) + " of the process, pipeline " + pipeline_name;
  const std::string base = "draw-" + std::to_string(*index);
  // Stage launches have no grid: group_count stays 1x1x1 (the listing's header says "warps").
  auto vertex_capture = std::make_unique<Capture>(s, SubjectOf(vertex), draw + ", vertex shader", base + ".vertex",
                                                  simt::Dim3{1, 1, 1}, false);
  std::unique_ptr<Capture> fragment_capture;
  if (fragment != nullptr) {
    fragment_capture = std::make_unique<Capture>(s, SubjectOf(*fragment), draw + ", fragment shader",
                                                 base + ".fragment", simt::Dim3{1, 1, 1}, false);
  }
  return std::make_unique<StageCaptures>(std::move(vertex_capture), std::move(fragment_capture));
}

}  // namespace vksim::icd
