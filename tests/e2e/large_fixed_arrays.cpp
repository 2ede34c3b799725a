// large_fixed_arrays: an ordinary Vulkan program whose compute shader declares its buffer
// blocks as fixed-length arrays longer than 2^20 elements (large_fixed_arrays.comp: a storage
// block of 4M floats, a uniform block of 2^20 + 1 vec4s), as FFT and linear-algebra libraries
// do instead of runtime arrays. Such arrays live only in memory, so pipeline creation must
// accept them, and the shader must read and write the first and the last elements of the
// 16 MiB storage range. Every value the shader reports or writes is checked.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kBigLength = 4194304;  // must match large_fixed_arrays.comp
constexpr uint32_t kInvocations = 64;     // one workgroup of local_size_x

samples::Outcome RunLargeFixedArrays(samples::Context& context, const samples::Options& options) {
  const std::vector<uint32_t> spirv = samples::ReadSpirv(options.shader_dir + "/large_fixed_arrays.comp.spv");
  const std::vector<VkDescriptorType> bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                                  VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                                  VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  const samples::ComputePipeline pipeline = context.CreateComputePipeline(spirv, bindings, 0);

  const samples::HostBuffer big =
      context.CreateHostBuffer(VkDeviceSize{kBigLength} * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  // The uniform binding covers only the rows the shader reads (std140: 16 bytes a row).
  const samples::HostBuffer table =
      context.CreateHostBuffer(kInvocations * 4 * sizeof(float), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  const samples::HostBuffer report =
      context.CreateHostBuffer((2 + 2 * kInvocations) * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindBuffers(pipeline, bindings, {&big, &table, &report});

  auto* big_data = static_cast<float*>(big.mapped);
  auto* rows = static_cast<float*>(table.mapped);
  for (uint32_t i = 0; i < kInvocations; ++i) {
    big_data[i] = 1000.0f + static_cast<float>(i);
    big_data[kBigLength - kInvocations + i] = -2000.0f - static_cast<float>(i);
    rows[4 * i] = 0.5f * static_cast<float>(i);
    rows[4 * i + 1] = 3.0f + static_cast<float>(i);
    rows[4 * i + 2] = rows[4 * i + 3] = 0.0f;
  }
  context.FlushToDevice(big);
  context.FlushToDevice(table);

  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, nullptr, 1);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(big);
  context.InvalidateFromDevice(report);

  const auto* report_words = static_cast<const uint32_t*>(report.mapped);
  const auto* seen = static_cast<const float*>(report.mapped) + 2;
  uint32_t mismatches = 0;
  auto check = [&](const char* what, uint32_t i, float got, float expected) {
    if (got == expected) return;
    if (mismatches < 8) std::printf("mismatch: %s[%u] = %g, expected %g\n", what, i, got, expected);
    ++mismatches;
  };
  if (report_words[0] != kBigLength) {
    std::printf("mismatch: data.length() = %u, expected %u\n", report_words[0], kBigLength);
    ++mismatches;
  }
  for (uint32_t i = 0; i < kInvocations; ++i) {
    const uint32_t tail = kBigLength - kInvocations + i;
    check("seen head", i, seen[2 * i], 1000.0f + static_cast<float>(i));
    check("seen tail", i, seen[2 * i + 1], -2000.0f - static_cast<float>(i));
    check("data", i, big_data[i], 0.5f * static_cast<float>(i) + static_cast<float>(i));
    check("data", tail, big_data[tail], (3.0f + static_cast<float>(i)) * 2.0f - static_cast<float>(i));
  }
  std::printf("computed: a %u-float fixed-array storage block (16 MiB), first and last %u elements\n",
              kBigLength, kInvocations);
  std::printf("  data[%u] = %g, data[%u] = %g\n", 1u, big_data[1], kBigLength - 1, big_data[kBigLength - 1]);
  outcome.correct = mismatches == 0;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "large_fixed_arrays", RunLargeFixedArrays);
}
