// Tests of the PTX decoder (ptx_exec/decode.h): every instruction nvcc and clang write for the
// CUDA kernels decodes to the operation and modifiers it means; unknown opcodes, modifiers,
// registers and labels are refused by name and position; and reconvergence points (immediate
// post-dominators) are right for diamonds, loops, early exits and the kernels themselves.
#include "ptx_exec/decode.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ptx_exec/parser.h"
#include "ptx_text.h"

namespace vksim::ptx_exec {
namespace {

DecodeResult ParseAndDecode(std::string_view text) {
  ParseResult parsed = ParsePtx(text);
  EXPECT_TRUE(parsed.module) << parsed.error.ToString();
  if (!parsed.module) return {};
  return DecodeModule(*parsed.module);
}

DecodedModule DecodeOrFail(std::string_view text) {
  DecodeResult result = ParseAndDecode(text);
  EXPECT_TRUE(result.module) << result.error.ToString();
  return result.module.value_or(DecodedModule{});
}

std::string Kernel(std::string_view body) {
  return std::string(".version 9.0\n.target sm_90\n.address_size 64\n.visible .entry k(.param "
                     ".u64 k_param_0)\n{\n.reg .pred %p<4>;\n.reg .b32 %r<8>;\n.reg .f32 "
                     "%f<8>;\n.reg .b64 %rd<8>;\n.shared .align 4 .b8 tile[64];\n") +
         std::string(body) + "\n}\n";
}

TEST(PtxDecoder, EveryKernelPtxDecodes) {
  int files = 0;
  for (const char* dir : {VKSIM_COMMITTED_PTX_DIR, VKSIM_BUILT_PTX_DIR}) {
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".ptx") continue;
      SCOPED_TRACE(entry.path().string());
      DecodeResult result = ParseAndDecode(ReadFile(entry.path()));
      ASSERT_TRUE(result.module) << result.error.ToString();
      ASSERT_EQ(result.module->functions.size(), 1u);
      const FunctionCode& kernel = result.module->functions[0];
      EXPECT_TRUE(kernel.is_entry);
      EXPECT_FALSE(kernel.blocks.empty());
      ++files;
    }
  }
  EXPECT_GE(files, 8);
}

TEST(PtxDecoder, ModifiersOfTheThesisKernel) {
  DecodedModule module =
      DecodeOrFail(ReadFile(std::string(VKSIM_COMMITTED_PTX_DIR) + "/vec_add.nvcc.ptx"));
  const FunctionCode* kernel = module.FindFunction("_Z7vec_addPiS_");
  ASSERT_NE(kernel, nullptr);
  ASSERT_EQ(kernel->variables.size(), 2u);
  EXPECT_TRUE(kernel->variables[1].is_parameter);
  EXPECT_EQ(kernel->variables[1].bytes, 8u);
  const std::vector<DecodedInstruction>& code = kernel->instructions;
  ASSERT_EQ(code.size(), 13u);
  EXPECT_EQ(code[0].operation, Operation::kLd);
  EXPECT_EQ(code[0].space, StateSpace::kParam);
  EXPECT_EQ(code[0].type, ScalarType::kU64);
  EXPECT_EQ(code[0].operands[1].symbol, "_Z7vec_addPiS__param_0");
  EXPECT_EQ(code[2].operation, Operation::kCvta);
  EXPECT_TRUE(code[2].cvta_to);
  EXPECT_EQ(code[2].space, StateSpace::kGlobal);
  EXPECT_EQ(code[4].operation, Operation::kMov);
  EXPECT_EQ(code[4].operands[1].kind, DecodedOperand::Kind::kSpecial);
  EXPECT_EQ(code[4].operands[1].special, SpecialRegister::kCtaid);
  EXPECT_EQ(code[4].operands[1].component, 0);
  EXPECT_EQ(code[5].operation, Operation::kMul);
  EXPECT_EQ(code[5].mul_mode, MulMode::kWide);
  EXPECT_EQ(code[5].type, ScalarType::kS32);
  EXPECT_EQ(code[12].operation, Operation::kRet);
  ASSERT_EQ(kernel->blocks.size(), 1u);
  EXPECT_TRUE(kernel->blocks[0].successors.empty());
}

