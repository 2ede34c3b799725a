// reduction: the sum of 16,781,309 uints (2^24 + 4093, so the last workgroup is partial;
// --size N for N), each in [0, 255] so the exact sum fits in 32 bits, by a shared-memory tree
// in each workgroup and an atomic add of the workgroup sums (shaders/reduction.comp). Checks
// the total and every workgroup's own sum exactly against the CPU.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultElements = (1u << 24) + 4093;
constexpr uint32_t kPerWorkgroup = 256 * 4;  // WORKGROUP_SIZE * ITEMS in reduction.comp

samples::Outcome RunReduction(samples::Context& context, const samples::Options& options) {
  const auto n = samples::SizeOr(options, kDefaultElements);
  const uint32_t groups = (n + kPerWorkgroup - 1) / kPerWorkgroup;
  const samples::ComputePipeline pipeline =
      context.CreateStoragePipeline(options, "reduction", 3, sizeof(uint32_t));
  const samples::HostBuffer input = context.CreateHostBuffer(VkDeviceSize{n} * sizeof(uint32_t),
                                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer total =
      context.CreateHostBuffer(sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer partial = context.CreateHostBuffer(
      VkDeviceSize{groups} * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindStorageBuffers(pipeline, {&input, &total, &partial});

  auto* values = static_cast<uint32_t*>(input.mapped);
  auto* total_data = static_cast<uint32_t*>(total.mapped);
  auto* partial_data = static_cast<uint32_t*>(partial.mapped);
  samples::FillHashed(values, n, 0x5EED0001u, 0xFF);
  *total_data = 0;
  std::memset(partial_data, 0xFF, VkDeviceSize{groups} * sizeof(uint32_t));
  context.FlushToDevice(input);
  context.FlushToDevice(total);
  context.FlushToDevice(partial);

  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, &n, groups);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(total);
  context.InvalidateFromDevice(partial);

  samples::MismatchReport report("workgroup sums");
  uint32_t expected_total = 0;
  for (uint32_t group = 0; group < groups; ++group) {
    uint32_t expected = 0;
    for (uint32_t i = group * kPerWorkgroup; i < n && i < (group + 1) * kPerWorkgroup; ++i) {
      expected += values[i];
    }
    report.Expect(group, partial_data[group], expected);
    expected_total += expected;
  }
  std::printf("computed: sum of %u uints = %u (expected %u), %u workgroups of 256 x 4\n", n,
              *total_data, expected_total, groups);
  const bool total_ok = *total_data == expected_total;
  if (!total_ok) std::printf("the total is wrong\n");
  outcome.correct = report.Summarize(groups) && total_ok;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "reduction", RunReduction);
}
