// vksim-run on the matmul and reduction samples' shaders, with numbers worked out by hand from
// the GLSL (issue 16's "done when"): sectors of coalesced loads, barrier arrivals, bank
// conflicts, divergent branches, atomics, all found by the GLSL line they belong to.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tools/run/run_spec.h"
#include "tools/run/runner.h"

namespace vksim::run {
namespace {

BufferSpec Buffer(const std::string& text) {
  std::string error;
  std::optional<BufferSpec> spec = ParseBufferSpec(text, error);
  EXPECT_TRUE(spec) << error;
  return spec.value_or(BufferSpec{});
}

nlohmann::json RunForJson(RunOptions o, const std::string& name) {
  o.json = ::testing::TempDir() + name + ".json";
  std::ostringstream out, err;
  EXPECT_EQ(RunShader(o, out, err), 0) << err.str();
  std::ifstream file(o.json);
  return nlohmann::json::parse(file);
}

// The statistics of the one line whose source text contains `text`.
nlohmann::json Line(const nlohmann::json& j, const std::string& text) {
  nlohmann::json found;
  int matches = 0;
  for (const auto& line : j["lines"]) {
    if (line["source"].get<std::string>().find(text) != std::string::npos) {
      found = line;
      ++matches;
    }
  }
  EXPECT_EQ(matches, 1) << "lines holding '" << text << "'";
  return found;
}

uint64_t U(const nlohmann::json& j, const char* key) { return j[key].get<uint64_t>(); }
uint64_t M(const nlohmann::json& j, const char* key) { return j["memory"][key].get<uint64_t>(); }

// 64x64 matrices: 4x4 workgroups of 16x16 (8 warps each), 4 tiles along K. A warp is two rows
// of 16 lanes; each row reads 16 consecutive floats, 64-byte aligned: 2 sectors, 4 per warp.
TEST(SampleExpectations, MatmulTiled) {
  RunOptions o;
  o.shader = std::string(VKSIM_SAMPLE_SHADER_DIR) + "/matmul.comp.spv";
  o.optimize = false;
  o.groups = {4, 4, 1};
  std::string error;
  o.push_constants = *ParseTypedValues("u32:64,64,64", error);
  o.buffers = {Buffer("binding=0,pattern=fill,value=1,type=f32,count=4096"),
               Buffer("binding=1,pattern=fill,value=0.5,type=f32,count=4096"),
               Buffer("binding=2,type=f32,count=4096")};
  const nlohmann::json j = RunForJson(o, "matmul");
  const uint64_t warps = 16 * 8, tiles = 4;
  EXPECT_EQ(j["warps"].size(), warps);
  EXPECT_DOUBLE_EQ(j["totals"]["simd_efficiency"].get<double>(), 1.0);
  EXPECT_EQ(U(j["totals"], "divergent_branches"), 0u);
  EXPECT_EQ(M(Line(j, "tile_a[ty][tx] ="), "sectors"), warps * tiles * 4);
  EXPECT_EQ(M(Line(j, "tile_b[ty][tx] ="), "sectors"), warps * tiles * 4);
  EXPECT_EQ(M(Line(j, "c[row * params.n + col] = sum"), "sectors"), warps * 4);
  EXPECT_EQ(j["memory"]["global"]["sectors"].get<uint64_t>(), warps * tiles * 8 + warps * 4);
  // The staging stores write 32 consecutive words; the inner loop reads tile_a[ty][i] (two
  // words, one per row, 16 banks apart: broadcast) and tile_b[i][tx] (16 consecutive words).
  EXPECT_EQ(M(Line(j, "tile_a[ty][tx] ="), "bank_conflicts"), 0u);
  EXPECT_EQ(M(Line(j, "sum += tile_a[ty][i] * tile_b[i][tx]"), "bank_conflicts"), 0u);
  EXPECT_EQ(j["memory"]["workgroup"]["wavefronts"].get<uint64_t>(), warps * tiles * (2 + 16 * 2));
  // Two barriers per tile; the second is the one after the inner loop, on its own line.
  uint64_t arrivals = 0;
  for (const auto& line : j["lines"]) {
    if (line["source"].get<std::string>().find("barrier();") != std::string::npos) {
      EXPECT_EQ(U(line, "barrier_arrivals"), warps * tiles);
      arrivals += U(line, "barrier_arrivals");
    }
  }
  EXPECT_EQ(arrivals, 2 * warps * tiles);
}

// 2048 values: 2 workgroups of 256 (8 warps). The tree halves the active invocations: strides
// 128, 64, 32 leave whole warps in or out, 16..1 split warp 0 (5 times per workgroup); then
// invocation 0 alone writes and adds (one more split per workgroup).
TEST(SampleExpectations, Reduction) {
  RunOptions o;
  o.shader = std::string(VKSIM_SAMPLE_SHADER_DIR) + "/reduction.comp.spv";
  o.optimize = false;
  o.groups = {2, 1, 1};
  std::string error;
  o.push_constants = *ParseTypedValues("u32:2048", error);
  o.buffers = {Buffer("binding=0,pattern=iota,count=2048"), Buffer("binding=1,count=1,print"),
               Buffer("binding=2,count=2")};
  const nlohmann::json j = RunForJson(o, "reduction");
  const uint64_t warps = 2 * 8;
  EXPECT_EQ(U(Line(j, "if (local < stride)"), "divergent_branches"), 2u * 5u);
  EXPECT_EQ(U(Line(j, "if (local == 0)"), "divergent_branches"), 2u);
  EXPECT_EQ(U(j["totals"], "divergent_branches"), 2u * 6u);
  EXPECT_EQ(M(Line(j, "sum += values[i]"), "sectors"), warps * 4 * 4);  // 4 items, 4 sectors each
  EXPECT_EQ(M(Line(j, "sums[local] += sums[local + stride]"), "bank_conflicts"), 0u);
  EXPECT_EQ(M(Line(j, "atomicAdd(total[0], sums[0])"), "atomics"), 2u);
  EXPECT_EQ(M(Line(j, "atomicAdd(total[0], sums[0])"), "contended_atomic_lanes"), 0u);
  EXPECT_DOUBLE_EQ(Line(j, "sums[local] = sum;")["simd_efficiency"].get<double>(), 1.0);
  uint64_t arrivals = 0;
  for (const auto& line : j["lines"]) {
    const std::string source = line["source"].get<std::string>();
    if (source.find("barrier();") != std::string::npos) arrivals += U(line, "barrier_arrivals");
  }
  EXPECT_EQ(arrivals, warps * (1 + 8));  // one before the tree, one per step of it
  EXPECT_EQ(j["warps"].size(), warps);
}

}  // namespace
}  // namespace vksim::run
