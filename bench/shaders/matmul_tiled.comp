// Matrix multiply C = A * B of n x n floats (n a multiple of 16), tiled through shared memory:
// each 16x16 workgroup stages one tile of A and one of B per step, with a barrier after the
// loads and another before the tiles are overwritten. This is the kernel that measures what
// workgroup barriers and shared memory cost a driver.
#version 450

layout(local_size_x = 16, local_size_y = 16) in;

layout(push_constant) uniform Params {
  uint n;
} params;

layout(std430, set = 0, binding = 0) readonly buffer A { float a[]; };
layout(std430, set = 0, binding = 1) readonly buffer B { float b[]; };
layout(std430, set = 0, binding = 2) writeonly buffer C { float c[]; };

shared float tile_a[16][16];
shared float tile_b[16][16];

void main() {
  const uint n = params.n;
  const uint row = gl_GlobalInvocationID.y;
  const uint column = gl_GlobalInvocationID.x;
  const uint local_x = gl_LocalInvocationID.x;
  const uint local_y = gl_LocalInvocationID.y;
  float sum = 0.0;
  for (uint tile = 0; tile < n; tile += 16) {
    tile_a[local_y][local_x] = a[row * n + tile + local_x];
    tile_b[local_y][local_x] = b[(tile + local_y) * n + column];
    barrier();
    for (uint k = 0; k < 16; ++k) {
      sum += tile_a[local_y][k] * tile_b[k][local_x];
    }
    barrier();
  }
  c[row * n + column] = sum;
}
