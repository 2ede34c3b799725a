// The four CUDA kernels of shaders/cuda/ as workloads: their inputs, launch shape and the CPU
// reference of their outputs, in one place so that every runner uses the same data - vksim's
// PTX path, the SPIR-V twins, and the CUDA driver on a real GPU (cuda_driver_runner.cpp, which is
// built standalone with g++ on the GPU machine, so this header is plain C++17 and includes
// nothing of vksim).
//
// Buffers are listed in kernel-parameter order; `values` are the scalar parameters after them.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace vksim::ptx_workloads {

struct Buffer {
  std::vector<uint32_t> initial;   // words the buffer starts with
  std::vector<uint32_t> expected;  // words it must hold afterwards (empty: not checked)
};

struct Workload {
  std::string kernel;       // the .cu/.ptx base name in shaders/cuda
  std::string entry;        // PTX entry point
  uint32_t grid[3] = {1, 1, 1};
  uint32_t block[3] = {1, 1, 1};
  std::vector<Buffer> buffers;     // pointer parameters, in order
  std::vector<uint32_t> values;    // 32-bit value parameters after the pointers, in order
};

inline uint32_t FloatBits(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  return bits;
}

// The thesis's vector add (samples/vecadd.cpp's data): A[i] = A[i] + B[i], 16384 ints, one
// thread per block.
inline Workload VecAdd() {
  constexpr uint32_t kElements = 16384;
  Workload w;
  w.kernel = "vec_add";
  w.entry = "_Z7vec_addPiS_";
  w.grid[0] = kElements;
  Buffer a, b;
  for (uint32_t i = 0; i < kElements; ++i) {
    const int32_t x = static_cast<int32_t>(i * 7u) - 50000;
    const int32_t y = static_cast<int32_t>(i * i % 65521u);
    a.initial.push_back(static_cast<uint32_t>(x));
    b.initial.push_back(static_cast<uint32_t>(y));
    a.expected.push_back(static_cast<uint32_t>(x) + static_cast<uint32_t>(y));
  }
  b.expected = b.initial;
  w.buffers = {a, b};
  return w;
}

// Tiled matmul on sizes that are not multiples of the 16x16 tile. The reference adds the
// products in the kernel's order (k ascending), each product and sum rounded to float.
inline Workload Matmul(uint32_t m = 70, uint32_t n = 50, uint32_t k = 40) {
  Workload w;
  w.kernel = "matmul";
  w.entry = "matmul";
  w.grid[0] = (n + 15) / 16;
  w.grid[1] = (m + 15) / 16;
  w.block[0] = 16;
  w.block[1] = 16;
  std::vector<float> a(m * k), b(k * n);
  for (uint32_t i = 0; i < m * k; ++i) a[i] = static_cast<float>(static_cast<int>(i * 37 % 17) - 8) / 8.0f;
  for (uint32_t i = 0; i < k * n; ++i) b[i] = static_cast<float>(static_cast<int>(i * 11 % 23) - 11) / 4.0f;
  Buffer ba, bb, bc;
  for (float f : a) ba.initial.push_back(FloatBits(f));
  for (float f : b) bb.initial.push_back(FloatBits(f));
  bc.initial.assign(m * n, 0xdeadbeefu);
  for (uint32_t row = 0; row < m; ++row) {
    for (uint32_t col = 0; col < n; ++col) {
      volatile float sum = 0.0f;  // volatile: no fused multiply-add, one rounding per step
      for (uint32_t i = 0; i < k; ++i) {
        volatile float product = a[row * k + i] * b[i * n + col];
        sum = sum + product;
      }
      bc.expected.push_back(FloatBits(sum));
    }
  }
  ba.expected = ba.initial;
  bb.expected = bb.initial;
  w.buffers = {ba, bb, bc};
  w.values = {m, n, k};
  return w;
}

// Warp-shuffle reduction: the sum of n uints into total[0]; n leaves the last warp partial.
inline Workload WarpReduce(uint32_t n = 10000) {
  Workload w;
  w.kernel = "warp_reduce";
  w.entry = "warp_reduce";
  w.grid[0] = (n + 255) / 256;
  w.block[0] = 256;
  Buffer values, total;
  uint32_t sum = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t v = (i * 2654435761u) >> 20;
    values.initial.push_back(v);
    sum += v;
  }
  values.expected = values.initial;
  total.initial = {0};
  total.expected = {sum};
  w.buffers = {values, total};
  w.values = {n};
  return w;
}

// Shared-memory histogram of n uints into 64 bins, with the smallest and largest value - 500.
inline Workload Histogram(uint32_t n = 5000) {
  Workload w;
  w.kernel = "histogram";
  w.entry = "histogram";
  w.grid[0] = (n + 127) / 128;
  w.block[0] = 128;
  Buffer values, bins, smallest, largest;
  bins.expected.assign(64, 0);
  int32_t lo = std::numeric_limits<int32_t>::max(), hi = std::numeric_limits<int32_t>::min();
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t v = (i * 7919u) % 1000u;
    values.initial.push_back(v);
    bins.expected[v % 64] += 1;
    const int32_t shifted = static_cast<int32_t>(v) - 500;
    lo = shifted < lo ? shifted : lo;
    hi = shifted > hi ? shifted : hi;
  }
  values.expected = values.initial;
  bins.initial.assign(64, 0);
  smallest.initial = {static_cast<uint32_t>(std::numeric_limits<int32_t>::max())};
  largest.initial = {static_cast<uint32_t>(std::numeric_limits<int32_t>::min())};
  smallest.expected = {static_cast<uint32_t>(lo)};
  largest.expected = {static_cast<uint32_t>(hi)};
  w.buffers = {values, bins, smallest, largest};
  w.values = {n};
  return w;
}

inline std::vector<Workload> AllWorkloads() {
  return {VecAdd(), Matmul(), WarpReduce(), Histogram()};
}

}  // namespace vksim::ptx_workloads
