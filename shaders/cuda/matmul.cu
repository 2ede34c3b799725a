// Tiled matrix multiply C = A * B for row-major float matrices A (m x k), B (k x n), C (m x n),
// the CUDA twin of shaders/matmul.comp: each 16x16 block computes one 16x16 tile of C, staging
// tiles of A and B in shared memory with a barrier before and after their use. Sizes need not
// be multiples of the tile (out-of-range loads stage zeros). Launch: blocks of 16x16 threads,
// grid ceil(n/16) x ceil(m/16).
#include "cuda_compat.h"

#define TILE 16

extern "C" __global__ void matmul(const float* a, const float* b, float* c, unsigned m,
                                  unsigned n, unsigned k) {
  __shared__ float tile_a[TILE][TILE];
  __shared__ float tile_b[TILE][TILE];
  const unsigned tx = threadIdx.x;
  const unsigned ty = threadIdx.y;
  const unsigned row = blockIdx.y * TILE + ty;
  const unsigned col = blockIdx.x * TILE + tx;

  float sum = 0.0f;
  for (unsigned t = 0; t < k; t += TILE) {
    tile_a[ty][tx] = (row < m && t + tx < k) ? a[row * k + t + tx] : 0.0f;
    tile_b[ty][tx] = (t + ty < k && col < n) ? b[(t + ty) * n + col] : 0.0f;
    __syncthreads();
    for (unsigned i = 0; i < TILE; ++i) {
      // A separate multiply and add, each rounded, like the GLSL twin in vksim's precise mode:
      // the _rn intrinsics keep both compilers from fusing them into an fma.
      sum = __fadd_rn(sum, __fmul_rn(tile_a[ty][i], tile_b[i][tx]));
    }
    __syncthreads();
  }
  if (row < m && col < n) c[row * n + col] = sum;
}
