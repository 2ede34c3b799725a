// Microbenchmarks of the interpreter's hot paths (Google Benchmark), run on the executor
// directly so they measure the SIMT machine without the Vulkan layer. Each reports warp
// instructions and lane operations per second next to the time.
//   build/bench/micro/vksim-micro-bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

ShaderRun NewRun(uint32_t threads) {
  ShaderRun run;
  run.shader_dir = VKSIM_BENCH_SHADER_DIR;
  run.threads = threads;
  return run;
}

void Report(benchmark::State& state, const ShaderRun& run, uint64_t warp_instructions, uint64_t lane_instructions) {
  const double iterations = static_cast<double>(state.iterations());
  state.counters["warp_instr/s"] = benchmark::Counter(static_cast<double>(warp_instructions) * iterations, benchmark::Counter::kIsRate);
  state.counters["lane_ops/s"] = benchmark::Counter(static_cast<double>(lane_instructions) * iterations, benchmark::Counter::kIsRate);
  (void)run;
}

void RunLoop(benchmark::State& state, ShaderRun& run, const char* shader) {
  if (!run.Build(shader)) {
    state.SkipWithError(run.build_error.c_str());
    return;
  }
  for (auto _ : state) {
    run.Dispatch();
    if (run.result.fault) {
      state.SkipWithError(run.result.fault.Describe().c_str());
      return;
    }
  }
  Report(state, run, run.result.stats.warp_instructions, run.result.stats.lane_instructions);
}

void BM_VectorAdd(benchmark::State& state) {
  const uint32_t n = static_cast<uint32_t>(state.range(0));
  std::vector<int32_t> a(n, 1), b(n, 2);
  ShaderRun run = NewRun(static_cast<uint32_t>(state.range(1)));
  run.Bind(a);
  run.Bind(b);
  run.groups = {(n + 255) / 256, 1, 1};
  RunLoop(state, run, "vecadd.comp");
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * n * 12);
}
BENCHMARK(BM_VectorAdd)->Args({1 << 24, 1})->Args({1 << 24, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Saxpy(benchmark::State& state) {
  const uint32_t n = static_cast<uint32_t>(state.range(0));
  std::vector<float> y(n, 1.0f), x(n, 2.0f);
  ShaderRun run = NewRun(static_cast<uint32_t>(state.range(1)));
  run.Bind(y);
  run.Bind(x);
  run.Push(2.5f);
  run.groups = {(n + 255) / 256, 1, 1};
  RunLoop(state, run, "saxpy.comp");
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * n * 12);
}
BENCHMARK(BM_Saxpy)->Args({1 << 24, 1})->Args({1 << 24, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Mandelbrot(benchmark::State& state) {
  std::vector<uint32_t> out(1024 * 1024);
  ShaderRun run = NewRun(static_cast<uint32_t>(state.range(0)));
  run.Bind(out);
  run.groups = {64, 64, 1};
  RunLoop(state, run, "mandelbrot.comp");
}
BENCHMARK(BM_Mandelbrot)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MatmulTiled(benchmark::State& state) {
  const uint32_t n = static_cast<uint32_t>(state.range(0));
  std::vector<float> a(n * n, 1.0f), b(n * n, 0.5f), c(n * n);
  ShaderRun run = NewRun(static_cast<uint32_t>(state.range(1)));
  run.Bind(a);
  run.Bind(b);
  run.Bind(c);
  run.Push(n);
  run.groups = {n / 16, n / 16, 1};
  RunLoop(state, run, "matmul_tiled.comp");
}
BENCHMARK(BM_MatmulTiled)->Args({512, 1})->Args({512, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SubgroupReduce(benchmark::State& state) {
  const uint32_t n = static_cast<uint32_t>(state.range(0));
  std::vector<uint32_t> in(n, 1), out(1);
  ShaderRun run = NewRun(static_cast<uint32_t>(state.range(1)));
  run.Bind(in);
  run.Bind(out);
  run.groups = {(n + 255) / 256, 1, 1};
  RunLoop(state, run, "reduce_subgroup.comp");
}
BENCHMARK(BM_SubgroupReduce)->Args({1 << 24, 1})->Args({1 << 24, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// Pipeline creation: decode (with and without the SPIR-V optimizer) of a shader with loops,
// barriers and shared memory.
void BM_BuildProgram(benchmark::State& state) {
  ShaderRun run = NewRun(1);
  run.optimize = state.range(0) != 0;
  for (auto _ : state) {
    if (!run.Build("matmul_tiled.comp")) {
      state.SkipWithError(run.build_error.c_str());
      return;
    }
  }
}
BENCHMARK(BM_BuildProgram)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace vksim::testing

BENCHMARK_MAIN();
