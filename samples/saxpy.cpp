// saxpy: y = a * x + y on floats (shaders/saxpy.comp), with the scale and the element count
// passed as push constants. The count is not a multiple of the workgroup size and the y buffer
// carries guard elements past the end, so the run also checks that the shader's bounds test
// leaves memory it must not touch alone. Checked against the CPU within a small tolerance (the
// driver may or may not fuse the multiply-add).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kElements = 100000;
constexpr uint32_t kGuardElements = 64;  // past the end of y: must keep their sentinel value
constexpr uint32_t kWorkgroupSize = 64;  // local_size_x in saxpy.comp
constexpr float kSentinel = -12345.0f;

struct PushConstants {  // layout(push_constant) in saxpy.comp
  float a;
  uint32_t n;
};

samples::Outcome RunSaxpy(samples::Context& context, const samples::Options& options) {
  const std::vector<uint32_t> spirv = samples::ReadSpirv(options.shader_dir + "/saxpy.comp.spv");
  const std::vector<VkDescriptorType> bindings(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const samples::ComputePipeline pipeline =
      context.CreateComputePipeline(spirv, bindings, sizeof(PushConstants));

  const samples::HostBuffer x =
      context.CreateHostBuffer(kElements * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer y = context.CreateHostBuffer(
      (kElements + kGuardElements) * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindBuffers(pipeline, bindings, {&x, &y});

  const PushConstants push{2.5f, kElements};
  auto* x_data = static_cast<float*>(x.mapped);
  auto* y_data = static_cast<float*>(y.mapped);
  std::vector<float> expected(kElements);
  for (uint32_t i = 0; i < kElements; ++i) {
    x_data[i] = static_cast<float>(i) * 0.25f - 1000.0f;
    y_data[i] = std::sin(static_cast<float>(i) * 0.001f) * 100.0f;
    expected[i] = push.a * x_data[i] + y_data[i];
  }
  for (uint32_t i = kElements; i < kElements + kGuardElements; ++i) y_data[i] = kSentinel;
  context.FlushToDevice(x);
  context.FlushToDevice(y);

  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, &push,
                         (kElements + kWorkgroupSize - 1) / kWorkgroupSize);
    // Make the shader's writes visible to the host's reads after the fence.
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(y);

  uint32_t mismatches = 0;
  for (uint32_t i = 0; i < kElements; ++i) {
    // One rounding of difference (fused or not) relative to the larger of the two terms.
    const float scale = std::fmax(std::fabs(push.a * x_data[i]), std::fabs(expected[i]));
    const float tolerance = 4.0f * 1.1920929e-7f * std::fmax(scale, 1.0f);
    if (!(std::fabs(y_data[i] - expected[i]) <= tolerance)) {
      if (mismatches < 5) {
        std::printf("mismatch at %u: got %.9g, expected %.9g\n", i, y_data[i], expected[i]);
      }
      ++mismatches;
    }
  }
  uint32_t guards_touched = 0;
  for (uint32_t i = kElements; i < kElements + kGuardElements; ++i) {
    guards_touched += y_data[i] != kSentinel ? 1u : 0u;
  }
  std::printf("computed: y = %.2f * x + y for %u floats (%u workgroups of %u)\n", push.a, kElements,
              (kElements + kWorkgroupSize - 1) / kWorkgroupSize, kWorkgroupSize);
  for (const uint32_t i : {0u, 1u, 4000u, kElements - 1}) {
    std::printf("  y[%u] = %.6f (expected %.6f)\n", i, y_data[i], expected[i]);
  }
  if (mismatches != 0) std::printf("%u of %u elements wrong\n", mismatches, kElements);
  if (guards_touched != 0) {
    std::printf("%u guard elements past the end were overwritten\n", guards_touched);
  }
  outcome.correct = mismatches == 0 && guards_touched == 0;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "saxpy", RunSaxpy); }
