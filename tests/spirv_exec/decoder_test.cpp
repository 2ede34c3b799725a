// The grammar-generated tables and the decoder's refusals.
#include <gtest/gtest.h>

#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/grammar_tables.h"
#include "spirv_exec/program_internal.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {
namespace {

TEST(Grammar, KnowsOpcodeNamesAndOperands) {
  const auto* load = spirv_exec::grammar::FindInstruction(static_cast<uint32_t>(spv::Op::OpLoad));
  ASSERT_NE(load, nullptr);
  EXPECT_STREQ(load->name, "OpLoad");
  EXPECT_TRUE(load->has_result);
  EXPECT_TRUE(load->has_result_type);
  ASSERT_GE(load->operand_count, 3u);
  EXPECT_STREQ(load->operands[2].name, "pointer");
  EXPECT_EQ(spirv_exec::grammar::FindInstruction(0xfffe), nullptr);
  EXPECT_STREQ(spirv_exec::grammar::GlslStd450Name(31), "Sqrt");
}

TEST(Grammar, TypedViewsNameOperands) {
  const uint32_t words[] = {(4u << 16) | static_cast<uint32_t>(spv::Op::OpLoad), 7, 9, 11};
  spirv_exec::grammar::views::OpLoad load{{words, 4}};
  EXPECT_EQ(load.result_type(), 7u);
  EXPECT_EQ(load.result(), 9u);
  EXPECT_EQ(load.pointer(), 11u);
  EXPECT_FALSE(load.has_memory_access());
}

TEST(Validation, RejectsCorruptModules) {
  std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "divergent_loops.comp");
  ASSERT_GT(words.size(), 20u);
  EXPECT_EQ(spirv_exec::ValidateModule(words), "");
  std::vector<uint32_t> bad_magic = words;
  bad_magic[0] = 0x12345678;
  EXPECT_NE(spirv_exec::ValidateModule(bad_magic), "");
  std::vector<uint32_t> truncated(words.begin(), words.begin() + static_cast<long>(words.size() / 2));
  EXPECT_NE(spirv_exec::ValidateModule(truncated), "");
  EXPECT_NE(spirv_exec::ValidateModule({}), "");
}

TEST(Decoder, MissingEntryPointIsReported) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "divergent_loops.comp");
  spirv_exec::ProgramOptions options;
  auto built = spirv_exec::BuildComputeProgram(words, "not_main", {}, options);
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("not_main"), std::string::npos) << built.error;
}

TEST(Decoder, ReportsWorkgroupSizeAndResources) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "histogram.comp");
  spirv_exec::ProgramOptions options;
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  ASSERT_NE(built.program, nullptr) << built.error;
  const auto& info = spirv_exec::GetProgramInfo(*built.program);
  EXPECT_EQ(info.workgroup_size, (simt::Dim3{128, 1, 1}));
  EXPECT_TRUE(info.uses_barriers);
  ASSERT_EQ(info.resources.size(), 2u);
  EXPECT_EQ(info.workgroup_memory_bytes, 64u * 4u);
}

TEST(Decoder, RecursionIsRejectedClearly) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "recursion.spvasm");
  ASSERT_FALSE(words.empty());
  spirv_exec::ProgramOptions options;
  options.optimize = false;  // the optimizer would give up on it; the decoder must refuse it itself
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("recursive"), std::string::npos) << built.error;
}

TEST(Decoder, UnimplementedInstructionFailsAtBuildNamingIt) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "sparse_sample.comp");
  ASSERT_FALSE(words.empty());
  spirv_exec::ProgramOptions options;
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("vksim does not support"), std::string::npos) << built.error;
  EXPECT_NE(built.error.find("OpImageSparseSampleExplicitLod"), std::string::npos) << built.error;
}

TEST(Decoder, FloatImageAtomicsAreRefusedNamingTheFeature) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "float_image_atomic.comp");
  ASSERT_FALSE(words.empty());
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, spirv_exec::ProgramOptions{});
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("OpAtomicFAddEXT on float image texels"), std::string::npos) << built.error;
  EXPECT_NE(built.error.find("shaderImageFloat32AtomicAdd"), std::string::npos) << built.error;
}

