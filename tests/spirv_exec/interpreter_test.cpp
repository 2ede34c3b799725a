// End-to-end tests of the SPIR-V SIMT interpreter (no Vulkan): control flow under divergence,
// barriers and shared memory, atomics, subgroups, builtins, robust access and the watchdog.
// Each runs over several warp widths and with and without the SPIR-V optimizer, and once on the
// PTX path (translated by spirv_to_ptx/, run by ptx_exec/, warps of 32: issue 15's dual-path
// rule for every test shader); expected values come from plain CPU loops here.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <tuple>

#include "tests/support/ptx_shader_run.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

struct Config {
  uint32_t warp_width;
  bool optimize;
  bool ptx = false;  // translate to PTX and run on the PTX executor
};

class Interpreter : public ::testing::TestWithParam<Config> {
 protected:
  ShaderRun NewRun() {
    ShaderRun run;
    run.shader_dir = VKSIM_TEST_SHADER_DIR;
    run.warp_width = GetParam().warp_width;
    run.optimize = GetParam().optimize;
    return run;
  }
  // Runs `shader` on the executor the parameter names.
  static bool Run(ShaderRun& run, const std::string& shader) {
    return GetParam().ptx ? RunOnPtx(run, shader) : run.Run(shader);
  }
};

int CollatzSteps(int x) {
  int steps = 0;
  while (x != 1) {
    if (steps > 1000) return -1;
    x = (x % 2 == 0) ? x / 2 : 3 * x + 1;
    ++steps;
  }
  return steps;
}

int DivergentReference(uint32_t i) {
  int acc = 0;
  for (int k = 0; k < static_cast<int>(i % 37); ++k) {
    switch (k % 4) {
      case 0: acc += k; break;
      case 1:
        if (k > 20) break;
        acc -= 1;
        continue;
      case 2: acc ^= k; break;
      default:
        for (int j = 0; j < k; ++j) {
          if (j == 5) break;
          acc += j;
        }
    }
    if (acc > 100000) break;
  }
  return acc * 1000 + CollatzSteps(static_cast<int>(i) + 1);
}

