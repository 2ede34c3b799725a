// Sum of n uints, the classic way: each invocation adds kItems elements (strided by the
// workgroup size, so neighbouring lanes read neighbouring words), the workgroup combines its 256
// partial sums with a tree in shared memory (halving the active invocations at each step, a
// barrier between steps), and invocation 0 writes the workgroup's sum and adds it to the grand
// total with an atomic. n need not fill the last workgroup.
#version 450

#define WORKGROUP_SIZE 256
#define ITEMS 4
layout(local_size_x = WORKGROUP_SIZE) in;

layout(push_constant) uniform Params { uint n; } params;

layout(std430, set = 0, binding = 0) readonly buffer Input { uint values[]; };
// total[0]: the grand total (host zeroes it); partial[w]: workgroup w's own sum.
layout(std430, set = 0, binding = 1) buffer Total { uint total[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Partial { uint partial[]; };

shared uint sums[WORKGROUP_SIZE];

void main() {
  const uint local = gl_LocalInvocationID.x;
  const uint base = gl_WorkGroupID.x * (WORKGROUP_SIZE * ITEMS) + local;
  uint sum = 0;
  for (uint item = 0; item < ITEMS; ++item) {
    const uint i = base + item * WORKGROUP_SIZE;
    if (i < params.n) sum += values[i];
  }
  sums[local] = sum;
  barrier();
  for (uint stride = WORKGROUP_SIZE / 2; stride > 0; stride /= 2) {
    if (local < stride) sums[local] += sums[local + stride];
    barrier();
  }
  if (local == 0) {
    partial[gl_WorkGroupID.x] = sums[0];
    atomicAdd(total[0], sums[0]);
  }
}
