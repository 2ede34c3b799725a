// Tiled matrix multiply, C = A * B, for row-major float matrices A (M x K), B (K x N) and
// C (M x N). Each 16x16 workgroup computes one 16x16 tile of C: it walks along K one tile at a
// time, the 256 invocations together staging a tile of A and a tile of B in shared memory, so
// each element loaded from the storage buffer is used 16 times. The first barrier makes the
// staged tiles complete before anyone reads them; the second keeps the next iteration from
// overwriting a tile that slower invocations are still reading. Sizes need not be multiples of
// the tile: out-of-range loads stage zeros, which add nothing to the dot products.
#version 450

#define TILE 16
layout(local_size_x = TILE, local_size_y = TILE) in;

layout(push_constant) uniform Params {
  uint m;
  uint n;
  uint k;
} params;

layout(std430, set = 0, binding = 0) readonly buffer A { float a[]; };
layout(std430, set = 0, binding = 1) readonly buffer B { float b[]; };
layout(std430, set = 0, binding = 2) writeonly buffer C { float c[]; };

shared float tile_a[TILE][TILE];
shared float tile_b[TILE][TILE];

void main() {
  const uint tx = gl_LocalInvocationID.x;
  const uint ty = gl_LocalInvocationID.y;
  const uint row = gl_WorkGroupID.y * TILE + ty;
  const uint col = gl_WorkGroupID.x * TILE + tx;

  float sum = 0.0;
  for (uint t = 0; t < params.k; t += TILE) {
    // Invocation (tx, ty) stages A[row][t + tx] and B[t + ty][col].
    tile_a[ty][tx] = (row < params.m && t + tx < params.k) ? a[row * params.k + t + tx] : 0.0;
    tile_b[ty][tx] = (t + ty < params.k && col < params.n) ? b[(t + ty) * params.n + col] : 0.0;
    barrier();
    for (uint i = 0; i < TILE; ++i) {
      sum += tile_a[ty][i] * tile_b[i][tx];
    }
    barrier();
  }
  if (row < params.m && col < params.n) {
    c[row * params.n + col] = sum;
  }
}