TEST(Decoder, FlushToZeroExecutionModeIsRefusedByName) {
  // The float-controls modes vksim cannot honour fail at build time, named.
  std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "histogram.comp");
  ASSERT_GT(words.size(), 5u);
  // After the entry point's LocalSize(Id), add OpExecutionMode %main DenormFlushToZero 32.
  for (size_t pos = 5; pos < words.size();) {
    const uint32_t count = words[pos] >> 16;
    const uint32_t op = words[pos] & 0xffffu;
    if (op == static_cast<uint32_t>(spv::Op::OpExecutionMode) || op == static_cast<uint32_t>(spv::Op::OpExecutionModeId)) {
      const uint32_t fn = words[pos + 1];
      const uint32_t mode[] = {(4u << 16) | static_cast<uint32_t>(spv::Op::OpExecutionMode), fn,
                               static_cast<uint32_t>(spv::ExecutionMode::DenormFlushToZero), 32};
      words.insert(words.begin() + static_cast<long>(pos + count), std::begin(mode), std::end(mode));
      break;
    }
    pos += count;
  }
  spirv_exec::ProgramOptions options;
  options.optimize = false;
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("DenormFlushToZero"), std::string::npos) << built.error;
}

TEST(Decoder, PointerParameterWithDisagreeingLayoutsIsRefused) {
  // Variable pointers: one function called with a column-major and a row-major matrix pointer.
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "pointer_param_layouts.spvasm");
  ASSERT_FALSE(words.empty());
  spirv_exec::ProgramOptions options;
  options.optimize = false;  // inlining would hide the parameter
  auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
  EXPECT_EQ(built.program, nullptr);
  EXPECT_NE(built.error.find("different matrix layouts"), std::string::npos) << built.error;
}

TEST(Decoder, RegisterValuePastTheLimitIsRefusedNamingIt) {
  // A whole 70000-float array loaded as one value needs more scalars than a register value may
  // hold; the refusal names the limit, with and without the optimizer.
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TEST_SHADER_DIR, "whole_long_array_copy.comp");
  ASSERT_FALSE(words.empty());
  for (bool optimize : {false, true}) {
    spirv_exec::ProgramOptions options;
    options.optimize = optimize;
    auto built = spirv_exec::BuildComputeProgram(words, "main", {}, options);
    EXPECT_EQ(built.program, nullptr);
    EXPECT_NE(built.error.find("kMaxRegisterLeaves"), std::string::npos) << built.error;
    EXPECT_NE(built.error.find("65536"), std::string::npos) << built.error;
    EXPECT_NE(built.error.find("float32[70000]"), std::string::npos) << built.error;
  }
}

TEST(Decoder, LongFixedArraysLiveInMemoryWithoutPerElementTables) {
  // A 4M-float storage block and a private array of 2^20 + 16 bytes build, run, and the
  // decoded program holds no table with an entry per element.
  for (bool optimize : {false, true}) {
    ShaderRun run;
    run.shader_dir = VKSIM_TEST_SHADER_DIR;
    run.warp_width = 4;
    run.optimize = optimize;
    constexpr uint32_t kLength = 4194304;
    std::vector<float> big(kLength, 0.0f);
    for (uint32_t i = 0; i < 4; ++i) big[i] = 10.0f + static_cast<float>(i);
    run.Bind(big);
    ASSERT_TRUE(run.Build("long_fixed_arrays.comp")) << run.build_error;
    size_t leaves = 0;
    for (const spirv_exec::MemLayout& layout : run.program->mem_layouts) leaves += layout.leaves.size();
    for (const spirv_exec::RegLayout& layout : run.program->reg_layouts) leaves += layout.leaf_sizes.size();
    EXPECT_LT(leaves, 1000u);
    ASSERT_TRUE(run.Dispatch());
    ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
    for (uint32_t i = 0; i < 4; ++i) {
      const float expected = (10.0f + static_cast<float>(i)) * 2.0f + static_cast<float>(i + 1) -
                             0.5f * static_cast<float>(i + 1);
      EXPECT_EQ(big[kLength - 1 - i], expected) << i;
    }
  }
}

}  // namespace
}  // namespace vksim::testing
