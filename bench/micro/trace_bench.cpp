// The cost of observing (issue 16's benchmark rule): the same dispatch unobserved and with the
// trace library's statistics collector attached, side by side in one process, so that
// "tracing off costs nothing measurable" and "statistics on cost at most 3x" can be read off
// one run. The ratio of each pair is the figure docs/performance.md reports.
//   build/bench/micro/vksim-trace-bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <vector>

#include "spirv_exec/introspection.h"
#include "tests/support/shader_runner.h"
#include "trace/statistics.h"

namespace vksim::testing {
namespace {

// state.range(0): 0 unobserved, 1 statistics on.
void RunObserved(benchmark::State& state, ShaderRun& run, const char* shader) {
  if (!run.Build(shader)) {
    state.SkipWithError(run.build_error.c_str());
    return;
  }
  const bool observed = state.range(0) != 0;
  for (auto _ : state) {
    trace::StatisticsCollector statistics(spirv_exec::InstructionCount(*run.program), run.warp_width);
    run.observer = observed ? &statistics : nullptr;
    run.Dispatch();
    if (run.result.fault) {
      state.SkipWithError(run.result.fault.Describe().c_str());
      return;
    }
    if (observed) benchmark::DoNotOptimize(statistics.Result().totals.executions);
  }
  state.counters["warp_instr/s"] = benchmark::Counter(
      static_cast<double>(run.result.stats.warp_instructions) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.SetLabel(observed ? "statistics" : "unobserved");
}

void BM_TraceVectorAdd(benchmark::State& state) {
  const uint32_t n = 1 << 22;
  std::vector<int32_t> a(n, 1), b(n, 2);
  ShaderRun run;
  run.shader_dir = VKSIM_BENCH_SHADER_DIR;
  run.threads = 1;
  run.Bind(a);
  run.Bind(b);
  run.groups = {(n + 255) / 256, 1, 1};
  RunObserved(state, run, "vecadd.comp");
}
BENCHMARK(BM_TraceVectorAdd)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraceMandelbrot(benchmark::State& state) {
  std::vector<uint32_t> out(512 * 512);
  ShaderRun run;
  run.shader_dir = VKSIM_BENCH_SHADER_DIR;
  run.threads = 1;
  run.Bind(out);
  run.groups = {32, 32, 1};
  RunObserved(state, run, "mandelbrot.comp");
}
BENCHMARK(BM_TraceMandelbrot)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraceMatmulTiled(benchmark::State& state) {
  const uint32_t n = 256;
  std::vector<float> a(n * n, 1.0f), b(n * n, 0.5f), c(n * n);
  ShaderRun run;
  run.shader_dir = VKSIM_BENCH_SHADER_DIR;
  run.threads = 1;
  run.Bind(a);
  run.Bind(b);
  run.Bind(c);
  run.Push(n);
  run.groups = {n / 16, n / 16, 1};
  RunObserved(state, run, "matmul_tiled.comp");
}
BENCHMARK(BM_TraceMatmulTiled)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace vksim::testing

BENCHMARK_MAIN();
