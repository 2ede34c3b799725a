#version 450
// Histogram with atomics on shared memory, merged into the buffer with atomics.
layout(local_size_x = 128) in;
layout(std430, binding = 0) readonly buffer In { uint values[]; };
layout(std430, binding = 1) buffer Bins { uint bins[64]; int smallest; int largest; };
shared uint local_bins[64];
void main() {
  uint lid = gl_LocalInvocationID.x;
  if (lid < 64) local_bins[lid] = 0;
  barrier();
  uint gid = gl_GlobalInvocationID.x;
  if (gid < values.length()) {
    uint v = values[gid];
    atomicAdd(local_bins[v % 64], 1u);
    atomicMin(smallest, int(v) - 500);
    atomicMax(largest, int(v) - 500);
  }
  barrier();
  if (lid < 64) atomicAdd(bins[lid], local_bins[lid]);
}
