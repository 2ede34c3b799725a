// The observer seam: what an attached observer hears must agree with the dispatch's own
// statistics, and divergence, reconvergence, barriers and out-of-bounds accesses are reported;
// superinstructions are seen one instruction at a time.
#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <vector>

#include "spirv_exec/program_internal.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

class CountingObserver : public simt::Observer {
 public:
  void OnInstruction(const simt::WarpId&, uint32_t, simt::LaneMask active) override {
    ++instructions;
    lane_instructions += simt::LaneCount(active);
  }
  void OnMemoryAccess(const simt::WarpId&, uint32_t, const simt::MemoryAccess& access) override {
    ++accesses;
    out_of_bounds_lanes += simt::LaneCount(access.out_of_bounds);
    if (access.kind == simt::MemoryAccessKind::kStore) ++stores;
  }
  void OnBarrier(const simt::WarpId&, uint32_t) override { ++barriers; }
  void OnDivergence(const simt::WarpId&, uint32_t, simt::LaneMask, std::span<const simt::LaneMask>) override {
    ++divergences;
  }
  void OnReconvergence(const simt::WarpId&, uint32_t, simt::LaneMask) override { ++reconvergences; }

  std::atomic<uint64_t> instructions{0}, lane_instructions{0}, accesses{0}, stores{0};
  std::atomic<uint64_t> out_of_bounds_lanes{0}, barriers{0}, divergences{0}, reconvergences{0};
};

ShaderRun Observed(CountingObserver& observer) {
  ShaderRun run;
  run.shader_dir = VKSIM_TEST_SHADER_DIR;
  run.observer = &observer;
  return run;
}

TEST(Observer, InstructionCountsMatchTheDispatchStatistics) {
  CountingObserver observer;
  const uint32_t n = 1000;
  std::vector<int32_t> out(n + 64);
  ShaderRun run = Observed(observer);
  run.Bind(out);
  run.Push(n);
  run.groups = {(n + 63) / 64, 1, 1};
  ASSERT_TRUE(run.Run("divergent_loops.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  EXPECT_GT(observer.instructions.load(), 0u);
  EXPECT_EQ(observer.instructions.load(), run.result.stats.warp_instructions);
  EXPECT_EQ(observer.lane_instructions.load(), run.result.stats.lane_instructions);
  EXPECT_GT(observer.divergences.load(), 0u);     // lanes take different trip counts
  EXPECT_GT(observer.reconvergences.load(), 0u);  // and meet again
  EXPECT_GT(observer.stores.load(), 0u);
}

TEST(Observer, BarriersAndOutOfBoundsLanesAreReported) {
  {
    CountingObserver observer;
    std::vector<uint32_t> in(256 * 4), out(5);
    std::iota(in.begin(), in.end(), 0u);
    ShaderRun run = Observed(observer);
    run.SpecializeU32(0, 256);
    run.Bind(in);
    run.Bind(out);
    run.groups = {4, 1, 1};
    ASSERT_TRUE(run.Run("shared_reduction.comp")) << run.build_error;
    EXPECT_GT(observer.barriers.load(), 0u);
  }
  {
    CountingObserver observer;
    std::vector<uint32_t> data(64);
    ShaderRun run = Observed(observer);
    run.Bind(data);
    run.Push(uint32_t{48});
    ASSERT_TRUE(run.Run("out_of_bounds.comp")) << run.build_error;
    // 16 of 32 lanes read and 16 write outside the buffer.
    EXPECT_EQ(observer.out_of_bounds_lanes.load(), 32u);
  }
}

TEST(Observer, UnobservedRunsGiveTheSameResults) {
  CountingObserver observer;
  const uint32_t n = 700;
  std::vector<int32_t> observed(n), plain(n);
  ShaderRun a = Observed(observer);
  a.Bind(observed);
  a.Push(n);
  a.groups = {(n + 63) / 64, 1, 1};
  ASSERT_TRUE(a.Run("divergent_loops.comp"));
  ShaderRun b;
  b.shader_dir = VKSIM_TEST_SHADER_DIR;
  b.Bind(plain);
  b.Push(n);
  b.groups = a.groups;
  ASSERT_TRUE(b.Run("divergent_loops.comp"));
  EXPECT_EQ(observed, plain);
  EXPECT_EQ(a.result.stats.warp_instructions, b.result.stats.warp_instructions);
}

// Records every OnInstruction event in order (one host thread).
class SequenceObserver : public CountingObserver {
 public:
  void OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override {
    events.push_back({warp.workgroup.x, warp.warp, instruction, active});
  }
  struct Event {
    uint32_t workgroup, warp, instruction;
    simt::LaneMask active;
    bool operator==(const Event&) const = default;
  };
  std::vector<Event> events;
};

// Superinstructions (simt/superinstruction.h) fuse compare + branch and arithmetic chains of
// divergent_loops; an observer must still see each instruction with its own index, exactly as
// without fusion, and the results and counts must not change, observed or not.
TEST(Observer, SuperinstructionsAreObservedAsTheirParts) {
  const uint32_t n = 700;
  std::vector<int32_t> out[3] = {std::vector<int32_t>(n), std::vector<int32_t>(n), std::vector<int32_t>(n)};
  SequenceObserver observers[2];
  ShaderRun runs[3];
  for (int k = 0; k < 3; ++k) {
    runs[k].shader_dir = VKSIM_TEST_SHADER_DIR;
    runs[k].threads = 1;
    runs[k].superinstructions = k != 1;  // 0: fused, observed; 1: unfused, observed; 2: fused, unobserved
    if (k < 2) runs[k].observer = &observers[k];
    runs[k].Bind(out[k]);
    runs[k].Push(n);
    runs[k].groups = {(n + 63) / 64, 1, 1};
    ASSERT_TRUE(runs[k].Run("divergent_loops.comp")) << runs[k].build_error;
    ASSERT_FALSE(runs[k].result.fault) << runs[k].result.fault.Describe();
  }
  const auto& fused = static_cast<const spirv_exec::Program&>(*runs[0].program);
  const auto& unfused = static_cast<const spirv_exec::Program&>(*runs[1].program);
  ASSERT_EQ(fused.plain_handlers.size(), fused.code.size());
  EXPECT_TRUE(unfused.plain_handlers.empty());
  size_t fused_count = 0;
  for (size_t i = 0; i < fused.code.size(); ++i) {
    EXPECT_EQ(fused.plain_handlers[i], unfused.code[i].run) << i;
    if (fused.code[i].run != fused.plain_handlers[i]) ++fused_count;
  }
  EXPECT_GT(fused_count, 0u);
  EXPECT_EQ(observers[0].events, observers[1].events);
  EXPECT_GT(observers[0].events.size(), 1000u);
  EXPECT_EQ(out[0], out[1]);
  EXPECT_EQ(out[0], out[2]);
  EXPECT_EQ(runs[0].result.stats.warp_instructions, runs[1].result.stats.warp_instructions);
  EXPECT_EQ(runs[0].result.stats.warp_instructions, runs[2].result.stats.warp_instructions);
  EXPECT_EQ(runs[0].result.stats.lane_instructions, runs[2].result.stats.lane_instructions);
}

}  // namespace
}  // namespace vksim::testing
