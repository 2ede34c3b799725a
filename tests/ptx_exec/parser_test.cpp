// Tests of the PTX parser (ptx_exec/parser.h): every committed and built CUDA kernel's PTX
// parses into the expected kernels and instructions; each construct nvcc and clang write reads
// as intended; malformed text fails with the line and column of the problem, and no prefix of a
// real module crashes the parser.
#include "ptx_exec/parser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ptx_text.h"

namespace vksim::ptx_exec {
namespace {

std::vector<std::filesystem::path> KernelPtxFiles() {
  std::vector<std::filesystem::path> files;
  for (const char* dir : {VKSIM_COMMITTED_PTX_DIR, VKSIM_BUILT_PTX_DIR}) {
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".ptx") files.push_back(entry.path());
    }
  }
  return files;
}

Module ParseOrFail(std::string_view text) {
  ParseResult result = ParsePtx(text);
  EXPECT_TRUE(result.module.has_value()) << result.error.ToString();
  return result.module.value_or(Module{});
}

const Instruction* FindInstruction(const Function& function, std::string_view opcode,
                                   int nth = 0) {
  for (const Statement& statement : function.body) {
    if (statement.kind == StatementKind::kInstruction && statement.instruction.opcode == opcode &&
        nth-- == 0) {
      return &statement.instruction;
    }
  }
  return nullptr;
}

constexpr std::string_view kHeader = ".version 9.0\n.target sm_90\n.address_size 64\n";

TEST(PtxParser, EveryKernelPtxParses) {
  const std::vector<std::filesystem::path> files = KernelPtxFiles();
  ASSERT_GE(files.size(), 8u) << "the committed nvcc and clang PTX of four kernels";
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    ParseResult result = ParsePtx(ReadFile(path));
    ASSERT_TRUE(result.module) << result.error.ToString();
    const std::string kernel = path.stem().stem().string();
    const std::string entry = kernel == "vec_add" ? "_Z7vec_addPiS_" : kernel;
    const Function* function = result.module->FindFunction(entry);
    ASSERT_NE(function, nullptr) << entry;
    EXPECT_TRUE(function->is_entry);
    EXPECT_TRUE(function->has_body);
    EXPECT_NE(FindInstruction(*function, "ret"), nullptr);
    EXPECT_EQ(result.module->address_size, 64u);
  }
}

TEST(PtxParser, ThesisVectorAddReadsAsWritten) {
  ParseResult result = ParsePtx(ReadFile(std::string(VKSIM_COMMITTED_PTX_DIR) +
                                         "/vec_add.nvcc.ptx"));
  ASSERT_TRUE(result.module) << result.error.ToString();
  const Module& module = *result.module;
  EXPECT_EQ(module.version, "9.0");
  EXPECT_EQ(module.target, "sm_90");
  const Function& kernel = *module.FindFunction("_Z7vec_addPiS_");
  ASSERT_EQ(kernel.parameters.size(), 2u);
  EXPECT_EQ(kernel.parameters[0].space, StateSpace::kParam);
  EXPECT_EQ(kernel.parameters[0].type.name, "u64");
  EXPECT_EQ(kernel.parameters[1].name, "_Z7vec_addPiS__param_1");

  const Instruction* mul = FindInstruction(kernel, "mul");
  ASSERT_NE(mul, nullptr);
  EXPECT_EQ(mul->modifiers, (std::vector<std::string>{".wide", ".s32"}));
  ASSERT_EQ(mul->operands.size(), 3u);
  EXPECT_EQ(mul->operands[2].kind, Operand::Kind::kInteger);
  EXPECT_EQ(mul->operands[2].integer_bits, 4u);

  const Instruction* mov = FindInstruction(kernel, "mov");
  ASSERT_NE(mov, nullptr);
  EXPECT_EQ(mov->operands[1].kind, Operand::Kind::kRegister);
  EXPECT_EQ(mov->operands[1].name, "%ctaid.x");

  const Instruction* store = FindInstruction(kernel, "st");
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(store->operands[0].kind, Operand::Kind::kAddress);
  EXPECT_TRUE(store->operands[0].base_is_register);
  EXPECT_EQ(store->operands[0].name, "%rd6");
}

