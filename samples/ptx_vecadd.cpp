// ptx_vecadd: the seed thesis's mode - a shader module whose code is PTX text. Runs the thesis's
// CUDA vector add (shaders/cuda/vec_add.cu, entry _Z7vec_addPiS_: A[i] = A[i] + B[i], the
// element chosen by the block index) as nvcc and as clang compiled it, on 16384 ints in 16384
// workgroups of one thread, as the thesis did, and checks every element against the CPU. Only
// vksim runs PTX modules (vulkan/ptx_pipeline.h: set 0 binding i is the kernel's pointer
// parameter i); other drivers reject them at vkCreateShaderModule or vkCreateComputePipelines.
// The PTX files are the committed ones, copied next to the SPIR-V (<shader-dir>/ptx/).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/sample_app.h"
#include "common/thesis_vecadd.h"

namespace {

constexpr uint32_t kElements = samples::kThesisVecaddElements;

// PTX text as shader code: the bytes, NUL-padded to whole words (codeSize % 4 == 0).
std::vector<uint32_t> ReadPtxAsWords(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw samples::SampleError("cannot open " + path + " (see --shader-dir)");
  std::stringstream text;
  text << file.rdbuf();
  const std::string bytes = text.str();
  std::vector<uint32_t> words((bytes.size() + 4) / 4, 0);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  return words;
}

bool RunOne(samples::Context& context, const samples::Options& options, const char* compiler,
            samples::Outcome& outcome) {
  const std::vector<uint32_t> ptx =
      ReadPtxAsWords(options.shader_dir + "/ptx/vec_add." + compiler + ".ptx");
  const std::vector<VkDescriptorType> bindings(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const samples::ComputePipeline pipeline =
      context.CreateComputePipeline(ptx, bindings, 0, {}, "_Z7vec_addPiS_");
  const VkDeviceSize bytes = kElements * sizeof(int32_t);
  const samples::HostBuffer a = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer b = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindBuffers(pipeline, bindings, {&a, &b});
  auto* a_data = static_cast<int32_t*>(a.mapped);
  auto* b_data = static_cast<int32_t*>(b.mapped);
  std::vector<int32_t> expected;
  samples::FillThesisVecaddInputs(a_data, b_data, expected);
  context.FlushToDevice(a);
  context.FlushToDevice(b);
  outcome.dispatch_ms += context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, nullptr, kElements);  // one thread per block
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(a);
  samples::MismatchReport report(compiler);
  for (uint32_t i = 0; i < kElements; ++i) report.Expect(i, a_data[i], expected[i]);
  std::printf("computed with %s's PTX: A[i] = A[i] + B[i] for %u ints; A[4097] = %d (expected %d)\n",
              compiler, kElements, a_data[4097], expected[4097]);
  return report.Summarize(kElements);
}

samples::Outcome RunPtxVecadd(samples::Context& context, const samples::Options& options) {
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  const bool nvcc = RunOne(context, options, "nvcc", outcome);
  const bool clang = RunOne(context, options, "clang", outcome);
  outcome.correct = nvcc && clang;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "ptx_vecadd", RunPtxVecadd); }
