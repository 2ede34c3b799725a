// The SPIR-V -> PTX translator (spirv_to_ptx/translate.h): the kernel interface it declares for
// real shaders (buffers by set and binding, push constants, runtime-array sizes, the workgroup
// size), refusals that name the instruction, and translated kernels run on the PTX executor
// directly (no Vulkan) against results computed here.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "ptx_exec/program.h"
#include "spirv_to_ptx/translate.h"

namespace vksim::spirv_to_ptx {
namespace {

std::vector<uint32_t> ReadSpirv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

Translation Translate(const std::string& path) {
  const std::vector<uint32_t> words = ReadSpirv(path);
  EXPECT_FALSE(words.empty()) << path;
  return TranslateCompute(words, "main", {});
}

// The translation of `path` built into a PTX program (the test fails when either step does).
std::shared_ptr<const ptx_exec::Program> BuildTranslated(const std::string& path, Translation* t) {
  *t = Translate(path);
  EXPECT_EQ(t->error, "");
  ptx_exec::PtxProgramOptions options;
  options.block_size = {t->block_size[0], t->block_size[1], t->block_size[2]};
  ptx_exec::PtxBuildResult built = ptx_exec::BuildPtxProgram(t->ptx, t->kernel_name, options);
  EXPECT_NE(built.program, nullptr) << built.error << "\n" << t->ptx;
  return built.program;
}

TEST(SpirvToPtx, VecAddDeclaresOnePointerPerBindingAndItsWorkgroupSize) {
  const Translation t = Translate(VKSIM_SAMPLE_SPV_DIR "/vecadd.comp.spv");
  ASSERT_EQ(t.error, "");
  ASSERT_EQ(t.parameters.size(), 2u);
  EXPECT_EQ(t.parameters[0].kind, KernelParameter::Kind::kBuffer);
  EXPECT_EQ(t.parameters[0].binding, 0u);
  EXPECT_EQ(t.parameters[1].binding, 1u);
  EXPECT_EQ(t.block_size[0], 64u);
  EXPECT_NE(t.ptx.find(".reqntid 64, 1, 1"), std::string::npos);
  EXPECT_NE(t.ptx.find(".param .u64 set0_binding0"), std::string::npos);
}

TEST(SpirvToPtx, PushConstantsAreOneParameterOfTheBlocksSize) {
  const Translation t = Translate(VKSIM_SAMPLE_SPV_DIR "/matmul.comp.spv");
  ASSERT_EQ(t.error, "");
  ASSERT_EQ(t.parameters.size(), 4u);
  EXPECT_EQ(t.parameters[3].kind, KernelParameter::Kind::kPushConstants);
  EXPECT_EQ(t.parameters[3].bytes, 12u);  // uint m, n, k
  EXPECT_NE(t.ptx.find(".param .align 16 .b8 push_constants[12]"), std::string::npos);
}

TEST(SpirvToPtx, ArrayLengthReadsTheRangesSize) {
  const Translation t = Translate(VKSIM_TEST_SPV_DIR "/histogram.comp.spv");
  ASSERT_EQ(t.error, "");
  bool has_bytes = false;
  for (const KernelParameter& p : t.parameters) has_bytes |= p.kind == KernelParameter::Kind::kBufferBytes;
  EXPECT_TRUE(has_bytes);
}

TEST(SpirvToPtx, RefusalsNameWhatCannotBeTranslated) {
  EXPECT_NE(Translate(VKSIM_OWN_SPV_DIR "/image_atomic.comp.spv").error.find("image atomics"), std::string::npos);
  EXPECT_NE(TranslateCompute(std::vector<uint32_t>{1, 2, 3}, "main", {}).error.find("cannot be parsed"),
            std::string::npos);
}

TEST(SpirvToPtx, StorageImagesBecomeSurfaceAccesses) {
  // An r32f storage image is a .u64 surface handle and its texel a raw 4-byte suld at x * 4.
  const Translation t = Translate(VKSIM_OWN_SPV_DIR "/storage_image.comp.spv");
  ASSERT_EQ(t.error, "");
  ASSERT_EQ(t.parameters.size(), 2u);
  EXPECT_EQ(t.parameters[1].kind, KernelParameter::Kind::kStorageImage);  // after the buffers
  EXPECT_EQ(t.parameters[1].binding, 0u);
  EXPECT_NE(t.ptx.find("suld.b.2d.b32.zero"), std::string::npos) << t.ptx;
  EXPECT_NE(t.ptx.find("mul.lo.s32"), std::string::npos) << t.ptx;  // x as a byte offset
}

TEST(SpirvToPtx, PointersLoadedFromMemoryAreGlobalAddresses) {
  // Buffer device addresses (a linked list, pointers in push constants, a pointer made from an
  // integer): the pointer's address is loaded as .u64 and used as a .global address.
  const Translation t = Translate(VKSIM_TEST_SPV_DIR "/device_address.comp.spv");
  ASSERT_EQ(t.error, "");
  EXPECT_NE(t.ptx.find("ld.param.u64"), std::string::npos);
  EXPECT_NE(t.ptx.find("ld.global.u64"), std::string::npos);  // n = n.next
}

TEST(SpirvToPtx, TranslatedVecAddRunsOnThePtxExecutor) {
  Translation t;
  const std::shared_ptr<const ptx_exec::Program> program = BuildTranslated(VKSIM_SAMPLE_SPV_DIR "/vecadd.comp.spv", &t);
  ASSERT_NE(program, nullptr);
  constexpr int kCount = 64 * 5;
  std::vector<int32_t> a(kCount), b(kCount);
  for (int i = 0; i < kCount; ++i) {
    a[i] = i * 7 - 100;
    b[i] = 1000 - i * i;
  }
  std::vector<int32_t> expected(kCount);
  for (int i = 0; i < kCount; ++i) expected[i] = a[i] + b[i];
  ptx_exec::PtxLaunch launch;
  launch.program = program.get();
  launch.grid = {kCount / 64, 1, 1};
  launch.arguments = {ptx_exec::PtxArgument::Buffer(a.data(), a.size() * 4),
                      ptx_exec::PtxArgument::Buffer(b.data(), b.size() * 4)};
  const ptx_exec::PtxLaunchResult result = ptx_exec::RunPtxKernel(launch);
  ASSERT_FALSE(result.fault) << result.fault.Describe();
  ASSERT_EQ(result.error, "");
  EXPECT_EQ(a, expected);
}

TEST(SpirvToPtx, TranslatedReductionBuildsWithItsSharedMemory) {
  // reduction.comp: shared memory, barriers, a loop with phis, push constants.
  Translation t;
  const std::shared_ptr<const ptx_exec::Program> program = BuildTranslated(VKSIM_SAMPLE_SPV_DIR "/reduction.comp.spv", &t);
  ASSERT_NE(program, nullptr);
  EXPECT_GE(ptx_exec::GetPtxProgramInfo(*program).shared_bytes, 4u * t.block_size[0]);
}

}  // namespace
}  // namespace vksim::spirv_to_ptx
