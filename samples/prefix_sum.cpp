// prefix_sum: inclusive scan (out[i] = in[0] + ... + in[i], mod 2^32) of 16,781,309 uints
// (--size N for N), multi-pass: shaders/scan_blocks.comp scans each 1024-element block in place
// (per-invocation serial scan, subgroupInclusiveAdd, a shared-memory scan of subgroup totals)
// and writes the block totals to the next level; the totals are scanned the same way, level by
// level, until one block remains; then shaders/add_offsets.comp walks back down, adding to each
// block the scanned total of the blocks before it. All levels share one buffer. Checked element
// by element against a CPU scan.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultElements = (1u << 24) + 4093;
constexpr uint32_t kBlock = 256 * 4;  // BLOCK in scan_blocks.comp and add_offsets.comp

struct PushConstants {  // layout(push_constant) in both shaders
  uint32_t data_offset, sums_offset, n;
};

struct Level {
  uint32_t offset;  // first word in the shared buffer
  uint32_t count;
};

samples::Outcome RunPrefixSum(samples::Context& context, const samples::Options& options) {
  const auto n = samples::SizeOr(options, kDefaultElements);
  // Level 0 is the input; level l + 1 holds one total per block of level l; the last level has
  // a single word (the grand total).
  std::vector<Level> levels{{0, n}};
  while (levels.back().count > 1) {
    const Level& below = levels.back();
    levels.push_back({below.offset + below.count, (below.count + kBlock - 1) / kBlock});
  }
  const uint32_t words = levels.back().offset + levels.back().count;

  const samples::ComputePipeline scan =
      context.CreateStoragePipeline(options, "scan_blocks", 1, sizeof(PushConstants));
  const samples::ComputePipeline add =
      context.CreateStoragePipeline(options, "add_offsets", 1, sizeof(PushConstants));
  const samples::HostBuffer data = context.CreateHostBuffer(VkDeviceSize{words} * sizeof(uint32_t),
                                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindStorageBuffers(scan, {&data});
  context.BindStorageBuffers(add, {&data});
  auto* values = static_cast<uint32_t*>(data.mapped);
  samples::FillHashed(values, n, 0x5EED0003u, 0xFF);
  std::vector<uint32_t> expected(values, values + n);
  for (uint32_t i = 1; i < n; ++i) expected[i] += expected[i - 1];
  context.FlushToDevice(data);

  // One submission: scans up the levels, then offsets back down, a barrier between passes.
  std::vector<PushConstants> scans;
  for (size_t l = 0; l + 1 < levels.size(); ++l) {
    scans.push_back({levels[l].offset, levels[l + 1].offset, levels[l].count});
  }
  std::vector<PushConstants> adds;
  for (size_t l = levels.size() - 1; l-- > 0;) {
    if (levels[l].count > kBlock) {
      adds.push_back({levels[l].offset, levels[l + 1].offset, levels[l].count});
    }
  }
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    for (const PushConstants& pass : scans) {
      samples::CmdDispatch(commands, scan, &pass, (pass.n + kBlock - 1) / kBlock);
      samples::CmdComputeToCompute(commands);
    }
    for (const PushConstants& pass : adds) {
      samples::CmdDispatch(commands, add, &pass, (pass.n + kBlock - 1) / kBlock - 1);
      samples::CmdComputeToCompute(commands);
    }
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(data);

  samples::MismatchReport report("scanned elements");
  for (uint32_t i = 0; i < n; ++i) report.Expect(i, values[i], expected[i]);
  std::printf(
      "computed: inclusive scan of %u uints in %zu levels (%zu scan and %zu offset "
      "passes, blocks of %u)\n",
      n, levels.size() - 1, scans.size(), adds.size(), kBlock);
  for (const uint32_t i : {0u, kBlock - 1, kBlock, n / 2, n - 1}) {
    if (i < n) std::printf("  out[%u] = %u (expected %u)\n", i, values[i], expected[i]);
  }
  outcome.correct = report.Summarize(n);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "prefix_sum", RunPrefixSum);
}
