// The observer events of the PTX path (simt/observer.h), as exact sequences on small kernels:
// instructions with their active lanes (named by PTX line through DescribePtxInstructions),
// memory accesses with their space, root, lanes and offsets, divergence and reconvergence, and
// barriers; and trace::StatisticsCollector's figures per PTX line on the same events.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ptx_exec/program.h"
#include "trace/report.h"
#include "trace/statistics.h"

namespace vksim::ptx_exec {
namespace {

std::string Lanes(simt::LaneMask mask, uint32_t width) {
  std::string s;
  for (uint32_t l = 0; l < width; ++l) s += (mask >> l) & 1 ? '1' : '0';
  return s;
}

// Writes one line per event; instructions as "line: text lanes".
class Recorder : public simt::Observer {
 public:
  Recorder(const Program& program, uint32_t width) : sources_(DescribePtxInstructions(program)), width_(width) {}
  void OnInstruction(const simt::WarpId&, uint32_t i, simt::LaneMask active) override {
    events.push_back(Where(i) + " " + Lanes(active, width_));
  }
  void OnMemoryAccess(const simt::WarpId&, uint32_t i, const simt::MemoryAccess& a) override {
    std::string e = std::string(a.kind == simt::MemoryAccessKind::kLoad ? "  load " : a.kind == simt::MemoryAccessKind::kStore ? "  store " : "  atomic ") +
                    std::string(trace::SpaceName(a.space)) + " root " + std::to_string(a.root) + " at " + Where(i) + " lanes " + Lanes(a.lanes, width_) +
                    " oob " + Lanes(a.out_of_bounds, width_) + " bytes " + std::to_string(a.bytes_per_lane) + " offsets";
    for (uint32_t l = 0; l < width_; ++l) {
      if ((a.lanes >> l) & 1) e += " " + std::to_string(a.offsets[l]);
    }
    events.push_back(e);
  }
  void OnBarrier(const simt::WarpId&, uint32_t i) override { events.push_back("  barrier at " + Where(i)); }
  void OnDivergence(const simt::WarpId&, uint32_t i, simt::LaneMask active, std::span<const simt::LaneMask> paths) override {
    std::string e = "  diverge at " + Where(i) + " " + Lanes(active, width_) + " ->";
    for (simt::LaneMask p : paths) e += " " + Lanes(p, width_);
    events.push_back(e);
  }
  void OnReconvergence(const simt::WarpId&, uint32_t i, simt::LaneMask active) override {
    events.push_back("  reconverge at " + Where(i) + " " + Lanes(active, width_));
  }
  void OnWarpPause(const simt::WarpId&, simt::WarpPause why) override {
    events.push_back(why == simt::WarpPause::kBarrier ? "pause barrier" : why == simt::WarpPause::kDone ? "pause done" : "pause fault");
  }
  std::vector<std::string> events;

