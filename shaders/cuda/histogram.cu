// Histogram of n uints into 64 bins with atomics on shared memory, merged into the global bins
// with atomics: the CUDA twin of tests/spirv_exec/shaders/histogram.comp (which also tracks the
// smallest and largest value - 500 with atomic min/max). Launch: blocks of 128 threads,
// ceil(n/128) blocks; the host zeroes bins and sets smallest = INT_MAX, largest = INT_MIN.
#include "cuda_compat.h"

#define BINS 64

extern "C" __global__ void histogram(const unsigned* values, unsigned* bins, int* smallest,
                                     int* largest, unsigned n) {
  __shared__ unsigned local_bins[BINS];
  const unsigned lid = threadIdx.x;
  if (lid < BINS) local_bins[lid] = 0;
  __syncthreads();
  const unsigned gid = blockIdx.x * blockDim.x + lid;
  if (gid < n) {
    const unsigned v = values[gid];
    atomicAdd(&local_bins[v % BINS], 1u);
    atomicMin(smallest, static_cast<int>(v) - 500);
    atomicMax(largest, static_cast<int>(v) - 500);
  }
  __syncthreads();
  if (lid < BINS) atomicAdd(&bins[lid], local_bins[lid]);
}
