// The memory-bandwidth yardstick: a plain C++ loop a[i] += b[i] over ints, the same work as the
// vector_add workload, split into contiguous slices over `threads` std::threads. It runs in a
// child process like the drivers, so its time and peak resident memory sit in the same table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct HostStreamResult {
  std::vector<double> run_ms;  // first entry is the warm-up
  std::string check;           // empty: the first run matched a + b
};

HostStreamResult RunHostStream(uint32_t elements, unsigned threads, int runs, double budget_ms);

}  // namespace bench