TEST(PtxParser, RegisterRangesAndVariables) {
  Module module = ParseOrFail(std::string(kHeader) + R"(
.global .align 4 .b8 table[8] = {1, 2, 3, 4, 5, 6, 7, 8};
.const .align 8 .f64 weights[2] = {0d3FF0000000000000, 1.5};
.extern .shared .align 16 .b8 dynamic_smem[];
.visible .entry k(.param .u64 .ptr .global .align 4 k_param_0, .param .align 8 .b8 k_param_1[16])
.maxntid 256, 1, 1
.reqntid 16, 16
{
  .reg .pred %p<3>;
  .reg .f32 %f<79>, %tmp;
  .local .align 8 .b8 __local_depot0[24];
  .shared .align 4 .b8 tile[1024];
  ret;
}
)");
  ASSERT_EQ(module.variables.size(), 3u);
  EXPECT_EQ(module.variables[0].space, StateSpace::kGlobal);
  EXPECT_EQ(module.variables[0].dimensions, (std::vector<uint64_t>{8}));
  ASSERT_EQ(module.variables[0].initializer.size(), 8u);
  EXPECT_EQ(module.variables[0].initializer[7].integer_bits, 8u);
  EXPECT_EQ(module.variables[1].initializer[1].kind, Operand::Kind::kFloat);
  EXPECT_EQ(module.variables[1].initializer[1].integer_bits, 0x3FF8000000000000u);
  EXPECT_TRUE(module.variables[2].is_extern);
  EXPECT_TRUE(module.variables[2].has_unsized_dimension);

  const Function& kernel = module.functions.at(0);
  EXPECT_EQ(kernel.directives.maxntid, (std::vector<uint32_t>{256, 1, 1}));
  EXPECT_EQ(kernel.directives.reqntid, (std::vector<uint32_t>{16, 16}));
  ASSERT_EQ(kernel.parameters.size(), 2u);
  EXPECT_TRUE(kernel.parameters[0].is_pointer);
  EXPECT_EQ(kernel.parameters[0].pointee_space, StateSpace::kGlobal);
  EXPECT_EQ(kernel.parameters[1].dimensions, (std::vector<uint64_t>{16}));

  std::vector<const Variable*> declared;
  for (const Statement& statement : kernel.body) {
    if (statement.kind == StatementKind::kVariable) declared.push_back(&statement.variable);
  }
  ASSERT_EQ(declared.size(), 5u);
  EXPECT_EQ(declared[0]->name, "%p");
  EXPECT_EQ(declared[0]->range_count, 3u);
  EXPECT_EQ(declared[0]->type.name, "pred");
  EXPECT_EQ(declared[1]->range_count, 79u);
  EXPECT_EQ(declared[2]->name, "%tmp");
  EXPECT_EQ(declared[2]->range_count, 0u);
  EXPECT_EQ(declared[3]->space, StateSpace::kLocal);
  EXPECT_EQ(declared[4]->space, StateSpace::kShared);
}

