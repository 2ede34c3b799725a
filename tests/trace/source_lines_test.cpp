// Source lines: OpLine (glslang -g) and NonSemantic.Shader.DebugInfo.100 (glslang -gVS) give
// the same GLSL lines; a module without debug information still lists as SPIR-V and renders as
// GLSL through SPIRV-Cross.
#include <gtest/gtest.h>

#include <set>
#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/source_lines.h"
#include "tests/support/shader_runner.h"
#include "trace/glsl_rendering.h"

namespace vksim::testing {
namespace {

using spirv_exec::SourceMap;

// The lines of every OpStore, with their text.
std::set<std::pair<uint32_t, std::string>> StoreLines(const SourceMap& map) {
  std::set<std::pair<uint32_t, std::string>> lines;
  for (const auto& i : map.instructions()) {
    if (i.opcode == static_cast<uint32_t>(spv::Op::OpStore) && i.location.known()) {
      lines.emplace(i.location.line, std::string(map.LineText(i.location)));
    }
  }
  return lines;
}

TEST(SourceLines, OpLineAndDebugInfoAgree) {
  const SourceMap op_line = SourceMap::FromSpirv(LoadSpirv(VKSIM_TRACE_TEST_SHADER_DIR, "half_branch.comp"));
  const SourceMap debug_info = SourceMap::FromSpirv(LoadSpirv(VKSIM_TRACE_TEST_SHADER_DIR, "half_branch_debuginfo.comp"));
  ASSERT_TRUE(op_line.error().empty()) << op_line.error();
  ASSERT_TRUE(debug_info.error().empty()) << debug_info.error();
  ASSERT_TRUE(op_line.has_lines());
  ASSERT_TRUE(debug_info.has_lines());
  const auto a = StoreLines(op_line), b = StoreLines(debug_info);
  EXPECT_EQ(a, b);
  // The three stores to data[] (lines 8, 10 and 12 of half_branch.comp), plus `uint i = ...`.
  std::set<uint32_t> numbers;
  for (const auto& [line, text] : a) numbers.insert(line);
  EXPECT_EQ(numbers, (std::set<uint32_t>{6, 8, 10, 12}));
  for (const auto& [line, text] : a) {
    if (line == 8) {
      EXPECT_NE(text.find("@half"), std::string::npos) << text;
    }
  }
  ASSERT_FALSE(debug_info.files().empty());
  bool named = false;
  for (const auto& f : debug_info.files()) named = named || f.name.find("half_branch.comp") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(SourceLines, WithoutDebugInfoListsSpirvAndRendersGlsl) {
  const std::vector<uint32_t> words = LoadSpirv(VKSIM_TRACE_TEST_SHADER_DIR, "half_branch_nodebug.comp");
  const SourceMap map = SourceMap::FromSpirv(words);
  ASSERT_TRUE(map.error().empty()) << map.error();
  EXPECT_FALSE(map.has_lines());
  ASSERT_FALSE(map.instructions().empty());
  EXPECT_EQ(map.instructions().front().word_offset, 5u);
  bool found_branch = false;
  for (const auto& i : map.instructions()) {
    EXPECT_FALSE(i.disassembly.empty());
    if (i.opcode == static_cast<uint32_t>(spv::Op::OpBranchConditional)) {
      found_branch = true;
      EXPECT_EQ(i.disassembly.find("OpBranchConditional"), 0u) << i.disassembly;
    }
  }
  EXPECT_TRUE(found_branch);
  std::string glsl, error;
  ASSERT_TRUE(trace::RenderGlsl(words, glsl, error)) << error;
  EXPECT_NE(glsl.find("void main()"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("% 2u"), std::string::npos) << glsl;
}

TEST(SourceLines, MalformedModuleIsAnError) {
  const std::vector<uint32_t> words{0x07230203u, 0x00010000u, 0, 10, 0, 0x00ff0011u};
  const SourceMap map = SourceMap::FromSpirv(words);
  EXPECT_NE(map.error().find("does not parse"), std::string::npos) << map.error();
  EXPECT_TRUE(map.instructions().empty());
}

}  // namespace
}  // namespace vksim::testing
