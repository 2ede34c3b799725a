// Sum of n uints with warp shuffles, the CUDA twin of shaders/subgroup_reduction.comp: every
// in-range thread loads one element, each warp adds its 32 lanes' values with five
// __shfl_down_sync steps (lane 0 ends with the warp's sum), and lane 0 adds it to the total with
// an atomic. Out-of-range threads contribute 0 but still take part in the shuffles, as the full
// mask 0xffffffff demands. Launch: blocks of 256 threads, ceil(n/256) blocks.
#include "cuda_compat.h"

extern "C" __global__ void warp_reduce(const unsigned* values, unsigned* total, unsigned n) {
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  unsigned sum = i < n ? values[i] : 0u;
  for (unsigned offset = 16; offset > 0; offset /= 2) {
    sum += __shfl_down_sync(0xffffffffu, sum, offset);
  }
  if ((threadIdx.x & 31u) == 0) atomicAdd(total, sum);
}