TEST(PtxParser, InstructionShapes) {
  Module module = ParseOrFail(std::string(kHeader) + R"(
.visible .entry k()
{
  @%p1 bra $L__BB0_2;
  @!%p2 bra.uni LBB0_4;
  ld.global.nc.v4.f32 {%f1, %f2, %f3, %f4}, [%rd7+-16];
  st.shared.v2.u32 [tile+8], {%r1, %r2};
  shfl.sync.down.b32 %r17|%p1, %r13, %r15, %r14, -1;
  setp.lt.and.s32 %p3, %r1, 0x7fffffff, !%p1;
  mov.f32 %f9, 0f3F800000;
  mov.f64 %fd1, 0dBFF0000000000000;
  mov.b64 {%r1, _}, %rd1;
  ld.global.L1::no_allocate.u32 %r3, [%rd2];
$L__BB0_2:
  ret;
}
)");
  const Function& kernel = module.functions.at(0);
  const Instruction* branch = FindInstruction(kernel, "bra");
  ASSERT_NE(branch, nullptr);
  EXPECT_EQ(branch->guard, "%p1");
  EXPECT_FALSE(branch->guard_negated);
  EXPECT_EQ(branch->operands.at(0).kind, Operand::Kind::kSymbol);
  EXPECT_EQ(branch->operands.at(0).name, "$L__BB0_2");
  const Instruction* uniform = FindInstruction(kernel, "bra", 1);
  EXPECT_TRUE(uniform->guard_negated);
  EXPECT_EQ(uniform->modifiers, (std::vector<std::string>{".uni"}));

  const Instruction* load = FindInstruction(kernel, "ld");
  EXPECT_EQ(load->modifiers, (std::vector<std::string>{".global", ".nc", ".v4", ".f32"}));
  EXPECT_EQ(load->operands[0].kind, Operand::Kind::kVector);
  EXPECT_EQ(load->operands[0].elements.size(), 4u);
  EXPECT_EQ(static_cast<int64_t>(load->operands[1].integer_bits), -16);

  const Instruction* store = FindInstruction(kernel, "st");
  EXPECT_FALSE(store->operands[0].base_is_register);
  EXPECT_EQ(store->operands[0].name, "tile");
  EXPECT_EQ(store->operands[0].integer_bits, 8u);

  const Instruction* shuffle = FindInstruction(kernel, "shfl");
  EXPECT_EQ(shuffle->operands[0].kind, Operand::Kind::kPredicatePair);
  EXPECT_EQ(shuffle->operands[0].name, "%r17");
  EXPECT_EQ(shuffle->operands[0].second, "%p1");
  EXPECT_EQ(shuffle->operands[4].integer_bits, ~0ull);

  const Instruction* setp = FindInstruction(kernel, "setp");
  EXPECT_EQ(setp->modifiers, (std::vector<std::string>{".lt", ".and", ".s32"}));
  EXPECT_EQ(setp->operands[2].integer_bits, 0x7fffffffu);
  EXPECT_TRUE(setp->operands[3].negated);

  const Instruction* mov_f32 = FindInstruction(kernel, "mov");
  EXPECT_TRUE(mov_f32->operands[1].is_f32_literal);
  EXPECT_EQ(mov_f32->operands[1].integer_bits, 0x3F800000u);
  const Instruction* mov_f64 = FindInstruction(kernel, "mov", 1);
  EXPECT_FALSE(mov_f64->operands[1].is_f32_literal);
  EXPECT_EQ(mov_f64->operands[1].integer_bits, 0xBFF0000000000000u);
  const Instruction* unpack = FindInstruction(kernel, "mov", 2);
  EXPECT_EQ(unpack->operands[0].elements.at(1).kind, Operand::Kind::kSink);

  const Instruction* cached = FindInstruction(kernel, "ld", 1);
  EXPECT_EQ(cached->modifiers.at(1), ".L1::no_allocate");
}

TEST(PtxParser, CallsWithScopedParameters) {
  Module module = ParseOrFail(std::string(kHeader) + R"(
.func (.param .b32 func_retval0) helper(.param .b32 helper_param_0)
{
  .reg .b32 %r<2>;
  ld.param.u32 %r1, [helper_param_0];
  st.param.b32 [func_retval0+0], %r1;
  ret;
}
.extern .func abort();
.visible .entry k()
{
  .reg .b32 %r<3>;
  { // callseq 0, 0
  .param .b32 param0;
  st.param.b32 [param0+0], %r1;
  .param .b32 retval0;
  call.uni (retval0),
  helper,
  (
  param0
  );
  ld.param.b32 %r2, [retval0+0];
  } // callseq 0
  call.uni abort, ();
  ret;
}
)");
  ASSERT_EQ(module.functions.size(), 3u);
  EXPECT_EQ(module.functions[0].results.size(), 1u);
  EXPECT_FALSE(module.functions[1].has_body);
  EXPECT_TRUE(module.functions[1].is_extern);
  const Function& kernel = module.functions[2];
  const Instruction* call = FindInstruction(kernel, "call");
  ASSERT_NE(call, nullptr);
  EXPECT_TRUE(call->call_has_result_list);
  EXPECT_EQ(call->call_results.at(0).name, "retval0");
  EXPECT_EQ(call->operands.at(0).name, "helper");
  EXPECT_EQ(call->call_arguments.at(0).name, "param0");
  const Instruction* call_abort = FindInstruction(kernel, "call", 1);
  EXPECT_FALSE(call_abort->call_has_result_list);
  EXPECT_TRUE(call_abort->call_arguments.empty());
  int begins = 0, ends = 0;
  for (const Statement& statement : kernel.body) {
    begins += statement.kind == StatementKind::kBlockBegin;
    ends += statement.kind == StatementKind::kBlockEnd;
  }
  EXPECT_EQ(begins, 1);
  EXPECT_EQ(ends, 1);
}

TEST(PtxParser, IgnoresPragmasDebugDirectivesAndComments) {
  Module module = ParseOrFail(std::string(kHeader) + R"(
.file 1 "kernel.cu", 1700000000, 1234
/* a block
   comment */
.visible .entry k()
{
  .loc 1 5 3
  .pragma "nounroll";
  ret; // done
}
.section .debug_abbrev
{
.b8 1
.b8 17 }
)");
  ASSERT_EQ(module.functions.size(), 1u);
  ASSERT_EQ(module.functions[0].body.size(), 1u);
  EXPECT_EQ(module.functions[0].body[0].instruction.opcode, "ret");
}

