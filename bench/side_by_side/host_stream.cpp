// Implementation of the host streaming loop (see host_stream.h). Threads are started per run,
// which costs tens of microseconds against milliseconds of streaming; a Vulkan driver pays a
// similar wake-up for its worker pool on each submission.
#include "side_by_side/host_stream.h"

#include <chrono>
#include <memory>
#include <thread>

namespace bench {
namespace {

int32_t StreamA(uint32_t i) { return static_cast<int32_t>(i % 1000003u) - 500000; }
int32_t StreamB(uint32_t i) { return static_cast<int32_t>((i * 2654435761u) >> 20); }

void AddSlice(int32_t* a, const int32_t* b, size_t begin, size_t end) {
  for (size_t i = begin; i < end; ++i) a[i] += b[i];
}

}  // namespace

HostStreamResult RunHostStream(uint32_t elements, unsigned threads, int runs, double budget_ms) {
  // Written element by element, so every page is resident before the first timed run, as it is
  // for the drivers' mapped buffers.
  std::unique_ptr<int32_t[]> a(new int32_t[elements]);
  std::unique_ptr<int32_t[]> b(new int32_t[elements]);
  for (uint32_t i = 0; i < elements; ++i) {
    a[i] = StreamA(i);
    b[i] = StreamB(i);
  }
  HostStreamResult result;
  double timed_ms = 0;
  for (int run = 0; run < runs; ++run) {
    const auto start = std::chrono::steady_clock::now();
    if (threads <= 1) {
      AddSlice(a.get(), b.get(), 0, elements);
    } else {
      std::vector<std::thread> workers;
      for (unsigned t = 0; t < threads; ++t) {
        workers.emplace_back(AddSlice, a.get(), b.get(), size_t{elements} * t / threads,
                             size_t{elements} * (t + 1) / threads);
      }
      for (std::thread& worker : workers) worker.join();
    }
    const auto stop = std::chrono::steady_clock::now();
    result.run_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    if (run == 0) {
      for (uint32_t i = 0; i < elements && result.check.empty(); ++i) {
        const auto want = static_cast<int32_t>(static_cast<uint32_t>(StreamA(i)) +
                                               static_cast<uint32_t>(StreamB(i)));
        if (a[i] != want) result.check = "a[" + std::to_string(i) + "] wrong";
      }
    } else {
      timed_ms += result.run_ms.back();
      if (timed_ms > budget_ms) break;
    }
  }
  return result;
}

}  // namespace bench
