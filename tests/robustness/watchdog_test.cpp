// The watchdog and barrier checks of the executor (issue 7, item 3), through the executor API
// with explicit budgets. Tests named DISABLED_ are findings (FINDINGS.md) that still fail;
// enable each once the executor is fixed.
#include <gtest/gtest.h>

#include <string>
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

// Issue 10, item 7: with the default budgets an endless loop stops after its workgroup's budget
// (VKSIM_WORKGROUP_BUDGET per warp, times the workgroup's warps), a bounded number of
// instructions, however large the dispatch's budget is; the report names the variable.
// The one-invocation loop runs at the default budgets; the 1024-invocation one (1024/width
// warps of the same loop) with a smaller per-warp budget, to keep the test short.
TEST(Watchdog, EndlessLoopStopsAtTheWorkgroupBudget) {
  const simt::MachineConfig defaults;
  struct Case {
    const char* shader;
    uint32_t invocations, warp_width;
    uint64_t per_warp;
  };
  for (const Case& c : {Case{"spin.comp", 1, 32, defaults.workgroup_budget_per_warp},
                        Case{"spin.comp", 1, 4, defaults.workgroup_budget_per_warp},
                        Case{"spin_wide.comp", 1024, 32, 1u << 16}, Case{"spin_wide.comp", 1024, 4, 1u << 16}}) {
    std::vector<uint32_t> data(1 + 1024, 0);
    ShaderRun run = NewRun(c.warp_width, 2, defaults.instruction_budget);
    run.workgroup_budget_per_warp = c.per_warp;
    run.Bind(data);
    ASSERT_TRUE(run.Run(c.shader)) << run.build_error;
    const std::string where = std::string(c.shader) + " at width " + std::to_string(c.warp_width);
    ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded) << where;
    const uint64_t warps = (c.invocations + c.warp_width - 1) / c.warp_width;
    const uint64_t budget = c.per_warp * warps;
    EXPECT_LE(run.result.stats.warp_instructions, budget + 64 * warps) << where;  // a block past it at most
    EXPECT_GE(run.result.stats.warp_instructions, budget) << where;
    EXPECT_EQ(run.result.stats.peak_workgroup_warp_instructions, run.result.stats.warp_instructions) << where;
    EXPECT_NE(run.result.fault.Describe().find("VKSIM_WORKGROUP_BUDGET"), std::string::npos)
        << run.result.fault.Describe();
  }
  // The default workgroup budget is the one that stops a loop, long before the dispatch's.
  EXPECT_LE(defaults.workgroup_budget_per_warp * 32, defaults.instruction_budget / 16);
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
