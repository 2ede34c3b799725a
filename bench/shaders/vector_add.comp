// Vector add over ints, a[i] += b[i]: the benchmark's memory-bound kernel, the same loop the
// host streaming baseline runs (two 4-byte loads and one store per element).
// The linear index spans a 2D grid of workgroups, because 16M elements in workgroups of 256 need
// more than the 65535 workgroups per dimension that Vulkan guarantees.
#version 450

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) buffer Accumulator { int a[]; };
layout(std430, set = 0, binding = 1) readonly buffer Addend { int b[]; };

void main() {
  const uint i = gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x) +
                 gl_GlobalInvocationID.x;
  if (i < params.count) {
    a[i] += b[i];
  }
}
