// The reports agree with the statistics: the listing puts the hottest line first with its
// figures, the JSON holds every line and warp, the HTML is one self-contained page whose rows
// carry the heat colour of their counts; the instruction trace and the timeline are bounded.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/shader_runner.h"
#include "trace/instruction_trace.h"
#include "trace/observer_list.h"
#include "trace/report.h"
#include "trace/statistics.h"
#include "trace/timeline.h"

namespace vksim::testing {
namespace {

struct Reported {
  ShaderRun run;
  trace::ProgramListing listing;
  trace::DispatchStatistics stats;
  std::string trace_text;
  nlohmann::json timeline;
};

Reported RunHalfBranch(bool debug_info, size_t trace_limit = 10000) {
  Reported r;
  static std::vector<uint32_t> data;
  data.assign(64 * 4, 0);
  r.run.shader_dir = VKSIM_TRACE_TEST_SHADER_DIR;
  r.run.optimize = false;
  r.run.Bind(data);
  r.run.groups = {4, 1, 1};
  EXPECT_TRUE(r.run.Build(debug_info ? "half_branch.comp" : "half_branch_nodebug.comp")) << r.run.build_error;
  r.listing = trace::ListProgram(*r.run.program);
  trace::StatisticsCollector statistics(spirv_exec::InstructionCount(*r.run.program), 32);
  trace::TraceSelection selection;
  selection.warps = {trace::WarpKey{0, 0, 1, 1}};  // workgroup (1,0,0), warp 1
  selection.lanes = 0x3;
  selection.max_records = trace_limit;
  trace::InstructionTrace instruction_trace(r.listing, 32, selection);
  trace::TimelineRecorder timeline(5);
  trace::ObserverList observers;
  observers.Add(&statistics);
  observers.Add(&instruction_trace);
  observers.Add(&timeline);
  r.run.observer = &observers;
  r.run.Dispatch();
  r.stats = statistics.Result();
  r.trace_text = instruction_trace.Format();
  r.timeline = timeline.ChromeTrace();
  return r;
}

TEST(Reports, ListingPutsTheHottestLineFirst) {
  const Reported r = RunHalfBranch(true);
  const std::string listing = trace::FormatListing(r.listing, {}, r.stats);
  const std::vector<trace::ListingRow> rows = trace::RowsByLine(r.listing, r.stats);
  uint64_t hottest = 0;
  std::string hottest_text;
  for (const auto& row : rows) {
    if (row.counters.executions > hottest) {
      hottest = row.counters.executions;
      hottest_text = std::string(r.listing.source.LineText(row.location));
    }
  }
  const size_t header = listing.find("source lines, hottest first:");
  ASSERT_NE(header, std::string::npos) << listing;
  const size_t first_row = listing.find('\n', listing.find('\n', header) + 1) + 1;
  const std::string first = listing.substr(first_row, listing.find('\n', first_row) - first_row);
  EXPECT_NE(first.find(std::to_string(hottest)), std::string::npos) << first;
  EXPECT_NE(first.find(hottest_text), std::string::npos) << first;
  EXPECT_NE(listing.find("SIMD efficiency"), std::string::npos);
  EXPECT_NE(listing.find("50.00%"), std::string::npos);  // the @half and @other lines
}

TEST(Reports, JsonHoldsLinesInstructionsAndWarps) {
  const Reported r = RunHalfBranch(true);
  const nlohmann::json j = trace::StatisticsJson(r.listing, {}, r.stats);
  EXPECT_EQ(j["totals"]["warp_instructions"].get<uint64_t>(), r.run.result.stats.warp_instructions);
  EXPECT_EQ(j["warps"].size(), 8u);  // 4 workgroups of 2 warps
  EXPECT_EQ(j["instructions"].size(), spirv_exec::InstructionCount(*r.run.program));
  bool half = false;
  for (const auto& line : j["lines"]) {
    if (line["source"].get<std::string>().find("@half") != std::string::npos) {
      half = true;
      EXPECT_DOUBLE_EQ(line["simd_efficiency"].get<double>(), 0.5);
      EXPECT_EQ(line["line"].get<uint32_t>(), 8u);
    }
  }
  EXPECT_TRUE(half);
  EXPECT_EQ(j["memory"]["global"]["bytes"].get<uint64_t>(), 256u * 4u * 3u);  // 2 stores and a load per lane
}

TEST(Reports, HtmlIsOnePageWithHeat) {
  const Reported r = RunHalfBranch(true);
  const std::string html = trace::FormatHtml(r.listing, {}, r.stats);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("@half"), std::string::npos);
  EXPECT_NE(html.find("background:#ff"), std::string::npos);  // some row is hot
  const Reported bare = RunHalfBranch(false);
  const std::string bare_html = trace::FormatHtml(bare.listing, {}, bare.stats);
  EXPECT_NE(bare_html.find("GLSL rendering (SPIRV-Cross)"), std::string::npos);
  EXPECT_NE(bare_html.find("OpBranchConditional"), std::string::npos);
  EXPECT_NE(trace::FormatListing(bare.listing, {}, bare.stats).find("SPIR-V instructions, hottest first"),
            std::string::npos);
}

TEST(Reports, InstructionTraceShowsChosenLanesAndIsBounded) {
  const Reported r = RunHalfBranch(true);
  // Only workgroup (1,0,0) warp 1; its lanes 0 and 1 are invocations 96 and 97.
  EXPECT_EQ(r.trace_text.find("wg(0,0,0)"), std::string::npos);
  EXPECT_NE(r.trace_text.find("wg(1,0,0) warp 1"), std::string::npos);
  EXPECT_NE(r.trace_text.find("l0=96"), std::string::npos) << r.trace_text;
  EXPECT_NE(r.trace_text.find("l1=97"), std::string::npos);
  EXPECT_EQ(r.trace_text.find(" l2="), std::string::npos);
  const Reported bounded = RunHalfBranch(true, 5);
  size_t lines = 0;
  for (char c : bounded.trace_text) lines += c == '\n';
  EXPECT_EQ(lines, 6u);  // 5 records and the note of the rest
  EXPECT_NE(bounded.trace_text.find("more instructions not kept"), std::string::npos);
  EXPECT_EQ(RunHalfBranch(true).trace_text, r.trace_text);  // the same every run
}

// Memory accesses carry each chosen lane's offset and the value there after the access: lane 0
// (invocation 96, even) stores 96 * 3 at byte 384, lane 1 (97) stores 97 + 7 at byte 388 on the
// other side of the branch; after the merge both load those and store them plus one.
TEST(Reports, InstructionTraceShowsMemoryOffsetsAndValues) {
  const Reported r = RunHalfBranch(true);
  auto line_with = [&](const std::string& needle) {
    const size_t at = r.trace_text.find(needle);
    if (at == std::string::npos) return std::string();
    const size_t begin = r.trace_text.rfind('\n', at) + 1;
    return r.trace_text.substr(begin, r.trace_text.find('\n', at) - begin);
  };
  EXPECT_NE(line_with(": l0@384=288").find("| store root"), std::string::npos) << r.trace_text;
  EXPECT_EQ(line_with(": l0@384=288").find(" l1@"), std::string::npos);  // lane 1 took the other side
  EXPECT_NE(line_with(": l1@388=104").find("| store root"), std::string::npos);
  EXPECT_NE(line_with(": l0@384=288 l1@388=104").find("| load root"), std::string::npos);
  EXPECT_NE(line_with(": l0@384=289 l1@388=105").find("| store root"), std::string::npos);
}

TEST(Reports, TimelineIsChromeTraceEventsAndBounded) {
  const Reported r = RunHalfBranch(true);
  const nlohmann::json& events = r.timeline["traceEvents"];
  size_t slices = 0;
  for (const auto& e : events) {
    if (e["ph"] == "X") {
      ++slices;
      EXPECT_TRUE(e.contains("ts") && e.contains("dur") && e.contains("tid"));
    }
  }
  EXPECT_EQ(slices, 5u);  // the bound
  // 4 workgroups + 8 warp stretches were made; 7 were dropped.
  EXPECT_EQ(r.timeline["otherData"]["dropped_slices"].get<uint64_t>(), 7u);
}

}  // namespace
}  // namespace vksim::testing
