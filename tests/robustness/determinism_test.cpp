// Determinism (issue 7, item 7): a shader without data races writes bit-identical outputs on
// every run, whatever the number of host worker threads (1, 2, 8) and, when the shader does not
// read the subgroup size, whatever the warp width. Runs through the executor API with an
// explicit MachineConfig per run, so one process covers every machine shape; buffers are
// compared byte for byte against the first run (warp 32, one thread).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

struct Shape {
  uint32_t warp_width;
  uint32_t threads;
};

std::string Name(const Shape& s) {
  return "warp " + std::to_string(s.warp_width) + ", " + std::to_string(s.threads) + " threads";
}

// Sets up one run (buffers, push constants, groups) and returns the bytes it wrote.
using Workload = std::function<std::vector<uint8_t>(ShaderRun&)>;

std::vector<uint8_t> RunOnce(const Shape& shape, bool optimize, const Workload& workload) {
  ShaderRun run;
  run.shader_dir = VKSIM_ROBUSTNESS_EXEC_SHADER_DIR;
  run.warp_width = shape.warp_width;
  run.threads = shape.threads;
  run.optimize = optimize;
  std::vector<uint8_t> out = workload(run);
  return out;
}

template <typename T>
std::vector<uint8_t> Bytes(const std::vector<T>& v) {
  std::vector<uint8_t> b(v.size() * sizeof(T));
  std::memcpy(b.data(), v.data(), b.size());
  return b;
}

// Runs `shader` on every shape (twice each) and expects the first run's bytes every time.
void ExpectDeterministic(const std::string& shader, const std::vector<Shape>& shapes,
                         const Workload& workload) {
  for (bool optimize : {true, false}) {
    const std::vector<uint8_t> reference = RunOnce(shapes.front(), optimize, workload);
    ASSERT_FALSE(reference.empty()) << shader;
    for (const Shape& shape : shapes) {
      for (int repeat = 0; repeat < 2; ++repeat) {
        const std::vector<uint8_t> out = RunOnce(shape, optimize, workload);
        ASSERT_EQ(out.size(), reference.size());
        size_t first_difference = 0;
        while (first_difference < out.size() && out[first_difference] == reference[first_difference]) {
          ++first_difference;
        }
        EXPECT_EQ(first_difference, out.size())
            << shader << " on " << Name(shape) << (optimize ? "" : " (unoptimized)")
            << ", repeat " << repeat << ": first differing byte " << first_difference;
      }
    }
  }
}

const std::vector<Shape> kAllShapes = {{32, 1}, {32, 2}, {32, 8}, {4, 1},  {4, 8},
                                       {8, 2},  {16, 8}, {64, 1}, {64, 2}, {64, 8}};

// Fails the run (and returns nothing) when the dispatch did not build or faulted.
bool Dispatch(ShaderRun& run, const std::string& shader) {
  EXPECT_TRUE(run.Run(shader)) << run.build_error;
  EXPECT_FALSE(run.result.fault) << run.result.fault.Describe();
  return !run.build_error.empty() ? false : !run.result.fault;
}

TEST(Determinism, DivergentLoopsAcrossThreadsAndWarpWidths) {
  ExpectDeterministic("divergent_loops.comp", kAllShapes, [](ShaderRun& run) {
    const uint32_t n = 5000;
    std::vector<int32_t> out(n + 64, -7);
    run.Bind(out);
    run.Push(n);
    run.groups = {(n + 63) / 64, 1, 1};
    return Dispatch(run, "divergent_loops.comp") ? Bytes(out) : std::vector<uint8_t>{};
  });
}

TEST(Determinism, FloatMathAcrossThreadsAndWarpWidths) {
  ExpectDeterministic("math_mix.comp", kAllShapes, [](ShaderRun& run) {
    const uint32_t n = 16 * 512;
    std::vector<float> items(n * 4);
    for (uint32_t i = 0; i < n * 4; ++i) items[i] = std::sin(0.37f * static_cast<float>(i)) * 100.0f;
    std::vector<float> out(n * 4, -1.0f);
    run.Bind(out);
    run.Bind(items);
    run.groups = {n / 16, 1, 1};
    return Dispatch(run, "math_mix.comp") ? Bytes(out) : std::vector<uint8_t>{};
  });
}

TEST(Determinism, SharedMemoryReductionWithBarriers) {
  ExpectDeterministic("shared_reduction.comp", kAllShapes, [](ShaderRun& run) {
    const uint32_t group = 256, groups = 301;
    std::vector<uint32_t> in(group * groups - 5);
    std::iota(in.begin(), in.end(), 7u);
    std::vector<uint32_t> out(1 + groups, 0);
    run.SpecializeU32(0, group);
    run.Bind(in);
    run.Bind(out);
    run.groups = {groups, 1, 1};
    return Dispatch(run, "shared_reduction.comp") ? Bytes(out) : std::vector<uint8_t>{};
  });
}

TEST(Determinism, CommutativeAtomicsFromManyThreads) {
  // Integer atomic adds, mins and maxes commute: the final values do not depend on the order.
  ExpectDeterministic("histogram.comp", kAllShapes, [](ShaderRun& run) {
    const uint32_t n = 128 * 400 + 17;
    std::vector<uint32_t> in(n);
    for (uint32_t i = 0; i < n; ++i) in[i] = (i * 2654435761u) % 1000u;
    std::vector<uint32_t> bins(66, 0);
    bins[64] = 0x7fffffff;
    bins[65] = static_cast<uint32_t>(-0x7fffffff);
    run.Bind(in);
    run.Bind(bins);
    run.groups = {(n + 127) / 128, 1, 1};
    return Dispatch(run, "histogram.comp") ? Bytes(bins) : std::vector<uint8_t>{};
  });
}

TEST(Determinism, SubgroupOperationsAcrossThreadsAtEachWarpWidth) {
  // The results depend on the subgroup size by design: compare only across threads.
  for (uint32_t warp : {4u, 16u, 32u, 64u}) {
    ExpectDeterministic("subgroup_ops.comp", {{warp, 1}, {warp, 2}, {warp, 8}}, [](ShaderRun& run) {
      const uint32_t invocations = 64 * 64;
      std::vector<uint32_t> out(invocations * 8, 0);
      run.Bind(out);
      run.groups = {invocations / 64, 1, 1};
      return Dispatch(run, "subgroup_ops.comp") ? Bytes(out) : std::vector<uint8_t>{};
    });
  }
}

}  // namespace
}  // namespace vksim::testing
