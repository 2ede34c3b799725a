// Statistics on shaders whose answers are known by hand: a branch taken by half the lanes, a
// strided read, shared-memory bank conflicts, a contended atomic, a four-way switch; and the
// same numbers for any number of host threads.
#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include "tests/support/shader_runner.h"
#include "trace/report.h"
#include "trace/statistics.h"

namespace vksim::testing {
namespace {

struct Traced {
  ShaderRun run;
  trace::ProgramListing listing;
  trace::DispatchStatistics stats;
};

// Runs `shader` (compiled with glslang -g, decoded without the optimizer so that every line keeps
// its instructions) with a statistics collector attached.
template <typename Setup>
Traced RunWithStatistics(const std::string& shader, Setup&& setup, uint32_t threads = 2) {
  Traced t;
  t.run.shader_dir = VKSIM_TRACE_TEST_SHADER_DIR;
  t.run.optimize = false;
  t.run.threads = threads;
  setup(t.run);
  EXPECT_TRUE(t.run.Build(shader)) << t.run.build_error;
  if (!t.run.program) return t;
  t.listing = trace::ListProgram(*t.run.program);
  trace::StatisticsCollector collector(spirv_exec::InstructionCount(*t.run.program), t.run.warp_width);
  t.run.observer = &collector;
  t.run.Dispatch();
  EXPECT_FALSE(t.run.result.fault) << t.run.result.fault.Describe();
  t.stats = collector.Result();
  return t;
}

// The source line whose text holds `marker` (a comment in the shader).
trace::SourceLocation LineOf(const trace::ProgramListing& listing, const std::string& marker) {
  for (uint32_t f = 0; f < listing.source.files().size(); ++f) {
    const auto& lines = listing.source.files()[f].lines;
    for (uint32_t l = 0; l < lines.size(); ++l) {
      if (lines[l].find(marker) != std::string::npos) return trace::SourceLocation{f, l + 1};
    }
  }
  ADD_FAILURE() << "no line holds " << marker;
  return {};
}

trace::ListingRow RowOf(const Traced& t, const std::string& marker) {
  const trace::SourceLocation location = LineOf(t.listing, marker);
  for (const trace::ListingRow& row : trace::RowsByLine(t.listing, t.stats)) {
    if (row.location == location) return row;
  }
  ADD_FAILURE() << "no instruction on the line of " << marker;
  return {};
}

TEST(Statistics, HalfTakenBranchRunsAtHalfEfficiency) {
  std::vector<uint32_t> data(64);
  Traced t = RunWithStatistics("half_branch.comp", [&](ShaderRun& r) { r.Bind(data); });
  ASSERT_TRUE(t.listing.source.has_lines());
  const trace::ListingRow half = RowOf(t, "@half"), other = RowOf(t, "@other"), merge = RowOf(t, "@merge");
  ASSERT_GT(half.counters.executions, 0u);
  EXPECT_EQ(half.counters.active_lanes * 2, half.counters.executions * 32);  // 16 of 32 lanes
  EXPECT_DOUBLE_EQ(half.SimdEfficiency(32), 0.5);
  EXPECT_DOUBLE_EQ(other.SimdEfficiency(32), 0.5);
  EXPECT_DOUBLE_EQ(merge.SimdEfficiency(32), 1.0);
  // Each of the two warps splits once, into two paths, and meets again once.
  EXPECT_EQ(t.stats.totals.divergences, 2u);
  EXPECT_EQ(t.stats.totals.divergent_paths, 4u);
  EXPECT_EQ(t.stats.totals.reconvergences, 2u);
  EXPECT_EQ(merge.counters.reconvergences, 2u);
  ASSERT_EQ(t.stats.warps.size(), 2u);
  uint64_t per_warp = 0;
  for (const auto& [key, w] : t.stats.warps) per_warp += w.instructions;
  EXPECT_EQ(per_warp, t.stats.totals.executions);
  EXPECT_EQ(t.stats.totals.executions, t.run.result.stats.warp_instructions);
  EXPECT_EQ(t.stats.totals.active_lanes, t.run.result.stats.lane_instructions);
  for (uint32_t i = 0; i < 64; ++i) EXPECT_EQ(data[i], (i % 2 == 0 ? i * 3 : i + 7) + 1);
}

class StridedRead : public ::testing::TestWithParam<std::pair<uint32_t, uint64_t>> {};

TEST_P(StridedRead, TouchesTheSectorsItsStrideSpans) {
  const auto [stride, sectors_per_warp] = GetParam();
  std::vector<uint32_t> src(64 * stride), dst(64);
  std::iota(src.begin(), src.end(), 0u);
  Traced t = RunWithStatistics("strided.comp", [&](ShaderRun& r) {
    r.Bind(src);
    r.Bind(dst);
    r.Push(stride);
  });
  const trace::ListingRow read = RowOf(t, "@read"), write = RowOf(t, "@write");
  EXPECT_EQ(read.counters.memory.sectors, 2 * sectors_per_warp);
  EXPECT_EQ(write.counters.memory.sectors, 2u * 4u);  // 32 lanes x 4 bytes contiguous = 4 sectors
  EXPECT_EQ(t.stats.spaces[0].sectors, 2 * sectors_per_warp + 8);  // storage buffers
  EXPECT_EQ(t.stats.spaces[0].bytes, 64u * 4u * 2u);
  for (uint32_t i = 0; i < 64; ++i) EXPECT_EQ(dst[i], i * stride);
}

INSTANTIATE_TEST_SUITE_P(Strides, StridedRead,
                         ::testing::Values(std::pair<uint32_t, uint64_t>{1, 4}, std::pair<uint32_t, uint64_t>{2, 8},
                                           std::pair<uint32_t, uint64_t>{8, 32}, std::pair<uint32_t, uint64_t>{16, 32}));

class SharedStride : public ::testing::TestWithParam<std::pair<uint32_t, uint64_t>> {};

TEST_P(SharedStride, ConflictsAsItsBanksCollide) {
  const auto [stride, conflicts_per_warp] = GetParam();
  std::vector<uint32_t> dst(64);
  Traced t = RunWithStatistics("bank_conflicts.comp", [&](ShaderRun& r) {
    r.SpecializeU32(0, stride);
    r.Bind(dst);
  });
  const trace::ListingRow store = RowOf(t, "@shared_store");
  EXPECT_EQ(store.counters.memory.wavefronts, 2 * (conflicts_per_warp + 1));
  EXPECT_EQ(store.counters.memory.bank_conflicts, 2 * conflicts_per_warp);
  EXPECT_EQ(RowOf(t, "@barrier").counters.barrier_arrivals, 2u);
  for (uint32_t i = 0; i < 64; ++i) EXPECT_EQ(dst[i], i);
}

INSTANTIATE_TEST_SUITE_P(Strides, SharedStride,
                         ::testing::Values(std::pair<uint32_t, uint64_t>{1, 0}, std::pair<uint32_t, uint64_t>{2, 1},
                                           std::pair<uint32_t, uint64_t>{4, 3}, std::pair<uint32_t, uint64_t>{32, 31},
                                           std::pair<uint32_t, uint64_t>{33, 0}));

TEST(Statistics, AtomicsOnOneAddressAreContended) {
  std::vector<uint32_t> counters(1 + 64);
  Traced t = RunWithStatistics("contended_atomic.comp", [&](ShaderRun& r) { r.Bind(counters); });
  const trace::ListingRow contended = RowOf(t, "@contended"), distinct = RowOf(t, "@distinct");
  EXPECT_EQ(contended.counters.memory.atomics, 2u);
  EXPECT_EQ(contended.counters.memory.atomic_lanes, 64u);
  EXPECT_EQ(contended.counters.memory.contended_atomic_lanes, 62u);  // 31 per warp wait for another
  EXPECT_EQ(contended.counters.memory.sectors, 2u);
  EXPECT_EQ(distinct.counters.memory.atomic_lanes, 16u);
  EXPECT_EQ(distinct.counters.memory.contended_atomic_lanes, 0u);
  EXPECT_EQ(distinct.counters.memory.sectors, 8u);  // 8 lanes 16 bytes apart: 4 sectors per warp
  EXPECT_EQ(counters[0], 64u);
}

TEST(Statistics, SwitchSplitsIntoEveryTarget) {
  std::vector<uint32_t> data(32);
  Traced t = RunWithStatistics("switch4.comp", [&](ShaderRun& r) { r.Bind(data); });
  EXPECT_EQ(t.stats.totals.divergences, 1u);
  EXPECT_EQ(t.stats.totals.divergent_paths, 4u);
  EXPECT_EQ(t.stats.totals.reconvergences, 1u);
  EXPECT_EQ(RowOf(t, "@after_switch").counters.reconvergences, 1u);
  EXPECT_DOUBLE_EQ(RowOf(t, "@after_switch").SimdEfficiency(32), 1.0);
}

TEST(Statistics, SameForAnyNumberOfThreads) {
  auto json_of = [](uint32_t threads) {
    std::vector<uint32_t> data(64 * 16);
    Traced t = RunWithStatistics("half_branch.comp", [&](ShaderRun& r) {
      r.Bind(data);
      r.groups = {16, 1, 1};
    }, threads);
    return trace::StatisticsJson(t.listing, {}, t.stats).dump();
  };
  const std::string one = json_of(1);
  EXPECT_EQ(one, json_of(2));
  EXPECT_EQ(one, json_of(4));
  EXPECT_EQ(one, json_of(1));
}

// The collector takes instruction events in batches (simt/observer.h); fed one by one it must
// count exactly the same.
class UnbatchedCollector : public trace::StatisticsCollector {
 public:
  using StatisticsCollector::StatisticsCollector;
  bool WantsInstructionBatches() const override { return false; }
};

TEST(Statistics, SameWithInstructionBatchesAsOneByOne) {
  auto json_of = [](bool batched) {
    std::vector<uint32_t> data(64 * 8);
    ShaderRun run;
    run.shader_dir = VKSIM_TRACE_TEST_SHADER_DIR;
    run.optimize = false;
    run.Bind(data);
    run.groups = {8, 1, 1};
    EXPECT_TRUE(run.Build("divergent_loop.comp")) << run.build_error;
    const uint32_t count = spirv_exec::InstructionCount(*run.program);
    trace::StatisticsCollector batches(count, run.warp_width);
    UnbatchedCollector single(count, run.warp_width);
    EXPECT_TRUE(batches.WantsInstructionBatches());
    run.observer = batched ? static_cast<simt::Observer*>(&batches) : &single;
    run.Dispatch();
    EXPECT_FALSE(run.result.fault) << run.result.fault.Describe();
    const trace::DispatchStatistics stats = batched ? batches.Result() : single.Result();
    EXPECT_EQ(stats.totals.executions, run.result.stats.warp_instructions);
    return trace::StatisticsJson(trace::ListProgram(*run.program), {}, stats).dump();
  };
  EXPECT_EQ(json_of(true), json_of(false));
}

TEST(Statistics, CostModelOfOneAccess) {
  uint64_t offsets[32];
  simt::MemoryAccess access{};
  access.kind = simt::MemoryAccessKind::kLoad;
  access.bytes_per_lane = 4;
  access.lanes = 0xffffffffu;
  access.offsets = std::span<const uint64_t>(offsets, 32);
  // Global: 32 lanes reading one 4-byte word each, 128 bytes apart: 32 sectors.
  access.space = simt::MemorySpace::kGlobal;
  for (uint32_t l = 0; l < 32; ++l) offsets[l] = l * 128;
  EXPECT_EQ(trace::CountAccess(access).sectors, 32u);
  for (uint32_t l = 0; l < 32; ++l) offsets[l] = 30 + l * 4;  // bytes 30..157: sectors 0..4
  EXPECT_EQ(trace::CountAccess(access).sectors, 5u);
  // Workgroup: every lane on the same word is a broadcast, no conflict.
  access.space = simt::MemorySpace::kWorkgroup;
  for (uint32_t l = 0; l < 32; ++l) offsets[l] = 64;
  EXPECT_EQ(trace::CountAccess(access).wavefronts, 1u);
  EXPECT_EQ(trace::CountAccess(access).bank_conflicts, 0u);
  // 8-byte lanes, contiguous: 64 words over 32 banks take 2 wavefronts, which is ideal.
  access.bytes_per_lane = 8;
  for (uint32_t l = 0; l < 32; ++l) offsets[l] = l * 8;
  EXPECT_EQ(trace::CountAccess(access).wavefronts, 2u);
  EXPECT_EQ(trace::CountAccess(access).bank_conflicts, 0u);
  // Out-of-bounds lanes move nothing.
  access.out_of_bounds = 0xffff0000u;
  EXPECT_EQ(trace::CountAccess(access).bytes, 16u * 8u);
  EXPECT_EQ(trace::CountAccess(access).out_of_bounds_lanes, 16u);
}

// The cost model against a plain reference (std::set of the units each lane touches) on random
// accesses: ordered and shuffled lanes, repeats, partial masks, and lanes so wide that the
// units outgrow CountAccess's inline buffer (512-byte lanes touch 16 sectors each).
TEST(Statistics, CostModelMatchesAReferenceOnRandomAccesses) {
  std::mt19937_64 random(16);
  uint64_t offsets[32];
  for (int round = 0; round < 2000; ++round) {
    simt::MemoryAccess access{};
    const simt::MemorySpace spaces[] = {simt::MemorySpace::kGlobal, simt::MemorySpace::kWorkgroup};
    access.space = spaces[random() % 2];
    access.kind = random() % 3 == 0 ? simt::MemoryAccessKind::kAtomic : simt::MemoryAccessKind::kLoad;
    const uint32_t sizes[] = {1, 4, 8, 16, 12, 512};
    access.bytes_per_lane = sizes[random() % 6];
    access.lanes = random() % 4 == 0 ? random() & 0xffffffffu : 0xffffffffu;
    const uint64_t stride = random() % 3 == 0 ? 0 : random() % 64;
    const bool shuffled = random() % 2 == 0;
    for (uint32_t l = 0; l < 32; ++l) offsets[l] = shuffled ? random() % 4096 : 100 + l * stride;
    access.offsets = std::span<const uint64_t>(offsets, 32);

    const uint64_t unit = access.space == simt::MemorySpace::kWorkgroup ? trace::kSharedBankBytes : trace::kSectorBytes;
    std::set<uint64_t> units, addresses;
    for (uint32_t l = 0; l < 32; ++l) {
      if (((access.lanes >> l) & 1) == 0) continue;
      addresses.insert(offsets[l]);
      for (uint64_t u = offsets[l] / unit; u <= (offsets[l] + access.bytes_per_lane - 1) / unit; ++u) units.insert(u);
    }
    const trace::MemoryCounters c = trace::CountAccess(access);
    const uint64_t lanes = static_cast<uint64_t>(std::popcount(access.lanes));
    SCOPED_TRACE("round " + std::to_string(round));
    if (access.space == simt::MemorySpace::kGlobal) {
      EXPECT_EQ(c.sectors, lanes == 0 ? 0u : units.size());
    } else if (lanes > 0) {
      std::map<uint64_t, uint64_t> per_bank;
      uint64_t most = 0;
      for (uint64_t word : units) most = std::max(most, ++per_bank[word % trace::kSharedBanks]);
      EXPECT_EQ(c.wavefronts, most);
      EXPECT_EQ(c.bank_conflicts, most - (units.size() + trace::kSharedBanks - 1) / trace::kSharedBanks);
    }
    if (access.kind == simt::MemoryAccessKind::kAtomic && lanes > 0) {
      EXPECT_EQ(c.contended_atomic_lanes, lanes - addresses.size());
    }
  }
}

}  // namespace
}  // namespace vksim::testing
