// Dynamic instruction pairs (issue 17): which two instructions a warp runs one after the other,
// counted on vksim-bench's compute workloads (its shaders, at quick sizes, one host thread), so
// that superinstructions are chosen from measurements rather than guesses. An observer sees every
// instruction a warp runs (simt/observer.h); consecutive ones within one warp run form a pair,
// named by their SPIR-V opcodes, and marked "adjacent" when the second is the next instruction
// of the program (a fusion candidate: a branch to another block breaks adjacency). Prints, per
// workload and summed over all of them, the pairs that make up most of the warp instructions.
//   build/bench/micro/vksim-pair-count [--top N] [--markdown]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "spirv_exec/grammar_tables.h"
#include "spirv_exec/introspection.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

struct PairKey {
  uint32_t first = 0, second = 0;  // SPIR-V opcodes
  bool adjacent = false;
  bool operator<(const PairKey& o) const {
    return std::tie(first, second, adjacent) < std::tie(o.first, o.second, o.adjacent);
  }
};

using PairCounts = std::map<PairKey, uint64_t>;

// Counts pairs on one host thread (the runs below use threads = 1, so no locking).
class PairCounter final : public simt::Observer {
 public:
  explicit PairCounter(const spirv_exec::Program& program) {
    const spirv_exec::ProgramDescription description = spirv_exec::DescribeProgram(program);
    for (const auto& instruction : description.instructions) opcodes_.push_back(instruction.opcode);
  }
  void OnWarpResume(const simt::WarpId&) override { previous_ = kNone; }
  void OnInstruction(const simt::WarpId&, uint32_t instruction, simt::LaneMask) override {
    ++instructions_;
    if (previous_ != kNone) {
      ++pairs_[PairKey{opcodes_[previous_], opcodes_[instruction], instruction == previous_ + 1}];
    }
    previous_ = instruction;
  }
  void OnMemoryAccess(const simt::WarpId&, uint32_t, const simt::MemoryAccess&) override {}
  void OnBarrier(const simt::WarpId&, uint32_t) override {}
  void OnDivergence(const simt::WarpId&, uint32_t, simt::LaneMask, std::span<const simt::LaneMask>) override {}
  void OnReconvergence(const simt::WarpId&, uint32_t, simt::LaneMask) override {}

  const PairCounts& pairs() const { return pairs_; }
  uint64_t instructions() const { return instructions_; }

 private:
  static constexpr uint32_t kNone = ~0u;
  std::vector<uint32_t> opcodes_;
  uint32_t previous_ = kNone;
  uint64_t instructions_ = 0;
  PairCounts pairs_;
};

std::string Name(uint32_t opcode) {
  const auto* info = spirv_exec::grammar::FindInstruction(opcode);
  return info != nullptr ? std::string(info->name).substr(2) : std::to_string(opcode);
}

struct Workload {
  std::string name;
  PairCounts pairs;
  uint64_t instructions = 0;
};

void Print(const Workload& w, size_t top, bool markdown) {
  std::vector<std::pair<uint64_t, PairKey>> sorted;
  for (const auto& [key, count] : w.pairs) sorted.push_back({count, key});
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (markdown) {
    std::printf("\n%s (%llu warp instructions)\n\n| pair | adjacent | count | share |\n| --- | --- | ---: | ---: |\n",
                w.name.c_str(), static_cast<unsigned long long>(w.instructions));
  } else {
    std::printf("\n%s: %llu warp instructions\n", w.name.c_str(), static_cast<unsigned long long>(w.instructions));
  }
  for (size_t i = 0; i < sorted.size() && i < top; ++i) {
    const auto& [count, key] = sorted[i];
    const double share = 100.0 * static_cast<double>(count) / static_cast<double>(w.instructions);
    const std::string pair = Name(key.first) + " -> " + Name(key.second);
    if (markdown) {
      std::printf("| %s | %s | %llu | %.1f %% |\n", pair.c_str(), key.adjacent ? "yes" : "no",
                  static_cast<unsigned long long>(count), share);
    } else {
      std::printf("  %-44s %-8s %12llu %6.1f %%\n", pair.c_str(), key.adjacent ? "adjacent" : "branch",
                  static_cast<unsigned long long>(count), share);
    }
  }
}

