// Sum of uints: each workgroup of 256 reduces its elements as a tree in shared memory (eight
// levels, a barrier after each), then one invocation adds the workgroup's sum to the total with
// an atomic. The host zeroes the total before each run.
#version 450

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) readonly buffer Values { uint values[]; };
layout(std430, set = 0, binding = 1) buffer Total { uint total; };

shared uint partial[256];

void main() {
  const uint i = gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x) +
                 gl_GlobalInvocationID.x;
  const uint lane = gl_LocalInvocationID.x;
  partial[lane] = i < params.count ? values[i] : 0u;
  barrier();
  for (uint stride = 128; stride > 0; stride >>= 1) {
    if (lane < stride) {
      partial[lane] += partial[lane + stride];
    }
    barrier();
  }
  if (lane == 0) {
    atomicAdd(total, partial[0]);
  }
}
