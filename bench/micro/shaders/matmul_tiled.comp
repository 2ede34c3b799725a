#version 450
// C = A * B for N x N matrices, 16 x 16 tiles in shared memory.
layout(local_size_x = 16, local_size_y = 16) in;
layout(std430, binding = 0) readonly buffer A { float a[]; };
layout(std430, binding = 1) readonly buffer B { float b[]; };
layout(std430, binding = 2) writeonly buffer C { float c[]; };
layout(push_constant) uniform P { uint n; } pc;
shared float tile_a[16][16];
shared float tile_b[16][16];
void main() {
  uint row = gl_GlobalInvocationID.y, col = gl_GlobalInvocationID.x;
  uint ty = gl_LocalInvocationID.y, tx = gl_LocalInvocationID.x;
  float sum = 0.0;
  for (uint t = 0; t < pc.n; t += 16) {
    tile_a[ty][tx] = a[row * pc.n + t + tx];
    tile_b[ty][tx] = b[(t + ty) * pc.n + col];
    barrier();
    for (uint k = 0; k < 16; ++k) sum += tile_a[ty][k] * tile_b[k][tx];
    barrier();
  }
  c[row * pc.n + col] = sum;
}