TEST_P(Interpreter, DivergentLoopsReconvergeWithPerLaneResults) {
  const uint32_t n = 1000;  // not a multiple of the workgroup: the last lanes return early
  std::vector<int32_t> out(n + 64, -7);
  ShaderRun run = NewRun();
  run.Bind(out);
  run.Push(n);
  run.groups = {(n + 63) / 64, 1, 1};
  ASSERT_TRUE(Run(run, "divergent_loops.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t i = 0; i < n; ++i) ASSERT_EQ(out[i], DivergentReference(i)) << "invocation " << i;
  for (uint32_t i = n; i < out.size(); ++i) EXPECT_EQ(out[i], -7);
}

TEST_P(Interpreter, SharedMemoryTreeReductionWithBarriers) {
  for (uint32_t group : {64u, 256u, 1024u}) {
    const uint32_t groups = 37;
    std::vector<uint32_t> in(group * groups - 5);
    std::iota(in.begin(), in.end(), 1u);
    std::vector<uint32_t> out(1 + groups, 0);
    ShaderRun run = NewRun();
    run.SpecializeU32(0, group);
    run.Bind(in);
    run.Bind(out);
    run.groups = {groups, 1, 1};
    ASSERT_TRUE(Run(run, "shared_reduction.comp")) << run.build_error;
    ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
    uint64_t total = 0;
    for (uint32_t g = 0; g < groups; ++g) {
      uint32_t expect = 0;
      for (uint32_t k = g * group; k < std::min<uint32_t>((g + 1) * group, static_cast<uint32_t>(in.size())); ++k) expect += in[k];
      EXPECT_EQ(out[1 + g], expect) << "group size " << group << " workgroup " << g;
      total += expect;
    }
    EXPECT_EQ(out[0], static_cast<uint32_t>(total));
  }
}

TEST_P(Interpreter, HistogramWithSharedAndBufferAtomics) {
  const uint32_t n = 128 * 50 + 17;
  std::vector<uint32_t> in(n);
  for (uint32_t i = 0; i < n; ++i) in[i] = (i * 2654435761u) % 1000u;
  std::vector<uint32_t> bins(66, 0);
  bins[64] = 0x7fffffff;
  bins[65] = static_cast<uint32_t>(-0x7fffffff);
  ShaderRun run = NewRun();
  run.threads = 2;  // workgroups on two host threads share the buffer atomics
  run.Bind(in);
  run.Bind(bins);
  run.groups = {(n + 127) / 128, 1, 1};
  ASSERT_TRUE(Run(run, "histogram.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  std::vector<uint32_t> expect(64, 0);
  int smallest = 0x7fffffff, largest = -0x7fffffff;
  for (uint32_t v : in) {
    ++expect[v % 64];
    smallest = std::min(smallest, static_cast<int>(v) - 500);
    largest = std::max(largest, static_cast<int>(v) - 500);
  }
  for (uint32_t b = 0; b < 64; ++b) EXPECT_EQ(bins[b], expect[b]) << "bin " << b;
  EXPECT_EQ(static_cast<int32_t>(bins[64]), smallest);
  EXPECT_EQ(static_cast<int32_t>(bins[65]), largest);
}

TEST_P(Interpreter, SubgroupOperationsSeeExactlyTheActiveLanes) {
  const uint32_t invocations = 128;
  std::vector<uint32_t> out(invocations * 8, 0);
  ShaderRun run = NewRun();
  run.Bind(out);
  run.groups = {invocations / 64, 1, 1};
  ASSERT_TRUE(Run(run, "subgroup_ops.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  const uint32_t w = run.warp_width;
  for (uint32_t i = 0; i < invocations; ++i) {
    const uint32_t lane = i % w, first = i - lane;
    uint32_t sum = 0, prefix = 0, thirds = 0, odd_max = 0;
    for (uint32_t k = first; k < first + w; ++k) {
      sum += k;
      if (k < i) prefix += k;
      if (k % 3 == 0) ++thirds;
      if ((k - first) % 2 == 1) odd_max = std::max(odd_max, k);
    }
    const uint32_t* d = &out[i * 8];
    EXPECT_EQ(d[0], sum) << i;
    EXPECT_EQ(d[1], lane + 1) << i;
    EXPECT_EQ(d[2], prefix) << i;
    EXPECT_EQ(d[3], thirds) << i;
    EXPECT_EQ(d[4], i ^ 1u) << i;
    EXPECT_EQ(d[5], w) << i;
    if (lane % 2 == 1) {
      EXPECT_EQ(d[6], odd_max) << i;
      EXPECT_EQ(d[7], 1u) << i;  // all odd lanes have i > 0
    } else {
      EXPECT_EQ(d[6], lane == 0 ? 1u : 0u) << i;  // elected: the lowest even lane
      EXPECT_EQ(d[7], first) << i;
    }
  }
}

TEST_P(Interpreter, BuiltinIdsFor3DWorkgroupsAndGrid) {
  const simt::Dim3 groups{3, 2, 2};
  const uint32_t nx = 4 * 3, ny = 3 * 2, nz = 5 * 2;
  std::vector<uint32_t> out(nx * ny * nz * 4, 0xffffffffu);
  ShaderRun run = NewRun();
  run.Bind(out);
  run.groups = groups;
  ASSERT_TRUE(Run(run, "builtins_3d.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t z = 0; z < nz; ++z) {
    for (uint32_t y = 0; y < ny; ++y) {
      for (uint32_t x = 0; x < nx; ++x) {
        const uint32_t* d = &out[((z * ny + y) * nx + x) * 4];
        const uint32_t local = ((z % 5) * 3 + (y % 3)) * 4 + (x % 4);
        const uint32_t group = (x / 4) + 10 * (y / 3) + 100 * (z / 5);
        EXPECT_EQ(d[0], x);
        EXPECT_EQ(d[1], y);
        EXPECT_EQ(d[2], z);
        EXPECT_EQ(d[3], local + 1000 * group);
      }
    }
  }
}

TEST_P(Interpreter, OutOfBoundsLoadsReadZeroAndStoresAreDropped) {
  // The shader's buffer is a window inside a larger allocation: guard words on both sides
  // must survive.
  std::vector<uint32_t> memory(16 + 64 + 16, 0x5a5a5a5au);
  for (uint32_t i = 0; i < 64; ++i) memory[16 + i] = i * 10;
  ShaderRun run = NewRun();
  run.buffers.emplace_back(reinterpret_cast<std::byte*>(memory.data() + 16), 64 * sizeof(uint32_t));
  run.Push(uint32_t{48});  // invocations 16..31 read and write past the end
  run.groups = {1, 1, 1};    // one workgroup: no ordering between workgroups to depend on
  ASSERT_TRUE(Run(run, "out_of_bounds.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t i = 0; i < 16; ++i) EXPECT_EQ(memory[i], 0x5a5a5a5au) << "guard before";
  for (uint32_t i = 80; i < memory.size(); ++i) EXPECT_EQ(memory[i], 0x5a5a5a5au) << "guard after";
  const uint32_t* data = memory.data() + 16;
  for (uint32_t i = 0; i < 16; ++i) EXPECT_EQ(data[i], (i + 48) * 10 + 1) << i;  // in bounds
  for (uint32_t i = 16; i < 32; ++i) EXPECT_EQ(data[i], 1u) << i;                 // read zero
  for (uint32_t i = 32; i < 48; ++i) EXPECT_EQ(data[i], i * 10) << i;             // untouched
  for (uint32_t i = 48; i < 64; ++i) EXPECT_EQ(data[i], 0xdeadbeefu) << i;        // stored
}

TEST_P(Interpreter, OutOfBoundsFaultsWhenAskedTo) {
  std::vector<uint32_t> data(64, 0);
  ShaderRun run = NewRun();
  run.Bind(data);
  run.Push(uint32_t{48});
  run.fault_on_out_of_bounds = true;
  ASSERT_TRUE(Run(run, "out_of_bounds.comp")) << run.build_error;
  ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kOutOfBoundsAccess);
  const std::string report = run.result.fault.Describe();
  EXPECT_NE(report.find("out_of_bounds.comp"), std::string::npos) << report;
  EXPECT_NE(report.find("outside its binding"), std::string::npos) << report;
  // The first invocation outside is number 16, whatever the warp width.
  EXPECT_EQ(run.result.fault.warp * run.warp_width + run.result.fault.lane, 16u) << report;
}

TEST_P(Interpreter, EndlessLoopHitsTheInstructionBudget) {
  std::vector<uint32_t> data(64, 0);
  ShaderRun run = NewRun();
  run.Bind(data);
  run.budget = 200000;
  ASSERT_TRUE(Run(run, "endless_loop.comp")) << run.build_error;
  ASSERT_EQ(run.result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded);
  const std::string report = run.result.fault.Describe();
  EXPECT_NE(report.find("endless_loop.comp"), std::string::npos) << report;
  EXPECT_NE(report.find("instruction budget"), std::string::npos) << report;
}

TEST_P(Interpreter, FloatMathVectorsMatricesAndStructLoads) {
  const uint32_t n = 64;
  std::vector<float> items(n * 4);
  for (uint32_t i = 0; i < n; ++i) {
    items[i * 4 + 0] = 0.25f * static_cast<float>(i) - 3.0f;
    items[i * 4 + 1] = 1.5f - 0.125f * static_cast<float>(i);
    items[i * 4 + 2] = 0.0625f * static_cast<float>(i * i % 17);
    items[i * 4 + 3] = 0.5f + static_cast<float>(i % 3);
  }
  std::vector<float> out(n * 4, -1.0f);
  ShaderRun run = NewRun();
  run.Bind(out);
  run.Bind(items);
  run.groups = {n / 16, 1, 1};
  ASSERT_TRUE(Run(run, "math_mix.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t i = 0; i < n; ++i) {
    const float x = items[i * 4], y = items[i * 4 + 1], z = items[i * 4 + 2], wgt = items[i * 4 + 3];
    // Columns (1,2,0), (0,1,0.5), (3,0,1).
    const float px = x + 3.0f * z, py = 2.0f * x + y, pz = 0.5f * y + z;
    const float len = std::sqrt(px * px + py * py + pz * pz);
    const float cx = py, cy = -px;  // cross(p, (0,0,1)) = (py, -px, 0)
    EXPECT_NEAR(out[i * 4 + 0], cx * cx + cy * cy, 1e-4f * (1 + cx * cx + cy * cy)) << i;
    EXPECT_NEAR(out[i * 4 + 1], len * wgt, 1e-5f * (1 + len * wgt)) << i;
    EXPECT_FLOAT_EQ(out[i * 4 + 2], std::floor(px) + (py - std::floor(py))) << i;
    EXPECT_EQ(out[i * 4 + 3], static_cast<float>(static_cast<int>(pz * 4.0f))) << i;
  }
}

// A device address map over a list of host allocations (what the ICD keeps per device).
class TestAddressMap : public simt::DeviceAddressMap {
 public:
  void Add(void* data, size_t bytes) { views_.push_back({static_cast<std::byte*>(data), bytes}); }
  simt::BufferView Find(uint64_t address) const override {
    for (const simt::BufferView& v : views_) {
      const auto begin = reinterpret_cast<uint64_t>(v.data);
      if (address >= begin && address < begin + v.size) return v;
    }
    return {};
  }

 private:
  std::vector<simt::BufferView> views_;
};

TEST_P(Interpreter, BufferDeviceAddressesAreFollowedAndBoundsChecked) {
  struct Node {
    uint64_t next;
    uint32_t value, pad;
  };
  std::vector<Node> nodes(4);
  for (uint32_t k = 0; k < 4; ++k) {
    nodes[k].value = 10u << k;
    nodes[k].next = k + 1 < 4 ? reinterpret_cast<uint64_t>(&nodes[k + 1]) : 0;
  }
  std::vector<uint32_t> values(32), guard_after(8, 0x5a5a5a5au), out(32, 7);
  std::iota(values.begin(), values.end(), 0u);
  TestAddressMap map;
  map.Add(nodes.data(), nodes.size() * sizeof(Node));
  map.Add(values.data(), values.size() * 4);
  struct Push {
    uint64_t head, values, past_end;
  } push{reinterpret_cast<uint64_t>(nodes.data()), reinterpret_cast<uint64_t>(values.data()),
         reinterpret_cast<uint64_t>(values.data() + values.size()) + 4096};
  ShaderRun run = NewRun();
  run.Bind(out);
  run.Push(push);
  run.addresses = &map;
  ASSERT_TRUE(Run(run, "device_address.comp")) << run.build_error;
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t i = 0; i < 32; ++i) {
    uint32_t sum = 0;
    for (uint32_t k = 0; k < i % 5 && k < 4; ++k) sum += 10u << k;
    EXPECT_EQ(values[i], i + sum) << i;
    EXPECT_EQ(out[i], 1u) << i;  // the store past the end was dropped, the load read zero
  }
  for (uint32_t g : guard_after) EXPECT_EQ(g, 0x5a5a5a5au);
}

INSTANTIATE_TEST_SUITE_P(WarpWidths, Interpreter,
                         ::testing::Values(Config{32, true}, Config{32, false}, Config{4, true}, Config{8, false},
                                           Config{16, true}, Config{64, true}, Config{64, false},
                                           Config{32, false, true}),
                         [](const ::testing::TestParamInfo<Config>& param_info) {
                           if (param_info.param.ptx) return "W" + std::to_string(param_info.param.warp_width) + "_ptx";
                           return "W" + std::to_string(param_info.param.warp_width) + (param_info.param.optimize ? "_opt" : "_noopt");
                         });

}  // namespace
}  // namespace vksim::testing