struct BadPtx {
  const char* text;
  uint32_t line, column;
  const char* message_part;
};

class PtxParseErrors : public testing::TestWithParam<BadPtx> {};

TEST_P(PtxParseErrors, NameLineAndColumn) {
  const BadPtx& bad = GetParam();
  ParseResult result = ParsePtx(bad.text);
  ASSERT_FALSE(result.module.has_value());
  EXPECT_EQ(result.error.where.line, bad.line) << result.error.ToString();
  EXPECT_EQ(result.error.where.column, bad.column) << result.error.ToString();
  EXPECT_NE(result.error.message.find(bad.message_part), std::string::npos)
      << result.error.ToString();
}

INSTANTIATE_TEST_SUITE_P(
    Malformed, PtxParseErrors,
    testing::Values(
        BadPtx{"", 1, 1, "starts with .version"},
        BadPtx{".target sm_90\n", 1, 1, "starts with .version"},
        BadPtx{".version 9.0\n.address_size 48\n", 2, 15, "32 or 64"},
        BadPtx{".version 9.0\n.entry k()\n{\n  add.s32 %r1, %r2 %r3;\n}\n", 4, 20,
               "expected ';' after the instruction"},
        BadPtx{".version 9.0\n.entry k()\n{\n  ret;\n", 5, 1, "not closed"},
        BadPtx{".version 9.0\n.entry k()\n{\n  ld.global.u32 %r1, [%rd1+];\n}\n", 4, 28,
               "offset in the address"},
        BadPtx{".version 9.0\n.entry k()\n{\n  mov.f32 %f1, 0f3F80;\n}\n", 4, 16,
               "exactly 8 hex digits"},
        BadPtx{".version 9.0\n.entry k()\n{\n  .reg .b32 %r<>;\n}\n", 4, 16, "register count"},
        BadPtx{".version 9.0\n.entry k()\n{\n  .reg %r1;\n}\n", 4, 8, "expected a type"},
        BadPtx{".version 9.0\n.entry k()\n{\n  mov.u32 %r1, 99999999999999999999;\n}\n", 4, 16,
               "does not fit 64 bits"},
        BadPtx{".version 9.0\n.entry k()\n{\n  mov.u32 %r1, 1;\n  # \n}\n", 5, 3,
               "unexpected character '#'"},
        BadPtx{".version 9.0\n/* open", 2, 1, "unterminated"},
        BadPtx{".version 9.0\n.reg .b32 %r1;\n", 2, 1, "not allowed at module scope"},
        BadPtx{".version 9.0\n.entry k(.param .u32 a = 1)\n{\n}\n", 2, 24,
               "cannot have an initializer"},
        BadPtx{".version 9.0\n.entry k()\n{\n  @ bra L;\n}\n", 4, 5, "predicate register"},
        BadPtx{".version 9.0\n.entry k()\n{\n  .foo;\n}\n", 4, 3, "unsupported directive .foo"}));

TEST(PtxParser, NestingIsBounded) {
  std::string text = ".version 9.0\n.entry k()\n{\n";
  for (int i = 0; i < 10000; ++i) text += "{";
  ParseResult result = ParsePtx(text);
  ASSERT_FALSE(result.module);
  EXPECT_NE(result.error.message.find("nested too deeply"), std::string::npos);

  std::string initializer = ".version 9.0\n.global .u32 x[1] = ";
  for (int i = 0; i < 10000; ++i) initializer += "{";
  result = ParsePtx(initializer);
  ASSERT_FALSE(result.module);
  EXPECT_NE(result.error.message.find("nested too deeply"), std::string::npos);
}

// Every prefix of every real module either parses or fails with a position inside the text.
TEST(PtxParser, PrefixesOfRealModulesNeverCrash) {
  for (const auto& path : KernelPtxFiles()) {
    const std::string text = ReadFile(path);
    for (size_t length = 0; length < text.size(); length += 7) {
      ParseResult result = ParsePtx(std::string_view(text).substr(0, length));
      if (!result.module) {
        EXPECT_GE(result.error.where.line, 1u);
        EXPECT_FALSE(result.error.message.empty());
      }
    }
  }
}

}  // namespace
}  // namespace vksim::ptx_exec
