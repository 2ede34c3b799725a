// The register file per warp with slots shared by liveness (simt/register_allocation.h) against
// one slot per value, for every shader the repository compiles (samples, benchmarks, tests): it
// must never grow, and it must shrink for shaders with more than a few values. The table it
// prints is the one in docs/performance.md ("Register file"). Results staying bit-identical is
// the case suite's job (tests/cases/compare_runs.cmake). Coalescing must drop phi copies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "spirv_exec/program.h"
#include "spirv_exec/program_internal.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

namespace fs = std::filesystem;

struct Sizes {
  std::string name;
  uint32_t shared = 0, separate = 0;
  size_t copies_shared = 0, copies_separate = 0;  // phi copies the program runs on its edges
};

bool StageOf(const std::string& file, spirv_exec::ShaderStage& stage) {
  if (file.ends_with(".comp.spv")) stage = spirv_exec::ShaderStage::kCompute;
  else if (file.ends_with(".vert.spv")) stage = spirv_exec::ShaderStage::kVertex;
  else if (file.ends_with(".frag.spv")) stage = spirv_exec::ShaderStage::kFragment;
  else return false;
  return true;
}

TEST(RegisterFile, SharingSlotsNeverGrowsTheFileAndShrinksLargeOnes) {
  std::vector<Sizes> sizes;
  const std::pair<const char*, const char*> folders[] = {{"samples", VKSIM_SAMPLE_SHADER_DIR},
                                                         {"bench", VKSIM_BENCH_SHADER_DIR},
                                                         {"tests/spirv_exec", VKSIM_TEST_SHADER_DIR},
                                                         {"tests/vulkan", VKSIM_VULKAN_TEST_SHADER_DIR}};
  for (const auto& [label, folder] : folders) {
    std::vector<fs::path> files;
    if (!fs::is_directory(folder)) continue;  // the benchmarks are optional (VKSIM_BUILD_BENCH)
    for (const auto& entry : fs::directory_iterator(folder)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& path : files) {
      spirv_exec::ShaderStage stage = spirv_exec::ShaderStage::kCompute;
      if (!StageOf(path.filename().string(), stage)) continue;
      const std::string name = std::string(label) + "/" + path.stem().string();
      const std::vector<uint32_t> words = LoadSpirv(path.parent_path().string(), path.stem().string());
      Sizes s{name};
      bool built = true;
      for (bool reuse : {true, false}) {
        setenv("VKSIM_REGISTER_REUSE", reuse ? "on" : "off", 1);  // read at each build
        spirv_exec::ProgramOptions options;
        options.warp_width = 32;
        spirv_exec::BuildResult result = spirv_exec::BuildProgram(words, "main", stage, {}, options);
        if (!result.program) {
          built = false;  // shaders some tests expect to be refused
          break;
        }
        const spirv_exec::Program& program = *result.program;
        (reuse ? s.shared : s.separate) = program.register_bytes + program.scratch_bytes;
        (reuse ? s.copies_shared : s.copies_separate) = program.phi_copies.size();
      }
      unsetenv("VKSIM_REGISTER_REUSE");
      if (built) sizes.push_back(s);
    }
  }
  ASSERT_GE(sizes.size(), 20u);
  std::printf("%-40s %12s %12s\n", "shader (warp of 32)", "shared", "one/value");
  size_t shrunk = 0, large = 0;
  for (const Sizes& s : sizes) {
    std::printf("%-40s %12u %12u\n", s.name.c_str(), s.shared, s.separate);
    EXPECT_LE(s.shared, s.separate) << s.name;
    if (s.separate >= 6144) {
      ++large;
      if (s.shared < s.separate) ++shrunk;
    }
  }
  EXPECT_GT(large, 10u);
  EXPECT_EQ(shrunk, large) << "every shader with a register file of 6 KiB or more shares some slots";
  // Coalescing (simt/register_allocation.h) gives phis the slots of their incoming values where
  // the live sets allow, and those edges copy nothing: never more copies, fewer for the loops.
  size_t copies_shared = 0, copies_separate = 0;
  for (const Sizes& s : sizes) {
    EXPECT_LE(s.copies_shared, s.copies_separate) << s.name;
    if (s.name == "tests/spirv_exec/divergent_loops") {
      EXPECT_LT(s.copies_shared, s.copies_separate);
    }
    copies_shared += s.copies_shared;
    copies_separate += s.copies_separate;
  }
  std::printf("phi copies: %zu with coalescing, %zu with one slot per value\n", copies_shared, copies_separate);
  EXPECT_LT(copies_shared * 2, copies_separate) << "most loop-carried copies are coalesced";
}

}  // namespace
}  // namespace vksim::testing