bool Count(ShaderRun& run, const char* shader, const char* name, std::vector<Workload>& out) {
  run.shader_dir = VKSIM_BENCH_SHADER_DIR;
  run.threads = 1;
  if (!run.Build(shader)) {
    std::fprintf(stderr, "%s: %s\n", shader, run.build_error.c_str());
    return false;
  }
  PairCounter counter(*run.program);
  run.observer = &counter;
  run.Dispatch();
  if (run.result.fault) {
    std::fprintf(stderr, "%s: %s\n", shader, run.result.fault.Describe().c_str());
    return false;
  }
  out.push_back(Workload{name, counter.pairs(), counter.instructions()});
  return true;
}

int Main(int argc, char** argv) {
  size_t top = 12;
  bool markdown = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0) markdown = true;
    else if (std::strcmp(argv[i], "--top") == 0 && i + 1 < argc) top = std::strtoul(argv[++i], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: %s [--top N] [--markdown]\n", argv[0]);
      return 2;
    }
  }
  std::vector<Workload> workloads;
  bool ok = true;
  const uint32_t n = 1u << 20;  // vksim-bench's quick sizes
  {
    std::vector<int32_t> a(n, 1), b(n, 2);
    ShaderRun run;
    run.Bind(a);
    run.Bind(b);
    run.Push(n);
    run.groups = {n / 256, 1, 1};
    ok &= Count(run, "vector_add.comp", "vector_add", workloads);
  }
  {
    std::vector<float> x(n, 1.0f), y(n, 2.0f);
    struct { float alpha; uint32_t count; } params{1.5f, n};
    ShaderRun run;
    run.Bind(x);
    run.Bind(y);
    run.Push(params);
    run.groups = {n / 256, 1, 1};
    ok &= Count(run, "saxpy.comp", "saxpy", workloads);
  }
  {
    const uint32_t m = 128;
    std::vector<float> a(m * m, 1.0f), b(m * m, 0.5f), c(m * m);
    ShaderRun run;
    run.Bind(a);
    run.Bind(b);
    run.Bind(c);
    run.Push(m);
    run.groups = {m / 16, m / 16, 1};
    ok &= Count(run, "matmul_tiled.comp", "matmul_tiled", workloads);
  }
  {
    const uint32_t size = 256;
    struct { uint32_t width, height, max_iterations; float x_origin, y_origin, step; } params{
        size, size, 256, -2.0f, -1.5f, 3.0f / static_cast<float>(size)};
    std::vector<uint32_t> out(size * size);
    ShaderRun run;
    run.Bind(out);
    run.Push(params);
    run.groups = {size / 16, size / 16, 1};
    ok &= Count(run, "mandelbrot.comp", "mandelbrot", workloads);
  }
  for (const char* reduce : {"reduce_shared", "reduce_subgroup"}) {
    std::vector<uint32_t> values(n, 3), total(1, 0);
    ShaderRun run;
    run.Bind(values);
    run.Bind(total);
    run.Push(n);
    run.groups = {n / 256, 1, 1};
    ok &= Count(run, (std::string(reduce) + ".comp").c_str(), reduce, workloads);
  }
  {
    const uint32_t groups = 1u << 16;
    std::vector<uint32_t> words(groups, 0);
    ShaderRun run;
    run.Bind(words);
    run.Push(groups);
    run.groups = {256, groups / 256, 1};
    ok &= Count(run, "large_grid.comp", "large_grid", workloads);
  }
  Workload all{"all workloads (each workload's pairs weighted by its own instruction count)"};
  for (const Workload& w : workloads) {
    Print(w, top, markdown);
    for (const auto& [key, count] : w.pairs) all.pairs[key] += count;
    all.instructions += w.instructions;
  }
  Print(all, top * 2, markdown);
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace vksim::testing

int main(int argc, char** argv) { return vksim::testing::Main(argc, argv); }
