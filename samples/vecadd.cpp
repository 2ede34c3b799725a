// vecadd: the seed thesis's compute workload, A[i] = A[i] + B[i] on 16384 ints (shaders/
// vecadd.comp), checked element by element against the same loop on the CPU. An ordinary Vulkan
// program: run it with VK_DRIVER_FILES=<manifest> to pick the driver.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/sample_app.h"
#include "common/thesis_vecadd.h"

namespace {

constexpr uint32_t kElements = samples::kThesisVecaddElements;
constexpr uint32_t kWorkgroupSize = 64;  // local_size_x in vecadd.comp

samples::Outcome RunVecadd(samples::Context& context, const samples::Options& options) {
  const std::vector<uint32_t> spirv = samples::ReadSpirv(options.shader_dir + "/vecadd.comp.spv");
  const std::vector<VkDescriptorType> bindings(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const samples::ComputePipeline pipeline = context.CreateComputePipeline(spirv, bindings, 0);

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

  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, nullptr, kElements / kWorkgroupSize);
    // Make the shader's writes visible to the host's reads after the fence.
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(a);

  uint32_t mismatches = 0;
  for (uint32_t i = 0; i < kElements; ++i) {
    if (a_data[i] != expected[i]) {
      if (mismatches < 5) {
        std::printf("mismatch at %u: got %d, expected %d\n", i, a_data[i], expected[i]);
      }
      ++mismatches;
    }
  }
  std::printf("computed: A[i] = A[i] + B[i] for %u ints\n", kElements);
  for (const uint32_t i : {0u, 1u, 4097u, kElements - 1}) {
    std::printf("  A[%u] = %d (expected %d)\n", i, a_data[i], expected[i]);
  }
  if (mismatches != 0) std::printf("%u of %u elements wrong\n", mismatches, kElements);
  outcome.correct = mismatches == 0;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "vecadd", RunVecadd); }