TEST(PtxDecoder, ArithmeticAndComparisonModifiers) {
  DecodedModule module = DecodeOrFail(Kernel(R"(
  add.sat.s32 %r1, %r2, %r3;
  mul.hi.u32 %r1, %r2, %r3;
  mad.lo.s32 %r1, %r2, 3, %r3;
  fma.rn.ftz.sat.f32 %f1, %f2, %f3, %f4;
  div.full.f32 %f1, %f2, %f3;
  div.rn.f32 %f1, %f2, %f3;
  div.approx.ftz.f32 %f1, %f2, %f3;
  cvt.rzi.s32.f32 %r1, %f1;
  cvt.rn.sat.f32.s32 %f1, %r1;
  cvt.u64.u32 %rd1, %r1;
  setp.ltu.and.ftz.f32 %p1, %f1, %f2, !%p2;
  setp.lo.u32 %p1|%p2, %r1, %r2;
  ex2.approx.ftz.f32 %f1, %f2;
  shfl.sync.bfly.b32 %r1|%p1, %r2, 1, 31, -1;
  vote.sync.ballot.b32 %r1, %p1, -1;
  atom.shared.cas.b32 %r1, [tile+4], %r2, %r3;
  red.global.add.f32 [%rd1], %f1;
  bar.sync 0;
  barrier.sync.aligned 1, 64;
  bar.warp.sync -1;
  membar.gl;
  fence.acq_rel.gpu;
  prmt.b32.f4e %r1, %r2, %r3, %r4;
  activemask.b32 %r1;
  ret;
)"));
  const std::vector<DecodedInstruction>& c = module.functions.at(0).instructions;
  ASSERT_EQ(c.size(), 25u);
  EXPECT_TRUE(c[0].sat);
  EXPECT_EQ(c[1].mul_mode, MulMode::kHi);
  EXPECT_EQ(c[2].operands[2].kind, DecodedOperand::Kind::kImmediate);
  EXPECT_EQ(c[3].rounding, Rounding::kRn);
  EXPECT_TRUE(c[3].ftz && c[3].sat);
  EXPECT_TRUE(c[4].full);
  EXPECT_EQ(c[5].rounding, Rounding::kRn);
  EXPECT_TRUE(c[6].approx && c[6].ftz);
  EXPECT_EQ(c[7].rounding, Rounding::kRzi);
  EXPECT_EQ(c[7].type, ScalarType::kS32);
  EXPECT_EQ(c[7].source_type, ScalarType::kF32);
  EXPECT_TRUE(c[8].sat);
  EXPECT_EQ(c[9].source_type, ScalarType::kU32);
  EXPECT_EQ(c[10].compare, CompareOp::kLtu);
  EXPECT_EQ(c[10].combine, BoolOp::kAnd);
  EXPECT_TRUE(c[10].operands[3].negated);
  EXPECT_EQ(c[11].compare, CompareOp::kLo);
  EXPECT_EQ(c[11].operands[0].elements.size(), 2u);
  EXPECT_TRUE(c[12].approx);
  EXPECT_EQ(c[13].shuffle, ShuffleMode::kBfly);
  EXPECT_TRUE(c[13].sync);
  EXPECT_EQ(c[14].vote, VoteMode::kBallot);
  EXPECT_EQ(c[15].atomic, AtomicOp::kCas);
  EXPECT_EQ(c[15].space, StateSpace::kShared);
  EXPECT_EQ(c[15].operands[1].symbol, "tile");
  EXPECT_EQ(c[15].operands[1].bits, 4u);
  EXPECT_EQ(c[16].operation, Operation::kRed);
  EXPECT_EQ(c[17].operation, Operation::kBarSync);
  EXPECT_EQ(c[18].operation, Operation::kBarSync);
  EXPECT_TRUE(c[18].aligned);
  EXPECT_TRUE(c[19].warp_barrier);
  EXPECT_EQ(c[20].scope, MemoryScope::kGpu);
  EXPECT_EQ(c[21].order, MemoryOrder::kAcqRel);
  EXPECT_EQ(c[22].permute, PermuteMode::kF4e);
  EXPECT_EQ(c[23].operation, Operation::kActivemask);
}

struct BadInstruction {
  const char* body;
  const char* message_part;
};

class PtxDecodeErrors : public testing::TestWithParam<BadInstruction> {};

TEST_P(PtxDecodeErrors, NameTheProblemAndWhere) {
  const std::string text = Kernel(GetParam().body);
  DecodeResult result = ParseAndDecode(text);
  ASSERT_FALSE(result.module);
  // The bad instruction is the first line of the body: line 11 of Kernel()'s text.
  EXPECT_EQ(result.error.where.line, 11u) << result.error.ToString();
  EXPECT_NE(result.error.message.find(GetParam().message_part), std::string::npos)
      << result.error.ToString();
}

INSTANTIATE_TEST_SUITE_P(
    Refused, PtxDecodeErrors,
    testing::Values(
        BadInstruction{"frobnicate.b32 %r1;", "unsupported instruction frobnicate"},
        BadInstruction{"add.foo.s32 %r1, %r2, %r3;", "unsupported modifier .foo on add.foo.s32"},
        BadInstruction{"add.s32 %r1, %r2, %r99;", "unknown register %r99"},
        BadInstruction{"add.s32 %r1, %r2;", "takes 3 operands, found 2"},
        BadInstruction{"mul.s32 %r1, %r2, %r3;", "needs .lo, .hi or .wide"},
        BadInstruction{"bra $L__missing;", "unknown label $L__missing"},
        BadInstruction{"@%r1 bra $L;\n$L: ret;", "is not .pred"},
        BadInstruction{"ld.global.u32 %r1, %rd1;", "must be an address"},
        BadInstruction{"add.s32.u32 %r1, %r2, %r3;", "type modifier(s), found 2"},
        BadInstruction{"fma.f32 %f1, %f2, %f3, %f4;", "needs a rounding modifier"},
        BadInstruction{"sin.f32 %f1, %f2;", "needs .approx"},
        BadInstruction{"mov.u32 %r1, %tid;", "needs a component"},
        BadInstruction{"call.uni nowhere, ();", "unknown function nowhere"},
        BadInstruction{"mov.u64 %rd1, nothing;", "unknown symbol nothing"}));

TEST(PtxDecoder, RegisterLimitIsEnforced) {
  DecodeResult result = ParseAndDecode(
      ".version 9.0\n.target sm_90\n.address_size 64\n.entry k()\n{\n.reg .b32 %r<16777216>;\n"
      "ret;\n}\n");
  ASSERT_FALSE(result.module);
  EXPECT_NE(result.error.message.find("registers"), std::string::npos);
}

// Reconvergence: the CFGs below are given as successor lists.
TEST(PtxPostDominators, DiamondLoopAndEarlyExit) {
  // 0 -> {1, 2}, 1 -> 3, 2 -> 3, 3 -> exit: the diamond meets at 3.
  EXPECT_EQ(ImmediatePostDominators({{1, 2}, {3}, {3}, {}}),
            (std::vector<uint32_t>{3, 3, 3, kExitBlock}));
  // A loop 1 -> {1, 2} after 0: the loop's exit block 2 post-dominates it.
  EXPECT_EQ(ImmediatePostDominators({{1}, {1, 2}, {}}),
            (std::vector<uint32_t>{1, 2, kExitBlock}));
  // An early return: 0 -> {1, 2}, 1 returns, 2 -> 3, 3 returns: only the exit is common.
  EXPECT_EQ(ImmediatePostDominators({{1, 2}, {}, {3}, {}}),
            (std::vector<uint32_t>{kExitBlock, kExitBlock, 3, kExitBlock}));
  // An endless loop (1 -> 1) never reaches the exit: it has no reconvergence point, and the
  // branch into it reconverges where the lanes that leave meet (2); the others never come.
  EXPECT_EQ(ImmediatePostDominators({{1, 2}, {1}, {}}),
            (std::vector<uint32_t>{2, kExitBlock, kExitBlock}));
  // Nested: 0 -> {1, 4}; 1 -> {2, 3}; 2 -> 3; 3 -> 4; 4 exit.
  EXPECT_EQ(ImmediatePostDominators({{1, 4}, {2, 3}, {3}, {4}, {}}),
            (std::vector<uint32_t>{4, 3, 3, 4, kExitBlock}));
}

TEST(PtxPostDominators, GuardedBranchesOfAKernel) {
  DecodedModule module = DecodeOrFail(Kernel(R"(
  setp.eq.s32 %p1, %r1, 0;
  @%p1 bra $L__else;
  add.s32 %r2, %r2, 1;
  bra.uni $L__join;
$L__else:
  add.s32 %r2, %r2, 2;
$L__join:
  setp.lt.s32 %p2, %r2, 10;
  @%p2 bra $L__join;
  @%p3 ret;
  add.s32 %r3, %r3, 1;
  ret;
)"));
  const FunctionCode& code = module.functions.at(0);
  // Blocks: 0 [setp, @bra], 1 [add, bra.uni], 2 else [add], 3 join [setp, @bra],
  // 4 [@ret], 5 [add, ret].
  ASSERT_EQ(code.blocks.size(), 6u);
  EXPECT_EQ(code.blocks[0].successors, (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(code.blocks[0].immediate_post_dominator, 3u);
  EXPECT_EQ(code.blocks[3].successors, (std::vector<uint32_t>{3, 4}));
  EXPECT_EQ(code.blocks[3].immediate_post_dominator, 4u);
  EXPECT_EQ(code.blocks[4].successors, (std::vector<uint32_t>{5, kExitBlock}));
  EXPECT_EQ(code.blocks[4].immediate_post_dominator, kExitBlock);
  EXPECT_TRUE(code.blocks[5].successors.empty());
}

TEST(PtxPostDominators, MatmulLoopReconvergesAfterTheLoop) {
  DecodedModule module =
      DecodeOrFail(ReadFile(std::string(VKSIM_COMMITTED_PTX_DIR) + "/matmul.nvcc.ptx"));
  const FunctionCode& code = module.functions.at(0);
  // Every block that branches has a reconvergence point inside the kernel or at its exit, and
  // that point is never the block itself.
  for (size_t b = 0; b < code.blocks.size(); ++b) {
    const BasicBlock& block = code.blocks[b];
    if (block.successors.size() < 2) continue;
    EXPECT_NE(block.immediate_post_dominator, b);
    if (block.immediate_post_dominator != kExitBlock) {
      EXPECT_LT(block.immediate_post_dominator, code.blocks.size());
    }
  }
  // The first guarded branch skips the whole loop ("@%p1 bra $L__BB0_7"): it reconverges at
  // $L__BB0_7, the block after the loop.
  const DecodedInstruction& skip = code.instructions[code.blocks[0].end - 1];
  ASSERT_EQ(skip.operation, Operation::kBra);
  const uint32_t after_loop = code.block_of_instruction[skip.operands[0].label];
  EXPECT_EQ(code.blocks[0].immediate_post_dominator, after_loop);
}

}  // namespace
}  // namespace vksim::ptx_exec
