// Tests of the PTX executor (ptx_exec/program.h) on the SIMT machine: the four CUDA kernels of
// shaders/cuda, as nvcc and as clang compiled them, run on the inputs of kernel_workloads.h and
// must reproduce the CPU reference exactly (the same references the real-GPU runner checks,
// tests/ptx_exec/run_on_nvidia.sh); and what the executor does not run is refused by name.
#include "ptx_exec/program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "kernel_workloads.h"
#include "ptx_text.h"
#include "ptx_exec/scalar_rules.h"

namespace vksim::ptx_exec {
namespace {

struct KernelCase {
  std::string kernel;
  std::string compiler;
  uint32_t warp_width;
};

std::string CaseName(const testing::TestParamInfo<KernelCase>& info) {
  return info.param.kernel + "_" + info.param.compiler + "_warp" + std::to_string(info.param.warp_width);
}

class PtxKernels : public testing::TestWithParam<KernelCase> {};

TEST_P(PtxKernels, MatchTheCpuReference) {
  const KernelCase& c = GetParam();
  ptx_workloads::Workload workload;
  for (ptx_workloads::Workload& w : ptx_workloads::AllWorkloads()) {
    if (w.kernel == c.kernel) workload = w;
  }
  ASSERT_FALSE(workload.entry.empty());
  const std::string text =
      ReadFile(std::string(VKSIM_COMMITTED_PTX_DIR) + "/" + c.kernel + "." + c.compiler + ".ptx");
  PtxProgramOptions options;
  options.warp_width = c.warp_width;
  options.block_size = simt::Dim3{workload.block[0], workload.block[1], workload.block[2]};
  options.name = c.kernel + "." + c.compiler;
  PtxBuildResult built = BuildPtxProgram(text, workload.entry, options);
  ASSERT_TRUE(built.program) << built.error;

  std::vector<std::vector<uint32_t>> memory;
  for (const auto& buffer : workload.buffers) memory.push_back(buffer.initial);
  PtxLaunch launch;
  launch.program = built.program.get();
  launch.grid = simt::Dim3{workload.grid[0], workload.grid[1], workload.grid[2]};
  for (auto& words : memory) launch.arguments.push_back(PtxArgument::Buffer(words.data(), words.size() * 4));
  for (uint32_t value : workload.values) launch.arguments.push_back(PtxArgument::U32(value));
  PtxLaunchResult result = RunPtxKernel(launch);
  ASSERT_TRUE(result.error.empty()) << result.error;
  ASSERT_FALSE(result.fault) << result.fault.Describe();
  for (size_t b = 0; b < memory.size(); ++b) {
    const auto& expected = workload.buffers[b].expected;
    size_t wrong = 0;
    for (size_t i = 0; i < expected.size(); ++i) {
      if (memory[b][i] != expected[i] && wrong++ < 3) {
        ADD_FAILURE() << "buffer " << b << " word " << i << ": got " << memory[b][i] << ", expected "
                      << expected[i];
      }
    }
    EXPECT_EQ(wrong, 0u) << "buffer " << b;
  }
}

std::vector<KernelCase> AllCases() {
  std::vector<KernelCase> cases;
  for (const char* kernel : {"vec_add", "matmul", "warp_reduce", "histogram"}) {
    for (const char* compiler : {"nvcc", "clang"}) {
      cases.push_back({kernel, compiler, 32});
      // PTX kernels may assume 32-lane warps (warp_reduce's shuffles do); the others must not
      // care how the machine groups their threads.
      if (std::string(kernel) != "warp_reduce") {
        cases.push_back({kernel, compiler, 8});
        cases.push_back({kernel, compiler, 64});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(CommittedPtx, PtxKernels, testing::ValuesIn(AllCases()), CaseName);

std::string Kernel(const std::string& body) {
  return ".version 9.0\n.target sm_90\n.address_size 64\n.visible .entry k(.param .u64 out)\n{\n"
         ".reg .pred %p<4>;\n.reg .b32 %r<8>;\n.reg .f32 %f<8>;\n.reg .b64 %rd<8>;\n" +
         body + "\n}\n";
}

// Runs a one-warp kernel whose first parameter is a buffer of 32 words and returns it.
std::vector<uint32_t> RunOneWarp(const std::string& body, std::string* error = nullptr) {
  PtxProgramOptions options;
  options.block_size = simt::Dim3{32, 1, 1};
  PtxBuildResult built = BuildPtxProgram(Kernel(body), "k", options);
  if (!built.program) {
    if (error != nullptr) *error = built.error;
    return {};
  }
  std::vector<uint32_t> out(32, 0xdeadbeefu);
  PtxLaunch launch;
  launch.program = built.program.get();
  launch.arguments.push_back(PtxArgument::Buffer(out.data(), out.size() * 4));
  PtxLaunchResult result = RunPtxKernel(launch);
  EXPECT_FALSE(result.fault) << result.fault.Describe();
  return out;
}

// Each lane writes `value` (a register) to out[lane].
const char* kStoreR2 = R"(
  ld.param.u64 %rd1, [out];
  mov.u32 %r1, %tid.x;
  mul.wide.u32 %rd2, %r1, 4;
  add.s64 %rd3, %rd1, %rd2;
  st.global.u32 [%rd3], %r2;
  ret;)";

TEST(PtxExecutor, DivergentBranchesReconverge) {
  // Odd lanes add 100, even lanes 200, then all add 1 after the join: an unstructured
  // if/else written the way nvcc writes it.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  and.b32 %r3, %r1, 1;
  setp.eq.s32 %p1, %r3, 0;
  @%p1 bra $L__even;
  add.s32 %r2, %r1, 100;
  bra.uni $L__join;
$L__even:
  add.s32 %r2, %r1, 200;
$L__join:
  add.s32 %r2, %r2, 1;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(out[l], l + (l % 2 == 0 ? 201u : 101u)) << l;
}

TEST(PtxExecutor, LoopsRunPerLaneTripCounts) {
  // Lane l sums 0..l-1 in a do-while loop with a lane-dependent trip count.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  mov.u32 %r2, 0;
  mov.u32 %r4, 0;
  setp.eq.s32 %p2, %r1, 0;
  @%p2 bra $L__done;
$L__loop:
  add.s32 %r2, %r2, %r4;
  add.s32 %r4, %r4, 1;
  setp.lt.u32 %p1, %r4, %r1;
  @%p1 bra $L__loop;
$L__done:
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(out[l], l == 0 ? 0u : l * (l - 1) / 2) << l;
}

TEST(PtxExecutor, LanesLeavingATopTestedLoopWaitForTheOthers) {
  // Lane l runs the loop l times; the exit test is at the top and the exit block comes after
  // the body, as the translator writes loops. Every lane must be back (activemask full) and
  // a barrier after the loop must see the whole warp, before any lane goes on.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  mov.u32 %r4, 0;
$L__head:
  setp.ge.u32 %p1, %r4, %r1;
  @%p1 bra $L__exit;
  add.s32 %r4, %r4, 1;
  bra $L__head;
$L__exit:
  bar.sync 0;
  activemask.b32 %r2;
  add.u32 %r2, %r2, %r4;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(out[l], 0xffffffffu + l) << l;
}

TEST(PtxExecutor, PredicatedInstructionsAndSelp) {
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  setp.gt.u32 %p1, %r1, 15;
  mov.u32 %r2, 7;
  @%p1 mov.u32 %r2, 9;
  @!%p1 add.s32 %r2, %r2, %r1;
  selp.b32 %r5, 1000, 0, %p1;
  add.s32 %r2, %r2, %r5;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(out[l], l > 15 ? 1009u : 7u + l) << l;
}

TEST(PtxExecutor, ShuffleVoteAndSpecialRegisters) {
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %laneid;
  shfl.sync.bfly.b32 %r2|%p1, %r1, 1, 31, -1;
  setp.lt.u32 %p2, %r1, 4;
  vote.sync.ballot.b32 %r3, %p2, -1;
  add.s32 %r2, %r2, %r3;
  mov.u32 %r1, %tid.x;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(out[l], (l ^ 1u) + 0xfu) << l;
}

TEST(PtxExecutor, OutOfBoundsStoresAreDroppedAndLoadsReadZero) {
  const std::vector<uint32_t> out = RunOneWarp(R"(
  ld.param.u64 %rd1, [out];
  mov.u32 %r1, %tid.x;
  add.s32 %r3, %r1, 1;
  mul.wide.u32 %rd2, %r3, 4;
  add.s64 %rd3, %rd1, %rd2;
  ld.global.u32 %r2, [%rd3];
  mul.wide.u32 %rd4, %r1, 4;
  add.s64 %rd5, %rd1, %rd4;
  add.s64 %rd6, %rd5, 1024;
  st.global.u32 [%rd6], %r1;
  add.s32 %r2, %r2, 1;
  st.global.u32 [%rd5], %r2;
  ret;)");
  ASSERT_EQ(out.size(), 32u);
  // Lane 31 read past the end (0) and every lane's store 1 KiB past the buffer was dropped.
  EXPECT_EQ(out[31], 1u);
}

TEST(PtxExecutor, BitFieldAndByteInstructions) {
  // r2 = bfe.u32(tid * 0x01010101, 4, 8) + bfi(tid, 0xf0f0f0f0, 8, 4) + prmt(tid, 0x77665544,
  // 0x5140) + mul24.lo(tid | 0x01000000, 3) + sad(tid, 16, 1) + bfind(tid): each against
  // ptx_exec/scalar_rules.h on the host.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  mul.lo.s32 %r3, %r1, 16843009;
  bfe.u32 %r2, %r3, 4, 8;
  bfi.b32 %r4, %r1, -252645136, 8, 4;
  add.s32 %r2, %r2, %r4;
  prmt.b32 %r4, %r1, 2003195204, 20800;
  add.s32 %r2, %r2, %r4;
  or.b32 %r5, %r1, 16777216;
  mul24.lo.u32 %r4, %r5, 3;
  add.s32 %r2, %r2, %r4;
  sad.u32 %r4, %r1, 16, 1;
  add.s32 %r2, %r2, %r4;
  bfind.u32 %r4, %r1;
  add.s32 %r2, %r2, %r4;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) {
    const uint32_t expected = BitFieldExtract<uint32_t>(l * 0x01010101u, 4, 8) +
                              BitFieldInsert<uint32_t>(l, 0xf0f0f0f0u, 8, 4) +
                              Permute(l, 0x77665544u, 0x5140u) + Mul24<uint32_t>(l | 0x01000000u, 3, false) +
                              Sad<uint32_t>(l, 16, 1) + FindMostSignificantBit<uint32_t>(l, false);
    EXPECT_EQ(out[l], expected) << l;
  }
}

TEST(PtxExecutor, ApproximateFunctionsAreWithinTheirBounds) {
  // ex2.approx.f32 of tid/8, stored as float bits; documented bound: 2 ulp.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  cvt.rn.f32.u32 %f1, %r1;
  mul.f32 %f1, %f1, 0f3E000000;
  ex2.approx.f32 %f2, %f1;
  lg2.approx.f32 %f3, %f2;
  sub.f32 %f4, %f3, %f1;
  abs.f32 %f4, %f4;
  setp.lt.f32 %p1, %f4, 0f35800000;
  selp.b32 %r6, 0, 1, %p1;
  mov.b32 %r2, %f2;
  add.s32 %r2, %r2, %r6;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (uint32_t l = 0; l < 32; ++l) {
    float got;
    std::memcpy(&got, &out[l], 4);
    const double exact = std::exp2(l / 8.0);
    // Within 2 ulp (and lg2 of it within 2^-20 of the input, else the kernel added 1 to the bits).
    EXPECT_LE(std::fabs(got - exact), 2 * std::fabs(std::nextafter(static_cast<float>(exact), INFINITY) - static_cast<float>(exact))) << l;
  }
}

TEST(PtxExecutor, RoundingToIntegralFloats) {
  // cvt.rmi/.rpi/.rzi/.rni.f32.f32 of (tid - 16) * 0.75: floor, ceil, trunc, nearest even,
  // packed as four signed bytes of the results.
  const std::vector<uint32_t> out = RunOneWarp(std::string(R"(
  mov.u32 %r1, %tid.x;
  sub.s32 %r1, %r1, 16;
  cvt.rn.f32.s32 %f1, %r1;
  mul.f32 %f1, %f1, 0f3F400000;
  cvt.rmi.f32.f32 %f2, %f1;
  cvt.rpi.f32.f32 %f3, %f1;
  cvt.rzi.f32.f32 %f4, %f1;
  cvt.rni.f32.f32 %f5, %f1;
  cvt.rzi.s32.f32 %r3, %f2;
  cvt.rzi.s32.f32 %r4, %f3;
  cvt.rzi.s32.f32 %r5, %f4;
  cvt.rzi.s32.f32 %r6, %f5;
  and.b32 %r3, %r3, 255;
  and.b32 %r4, %r4, 255;
  and.b32 %r5, %r5, 255;
  and.b32 %r6, %r6, 255;
  shl.b32 %r4, %r4, 8;
  shl.b32 %r5, %r5, 16;
  shl.b32 %r6, %r6, 24;
  or.b32 %r2, %r3, %r4;
  or.b32 %r2, %r2, %r5;
  or.b32 %r2, %r2, %r6;
)") + kStoreR2);
  ASSERT_EQ(out.size(), 32u);
  for (int l = 0; l < 32; ++l) {
    const float x = static_cast<float>(l - 16) * 0.75f;
    const auto byte = [](float v) { return static_cast<uint32_t>(static_cast<int32_t>(v)) & 0xffu; };
    const uint32_t expected = byte(std::floor(x)) | byte(std::ceil(x)) << 8 | byte(std::trunc(x)) << 16 |
                              byte(std::nearbyint(x)) << 24;
    EXPECT_EQ(out[l], expected) << "lane " << l << " x " << x;
  }
}

TEST(PtxExecutor, UnsupportedInstructionsAreRefusedByName) {
  std::string error;
  RunOneWarp("  lop3.b32 %r1, %r2, %r3, %r4, 0x96;\n  ret;", &error);
  EXPECT_NE(error.find("lop3.b32"), std::string::npos) << error;
  EXPECT_NE(error.find("not supported yet"), std::string::npos) << error;
  RunOneWarp("  add.rz.f32 %f1, %f2, %f3;\n  ret;", &error);
  EXPECT_NE(error.find("add.rz.f32"), std::string::npos) << error;
  RunOneWarp("  mov.u32 %r1, %clock;\n  ret;", &error);
  EXPECT_NE(error.find("special register"), std::string::npos) << error;
}

TEST(PtxExecutor, EndlessLoopsMeetTheWatchdog) {
  PtxProgramOptions options;
  options.block_size = simt::Dim3{32, 1, 1};
  PtxBuildResult built = BuildPtxProgram(Kernel("$L__spin:\n  bra.uni $L__spin;\n  ret;"), "k", options);
  ASSERT_TRUE(built.program) << built.error;
  std::vector<uint32_t> out(32);
  simt::MachineConfig machine = simt::DefaultMachineConfig();
  machine.instruction_budget = 10000;
  PtxLaunch launch;
  launch.program = built.program.get();
  launch.machine = &machine;
  launch.arguments.push_back(PtxArgument::Buffer(out.data(), out.size() * 4));
  PtxLaunchResult result = RunPtxKernel(launch);
  EXPECT_EQ(result.fault.kind, simt::FaultKind::kInstructionBudgetExceeded) << result.fault.Describe();
}

TEST(PtxExecutor, EmptyKernelsAndFinalLabelsReturn) {
  for (const char* body : {"", "  bra.uni $L__end;\n$L__end:"}) {
    SCOPED_TRACE(body);
    const std::vector<uint32_t> out = RunOneWarp(body);
    ASSERT_EQ(out.size(), 32u);
    EXPECT_EQ(out[0], 0xdeadbeefu);  // nothing stored
  }
}

TEST(PtxExecutor, ArgumentsMustFitTheParameters) {
  PtxProgramOptions options;
  PtxBuildResult built = BuildPtxProgram(Kernel("  ret;"), "k", options);
  ASSERT_TRUE(built.program) << built.error;
  PtxLaunch launch;
  launch.program = built.program.get();
  EXPECT_NE(RunPtxKernel(launch).error.find("takes 1 parameters"), std::string::npos);
  launch.arguments.push_back(PtxArgument::U32(5));
  EXPECT_NE(RunPtxKernel(launch).error.find("takes 8 bytes"), std::string::npos);
}

}  // namespace
}  // namespace vksim::ptx_exec
