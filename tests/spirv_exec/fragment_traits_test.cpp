// ProgramInfo::fragment (spirv_exec/fragment_traits.h): what a fragment entry point may do that
// decides when the fragment tests may run, read from glslang-compiled shaders of the graphics
// tests (tests/vulkan/shaders/graphics_*.frag), with and without the optimizer (whose passes
// must not hide a side effect or a discard).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "spirv_exec/program.h"
#include "tests/support/shader_runner.h"

namespace vksim::spirv_exec {
namespace {

FragmentTraits TraitsOf(const std::string& shader, bool optimize) {
  const std::vector<uint32_t> words = testing::LoadSpirv(VKSIM_VULKAN_TEST_SHADER_DIR, shader);
  ProgramOptions options;
  options.optimize = optimize;
  BuildResult built = BuildProgram(words, "main", ShaderStage::kFragment, {}, options);
  EXPECT_NE(built.program, nullptr) << shader << ": " << built.error;
  return built.program != nullptr ? GetProgramInfo(*built.program).fragment : FragmentTraits{};
}

class FragmentTraitsTest : public ::testing::TestWithParam<bool> {};

TEST_P(FragmentTraitsTest, PlainShaderHasNoTraits) {
  for (const char* shader : {"graphics_color.frag", "graphics_private_stores.frag"}) {
    const FragmentTraits t = TraitsOf(shader, GetParam());
    EXPECT_FALSE(t.early_fragment_tests) << shader;
    EXPECT_FALSE(t.may_discard) << shader;
    EXPECT_FALSE(t.has_side_effects) << shader;  // local arrays and outputs are the invocation's
    EXPECT_FALSE(t.writes_frag_depth) << shader;
    EXPECT_FALSE(t.per_sample) << shader;
  }
}

TEST_P(FragmentTraitsTest, StorageBufferAtomicIsASideEffect) {
  const FragmentTraits t = TraitsOf("graphics_counter.frag", GetParam());
  EXPECT_TRUE(t.has_side_effects);
  EXPECT_FALSE(t.early_fragment_tests);
  EXPECT_FALSE(t.may_discard);
}

TEST_P(FragmentTraitsTest, DeclaredEarlyFragmentTests) {
  const FragmentTraits t = TraitsOf("graphics_counter_early.frag", GetParam());
  EXPECT_TRUE(t.early_fragment_tests);
  EXPECT_TRUE(t.has_side_effects);
}

TEST_P(FragmentTraitsTest, DiscardAndFragDepth) {
  EXPECT_TRUE(TraitsOf("graphics_discard.frag", GetParam()).may_discard);
  const FragmentTraits depth = TraitsOf("graphics_frag_depth.frag", GetParam());
  EXPECT_TRUE(depth.writes_frag_depth);
  EXPECT_TRUE(depth.depth_replacing);
  EXPECT_FALSE(depth.may_discard);
  EXPECT_FALSE(depth.has_side_effects);
}

INSTANTIATE_TEST_SUITE_P(Optimizer, FragmentTraitsTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "optimized" : "as_written"; });

}  // namespace
}  // namespace vksim::spirv_exec
