// The five fp32 accuracy-against-time workloads (issue 6 item 3): an n-body step, Black-Scholes,
// a long dot product, a 2-D FFT and Jacobi sweeps. Each builds its buffers and pipelines on a
// bench::Harness, records its command buffer once, and measures the relative error of a run's
// result against the same algorithm run on the CPU in long double from the same fp32 inputs.
// vksim-accuracy-bench (main.cpp) prints time against error; vksim-bench runs them as workloads
// of its table (their error checked against kErrorBound), so one table shows every workload.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "side_by_side/vulkan_harness.h"

namespace accuracy {

struct Prepared {
  VkCommandBuffer commands = VK_NULL_HANDLE;
  std::function<void()> before_run;  // untimed: restores inputs a run overwrites
  std::function<double()> error;     // relative error of the last run's result
};

struct WorkloadInfo {
  const char* name;
  const char* what;
  const char* metric;
};
// Every workload, in table order.
const std::vector<WorkloadInfo>& Workloads();
bool IsWorkload(const std::string& name);

// Builds workload `name`; throws bench::BenchError for an unknown one.
Prepared Prepare(bench::Harness& harness, const std::string& name);

// The largest relative error vksim-bench accepts: fp32 arithmetic gives 1e-11..2e-6 on these
// (docs/accuracy-vs-time.md); a wrong result is off by far more.
inline constexpr double kErrorBound = 1e-5;

}  // namespace accuracy
