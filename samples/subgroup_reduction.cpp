// subgroup_reduction: the sum of 16,781,309 uints (--size N for N) in [0, 255], one element per
// invocation, by subgroupAdd and one atomic add per subgroup (shaders/subgroup_reduction.comp).
// n is not a multiple of the workgroup size, so the last subgroups run with lanes inactive.
// Checks the total exactly, reports the subgroup size the shader saw (gl_SubgroupSize) next to
// the one the device advertises, and checks that they agree and that the number of subgroups
// that contributed is plausible for that size.
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultElements = (1u << 24) + 4093;
constexpr uint32_t kWorkgroupSize = 256;  // local_size_x in subgroup_reduction.comp

struct Result {  // buffer Result in subgroup_reduction.comp
  uint32_t total, subgroups, min_size, max_size;
};

samples::Outcome RunSubgroupReduction(samples::Context& context, const samples::Options& options) {
  const VkPhysicalDeviceSubgroupProperties& subgroup = context.subgroup_properties();
  const VkSubgroupFeatureFlags needed =
      VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
  if ((subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) == 0 ||
      (subgroup.supportedOperations & needed) != needed) {
    throw samples::SampleError("the device has no subgroup arithmetic in compute shaders");
  }

  const auto n = samples::SizeOr(options, kDefaultElements);
  const uint32_t groups = (n + kWorkgroupSize - 1) / kWorkgroupSize;
  const samples::ComputePipeline pipeline =
      context.CreateStoragePipeline(options, "subgroup_reduction", 2, sizeof(uint32_t));
  const samples::HostBuffer input = context.CreateHostBuffer(VkDeviceSize{n} * sizeof(uint32_t),
                                                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  const samples::HostBuffer result =
      context.CreateHostBuffer(sizeof(Result), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  context.BindStorageBuffers(pipeline, {&input, &result});
  auto* values = static_cast<uint32_t*>(input.mapped);
  auto* out = static_cast<Result*>(result.mapped);
  samples::FillHashed(values, n, 0x5EED0002u, 0xFF);
  *out = Result{0, 0, ~0u, 0};
  context.FlushToDevice(input);
  context.FlushToDevice(result);

  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, &n, groups);
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(result);

  const uint32_t expected = std::accumulate(values, values + n, 0u);
  const uint32_t size = subgroup.subgroupSize;
  std::printf("computed: sum of %u uints = %u (expected %u), %u workgroups of %u\n", n, out->total,
              expected, groups, kWorkgroupSize);
  std::printf(
      "subgroup size: %u advertised, gl_SubgroupSize %u..%u in the shader; "
      "%u subgroups contributed\n",
      size, out->min_size, out->max_size, out->subgroups);
  bool correct = out->total == expected;
  if (!correct) std::printf("the total is wrong\n");
  // A shader built for SPIR-V 1.3 without subgroup size control runs at the advertised size.
  if (out->min_size != size || out->max_size != size) {
    std::printf("the shader's gl_SubgroupSize differs from the advertised subgroupSize\n");
    correct = false;
  }
  // Every active lane is in some subgroup of at most `size` lanes, and each workgroup has
  // ceil(256 / size) subgroups at most.
  const uint64_t fewest = (uint64_t{n} + size - 1) / size;
  const uint64_t most = uint64_t{groups} * ((kWorkgroupSize + size - 1) / size);
  if (out->subgroups < fewest || out->subgroups > most) {
    std::printf("%u subgroups contributed; expected %llu..%llu\n", out->subgroups,
                static_cast<unsigned long long>(fewest), static_cast<unsigned long long>(most));
    correct = false;
  }
  outcome.correct = correct;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "subgroup_reduction", RunSubgroupReduction);
}
