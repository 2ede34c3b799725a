// The watchdog and barrier checks of the executor (issue 7, item 3), through the executor API
// with explicit budgets. Tests named DISABLED_ are findings (FINDINGS.md) that still fail;
// enable each once the executor is fixed.
#include <gtest/gtest.h>

#include <vector>

#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

ShaderRun NewRun(uint32_t warp_width, uint32_t threads, uint64_t budget) {
  ShaderRun run;
  run.shader_dir = VKSIM_ROBUSTNESS_SHADER_DIR;
  run.warp_width = warp_width;
  run.threads = threads;
  run.budget = budget;
  return run;
}

// FINDINGS.md F1: every warp of a workgroup gets the whole remaining budget as its own limit,
// and only one warp exceeding it faults, so a loop with a barrier in it runs warps x budget
// instructions (256 warps at warp width 4: 256x the budget, hours at the default 2^36).
TEST(Watchdog, BarrierLoopStopsNearTheBudgetWhateverTheWarpCount) {
  constexpr uint64_t kBudget = 200000;
  std::vector<uint32_t> data(1 + 1024, 0);
  ShaderRun run = NewRun(4, 1, kBudget);
  run.Bind(data);
  ASSERT_TRUE(run.Run("barrier_spin.comp")) << run.build_error;
  ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded);
  EXPECT_LE(run.result.stats.warp_instructions, 2 * kBudget)
      << "the dispatch ran " << run.result.stats.warp_instructions << " warp instructions";
}

TEST(Watchdog, BarrierLoopFaultsWithAReport) {
  std::vector<uint32_t> data(1 + 1024, 0);
  ShaderRun run = NewRun(32, 2, 100000);
  run.Bind(data);
  ASSERT_TRUE(run.Run("barrier_spin.comp")) << run.build_error;
  ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded);
  EXPECT_NE(run.result.fault.Describe().find("barrier_spin.comp"), std::string::npos)
      << run.result.fault.Describe();
}

TEST(Watchdog, ManyWorkgroupsOnManyThreadsStopNearTheBudget) {
  // Each workgroup takes its limit from the shared count when it starts: with 8 threads the
  // overshoot is bounded by a few workgroups' worth, not by the grid.
  constexpr uint64_t kBudget = 1000000;
  std::vector<uint32_t> data(1 + 1024, 0);
  data[0] = 1;  // the loop ends at once: each workgroup is short
  ShaderRun run = NewRun(32, 8, kBudget);
  run.Bind(data);
  run.groups = {65535, 64, 1};
  ASSERT_TRUE(run.Run("barrier_spin.comp")) << run.build_error;
  ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded);
  EXPECT_LE(run.result.stats.warp_instructions, 2 * kBudget);
}

// FINDINGS.md F2: a barrier that only part of the workgroup reaches is released when the rest
// finishes; the issue asks for a kBarrierDeadlock fault naming the shader and a waiting
// invocation (FaultKind::kBarrierDeadlock exists but nothing raises it).
TEST(Watchdog, BarrierInDivergentControlFlowIsReportedAsDeadlock) {
  for (uint32_t warp : {8u, 32u, 64u}) {
    std::vector<uint32_t> data(64, 0);
    ShaderRun run = NewRun(warp, 1, 1000000);
    run.Bind(data);
    ASSERT_TRUE(run.Run("divergent_barrier.comp")) << run.build_error;
    EXPECT_EQ(run.result.fault.kind, simt::FaultKind::kBarrierDeadlock) << "warp " << warp;
  }
}

}  // namespace
}  // namespace vksim::testing