 private:
  std::string Where(uint32_t i) const {
    return i < sources_.size() ? std::to_string(sources_[i].line) + ":" + sources_[i].text : "?" + std::to_string(i);
  }
  const std::vector<PtxInstructionSource>& sources_;
  uint32_t width_;
};

// Line numbers below count from the first line of this text.
const char* kBranchKernel = R"(.version 8.0
.target sm_90
.address_size 64
.visible .entry k(.param .u64 out)
{
.reg .pred %p<2>; .reg .b32 %r<4>; .reg .b64 %rd<4>;
  ld.param.u64 %rd1, [out];
  mov.u32 %r1, %tid.x;
  setp.lt.u32 %p1, %r1, 1;
  @%p1 bra $L_low;
  mov.u32 %r2, 7;
  bra $L_join;
$L_low:
  mov.u32 %r2, 9;
$L_join:
  bar.sync 0;
  mul.wide.u32 %rd2, %r1, 4;
  add.s64 %rd3, %rd1, %rd2;
  st.global.u32 [%rd3+4], %r2;
  ret;
}
)";

std::shared_ptr<const Program> Build(const char* text, uint32_t threads, uint32_t width) {
  PtxProgramOptions options;
  options.block_size = simt::Dim3{threads, 1, 1};
  options.warp_width = width;
  PtxBuildResult built = BuildPtxProgram(text, "k", options);
  EXPECT_TRUE(built.program) << built.error;
  return built.program;
}

TEST(PtxObserver, EventsOfABranchABarrierAndMemoryInOrder) {
  const auto program = Build(kBranchKernel, 4, 4);
  ASSERT_TRUE(program);
  std::vector<uint32_t> out(4, 0);  // lane 3 stores past the end: out of bounds
  Recorder recorder(*program, 4);
  PtxLaunch launch;
  launch.program = program.get();
  launch.arguments.push_back(PtxArgument::Buffer(out.data(), out.size() * 4));
  launch.observer = &recorder;
  ASSERT_FALSE(RunPtxKernel(launch).fault);
  const std::vector<std::string> expected = {
      "7:ld.param.u64 1111",
      "  load parameter root 1 at 7:ld.param.u64 lanes 1111 oob 0000 bytes 8 offsets 0 0 0 0",
      "8:mov.u32 1111",
      "9:setp.lt.u32 1111",
      "10:bra 1111",
      "  diverge at 10:bra 1111 -> 1000 0111",
      // The taken side first (block order: $L_low's block precedes the fall-through's), then
      // the other; $L_low's block ends in a step to the next block, a machine instruction of
      // its own with the line of the block's last instruction.
      "14:mov.u32 1000",
      "14:mov.u32 1000",
      "11:mov.u32 0111",
      "12:bra 0111",
      "  reconverge at 16:bar.sync 1111",
      "16:bar.sync 1111",
      "  barrier at 16:bar.sync",  // one warp in the CTA: it does not pause
      "17:mul.wide.u32 1111",
      "18:add.s64 1111",
      "19:st.global.u32 1111",
      "  store global root 4 at 19:st.global.u32 lanes 1111 oob 0001 bytes 4 offsets 4 8 12 16",
      "20:ret 1111",
      "pause done",
  };
  EXPECT_EQ(recorder.events, expected) << [&] {
    std::string all;
    for (const std::string& e : recorder.events) all += e + "\n";
    return all;
  }();
  EXPECT_EQ(out, (std::vector<uint32_t>{0, 9, 7, 7}));
}

TEST(PtxObserver, StatisticsArePerPtxLine) {
  const auto program = Build(kBranchKernel, 64, 32);
  ASSERT_TRUE(program);
  std::vector<uint32_t> out(65, 0);
  trace::StatisticsCollector stats(static_cast<uint32_t>(DescribePtxInstructions(*program).size()), 32);
  PtxLaunch launch;
  launch.program = program.get();
  launch.arguments.push_back(PtxArgument::Buffer(out.data(), out.size() * 4));
  launch.observer = &stats;
  ASSERT_FALSE(RunPtxKernel(launch).fault);
  const trace::DispatchStatistics result = stats.Result();
  const trace::ProgramListing listing = trace::ListPtxProgram(*program, kBranchKernel);
  std::map<uint32_t, trace::InstructionCounters> by_line;
  for (const trace::ListingRow& row : trace::RowsByLine(listing, result)) by_line[row.location.line] = row.counters;
  // Two warps of 32: line 11 (the else side) runs with 31 lanes in warp 0 and 32 in warp 1.
  EXPECT_EQ(by_line[11].executions, 2u);
  EXPECT_EQ(by_line[11].active_lanes, 63u);
  EXPECT_EQ(by_line[14].executions, 2u);  // lane 0 of warp 0: the mov and its block's end
  EXPECT_EQ(by_line[14].active_lanes, 2u);
  EXPECT_EQ(by_line[10].divergences, 1u);  // warp 1 does not split: every lane is >= 1
  EXPECT_EQ(by_line[16].barrier_arrivals, 2u);
  // The store: 64 lanes x 4 bytes at offsets 4..256, in 32-byte sectors from the buffer's start:
  // warp 0's bytes 4..131 touch sectors 0..4, warp 1's 132..259 sectors 4..8: 5 each.
  EXPECT_EQ(by_line[19].memory.bytes, 64u * 4);
  EXPECT_EQ(by_line[19].memory.sectors, 10u);
  EXPECT_EQ(result.spaces[static_cast<size_t>(simt::MemorySpace::kGlobal)].stores, 2u);
  EXPECT_NE(trace::FormatListing(listing, {}, result).find("st.global.u32 [%rd3+4], %r2;"), std::string::npos);
}

}  // namespace
}  // namespace vksim::ptx_exec
