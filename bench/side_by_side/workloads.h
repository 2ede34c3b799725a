// The benchmark's workloads, as the child process runs them: each one builds its buffers and
// pipelines (untimed setup), records its command buffer once, and then is submitted several
// times; the first submission is a warm-up whose result is checked against a CPU reference.
// Inputs are pure functions of the element index, so the references recompute them instead of
// keeping copies, and a child's peak resident memory is the driver's plus the buffers.
//
// first_result is timed differently (see RunFirstResult): the timer covers vkCreateShaderModule
// through the fence of the first small dispatch, once per fresh child process.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "side_by_side/vulkan_harness.h"

namespace bench {

// Problem sizes: the ("full") or small ones for CI ("quick").
struct Sizes {
  uint32_t elements;        // vector_add, saxpy, reductions, prefix_sum
  uint32_t matrix;          // matmul_tiled: n x n
  uint32_t image;           // mandelbrot: image x image pixels
  uint32_t max_iterations;  // mandelbrot
  uint32_t first_matrix;    // first_result: an n x n matmul_tiled
  uint32_t tiny_groups;     // large_grid: one-invocation workgroups
};
Sizes FullSizes();
Sizes QuickSizes();

struct PreparedWorkload {
  VkCommandBuffer commands = VK_NULL_HANDLE;
  std::function<void()> before_run;    // untimed host work before each submission, may be empty
  std::function<std::string()> check;  // empty string: matches the CPU reference
  uint64_t invocations = 0;
  double lane_ops = 0;  // estimated lane operations per submission (see kLaneOpsNote)
};

struct WorkloadInfo {
  const char* name;
  const char* what;  // one line for --list and the README
};

// Every workload in table order; the parent iterates this list.
const std::vector<WorkloadInfo>& Workloads();

// How lane_ops is estimated, printed under the table.
extern const char* const kLaneOpsNote;

// Builds workload `name`; throws BenchError for an unknown name or an unsupported feature.
PreparedWorkload Prepare(Harness& harness, const std::string& name, const Sizes& sizes);

// first_result: one timed run of shader module + pipeline + set + record + submit + wait.
// Returns milliseconds; `check` receives the comparison with the CPU reference.
double RunFirstResult(Harness& harness, const Sizes& sizes, std::string& check);

}  // namespace bench
