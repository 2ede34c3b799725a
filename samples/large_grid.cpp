// large_grid: dispatches at the edge of the grid limits. Three dispatches use the device's
// maxComputeWorkGroupCount (at least 65,535; capped at 2^22) workgroups along x, y and z in
// turn, and one is a 2-D grid of 4096 x 1024 = 4,194,304 workgroups (--size R for 4096 x R).
// Workgroups have 64, 7, 32 and 1 invocations (a specialization constant of
// shaders/large_grid.comp), so warps are full, partial and single-lane. Each workgroup adds a
// value derived from its id and the grid shape to its own word once per invocation; every word
// of every grid is checked, which catches a workgroup that is skipped, run twice, given the
// wrong id or missing an invocation.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "common/sample_app.h"

namespace {

constexpr uint32_t kDefaultRows = 1024;
constexpr uint32_t kColumns = 4096;
constexpr uint32_t kLargestAxis = 1u << 22;

struct Grid {
  uint32_t x, y, z;
  uint32_t invocations;  // per workgroup
  uint32_t base = 0;     // first output word (push constant)
  samples::ComputePipeline pipeline{};
};

// WorkgroupValue plus the invocations' indices + 1, as large_grid.comp accumulates it.
uint32_t Expected(const Grid& grid, uint32_t x, uint32_t y, uint32_t z) {
  const uint32_t value = x * 0x9E3779B1u + y * 0x85EBCA77u + z * 0xC2B2AE3Du +
                         (grid.x ^ (grid.y << 8) ^ (grid.z << 16));
  const uint32_t l = grid.invocations;
  return l * value + l * (l + 1) / 2;
}

samples::Outcome RunLargeGrid(samples::Context& context, const samples::Options& options) {
  // Some drivers advertise up to 2^31 - 1; one word per workgroup keeps this affordable only up
  // to a few million, so larger limits are tested at 2^22.
  const uint32_t* limit = context.properties().limits.maxComputeWorkGroupCount;
  const uint32_t max[3] = {std::min(limit[0], kLargestAxis), std::min(limit[1], kLargestAxis),
                           std::min(limit[2], kLargestAxis)};
  const auto rows = samples::SizeOr(options, kDefaultRows);
  std::vector<Grid> grids{
      {max[0], 1, 1, 64}, {1, max[1], 1, 7}, {1, 1, max[2], 32}, {kColumns, rows, 1, 1}};
  uint32_t words = 0;
  for (Grid& grid : grids) {
    grid.base = words;
    words += grid.x * grid.y * grid.z;
    grid.pipeline = context.CreateStoragePipeline(options, "large_grid", 1, sizeof(uint32_t),
                                                  {grid.invocations});
  }
  const samples::HostBuffer output = context.CreateHostBuffer(
      VkDeviceSize{words} * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  for (const Grid& grid : grids) context.BindStorageBuffers(grid.pipeline, {&output});
  auto* data = static_cast<uint32_t*>(output.mapped);
  std::memset(data, 0, VkDeviceSize{words} * sizeof(uint32_t));
  context.FlushToDevice(output);

  // The grids write disjoint words, so no barrier is needed between them.
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  outcome.dispatch_ms = context.SubmitAndWait([&](VkCommandBuffer commands) {
    for (const Grid& grid : grids) {
      samples::CmdDispatch(commands, grid.pipeline, &grid.base, grid.x, grid.y, grid.z);
    }
    samples::CmdComputeToHost(commands);
  });
  context.InvalidateFromDevice(output);

  samples::MismatchReport report("workgroup words");
  uint64_t workgroups = 0;
  uint64_t invocations = 0;
  for (const Grid& grid : grids) {
    uint32_t index = grid.base;
    for (uint32_t z = 0; z < grid.z; ++z) {
      for (uint32_t y = 0; y < grid.y; ++y) {
        for (uint32_t x = 0; x < grid.x; ++x) {
          report.Expect(index, data[index], Expected(grid, x, y, z));
          ++index;
        }
      }
    }
    const uint64_t count = uint64_t{grid.x} * grid.y * grid.z;
    std::printf("computed: grid %u x %u x %u = %llu workgroups of %u invocations\n", grid.x, grid.y,
                grid.z, static_cast<unsigned long long>(count), grid.invocations);
    workgroups += count;
    invocations += count * grid.invocations;
  }
  std::printf("  %llu workgroups, %llu invocations in all (maxComputeWorkGroupCount %u, %u, %u)\n",
              static_cast<unsigned long long>(workgroups),
              static_cast<unsigned long long>(invocations), limit[0], limit[1], limit[2]);
  outcome.correct = report.Summarize(words);
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  return samples::RunSample(argc, argv, "large_grid", RunLargeGrid);
}
