// Inputs for the fuzz targets (fuzz/), run through exactly the code the fuzzers run
// (fuzz/fuzz_inputs.cpp), in the ordinary test build: every input a fuzzer ever crashed on is
// kept under fuzz_inputs/<target>/ and must stay harmless. The seed corpus (the shaders compiled
// for the tests) runs too, as a smoke test of the harness: those modules must all dispatch.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/fuzz_inputs.h"

namespace vksim::fuzz {
namespace {

std::vector<uint8_t> ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

std::vector<std::filesystem::path> FilesIn(const std::filesystem::path& dir, const std::string& ext = {}) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && (ext.empty() || entry.path().extension() == ext) &&
        entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

const std::filesystem::path kInputs = VKSIM_ROBUSTNESS_SOURCE_DIR "/fuzz_inputs";

TEST(FuzzRegression, SpirvModuleCrashersStayHarmless) {
  for (const auto& path : FilesIn(kInputs / "spirv_module")) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    RunSpirvInput(bytes.data(), bytes.size());
  }
}

TEST(FuzzRegression, PipelineCacheCrashersStayHarmless) {
  for (const auto& path : FilesIn(kInputs / "pipeline_cache")) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    RunPipelineCacheInput(bytes.data(), bytes.size());
  }
}

TEST(FuzzRegression, ImageCrashersStayHarmless) {
  for (const auto& path : FilesIn(kInputs / "image")) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    RunImageInput(bytes.data(), bytes.size());
  }
}

// The image harness on a few thousand reproducible random inputs, so the ordinary suite holds
// transfer regions and texel coordinates to their resources without libFuzzer (a broken guard
// byte, an unnamed refusal or an atomic address outside its image traps).
TEST(FuzzRegression, RandomImageInputsStayInsideTheirResources) {
  uint64_t state = 0x9e3779b97f4a7c15u;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  std::vector<uint8_t> bytes;
  size_t executed = 0;
  for (int n = 0; n < 3000; ++n) {
    bytes.resize(16 + next() % 700);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(next());
    executed += RunImageInput(bytes.data(), bytes.size());
  }
  EXPECT_GE(executed, 3000u) << "most inputs should get some operation past its checks";
}

// Inputs of findings not fixed yet (FINDINGS.md): move each up a folder once fixed.
TEST(FuzzRegression, OpenFindingsStayHarmless) {
  for (const auto& path : FilesIn(kInputs / "spirv_module" / "open")) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    RunSpirvInput(bytes.data(), bytes.size());
  }
  for (const auto& path : FilesIn(kInputs / "pipeline_cache" / "open")) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    RunPipelineCacheInput(bytes.data(), bytes.size());
  }
}

TEST(FuzzRegression, SeedShadersValidateBuildAndDispatch) {
  const auto seeds = FilesIn(VKSIM_ROBUSTNESS_EXEC_SHADER_DIR, ".spv");
  ASSERT_FALSE(seeds.empty());
  size_t dispatched = 0;  // some seeds are unsupported on purpose (images, recursion)
  for (const auto& path : seeds) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> bytes = ReadFile(path);
    if (RunSpirvInput(bytes.data(), bytes.size()) == Outcome::kDispatched) ++dispatched;
    // Truncations and single flipped words of every seed: rejected or run, never a crash.
    for (size_t cut : {size_t{0}, size_t{3}, size_t{20}, bytes.size() / 2, bytes.size() - 4}) {
      RunSpirvInput(bytes.data(), std::min(cut, bytes.size()));
    }
    std::vector<uint8_t> flipped = bytes;
    for (size_t i = 20; i < flipped.size(); i += 4 * 7) {
      flipped[i] ^= 0x5a;
      RunSpirvInput(flipped.data(), flipped.size());
      flipped[i] ^= 0x5a;
    }
  }
  EXPECT_GE(dispatched * 2, seeds.size()) << "most seeds must get as far as a dispatch";
}

TEST(FuzzRegression, PipelineCacheEdgeCases) {
  std::vector<uint8_t> data(40, 0);
  RunPipelineCacheInput(nullptr, 0);
  RunPipelineCacheInput(data.data(), data.size());
  data[0] = 32;  // headerSize right, the rest foreign
  data[4] = 1;
  RunPipelineCacheInput(data.data(), data.size());
  // This build's own data, whole, cut short at every length, and with a count far too large.
  std::vector<uint8_t> valid = ValidPipelineCacheData();
  ASSERT_EQ(valid.size(), 32u + 8u + 3u * 8u);
  for (size_t n = 0; n <= valid.size(); ++n) RunPipelineCacheInput(valid.data(), n);
  valid[32 + 7] = 0x7f;
  RunPipelineCacheInput(valid.data(), valid.size());
}

}  // namespace
}  // namespace vksim::fuzz
