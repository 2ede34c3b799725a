// Long dot product in two dispatches: pass 0, every invocation accumulates a*b over a grid
// stride and each workgroup of 256 reduces its sums as a tree in shared memory into partial[g];
// pass 1, one workgroup reduces the partials into partial[0] of the second buffer. The running
// acc += a * b is where fast mode's contraction into fma changes the rounding.
#version 450
layout(local_size_x = 256) in;
layout(push_constant) uniform Params { uint n; uint pass_index; } params;
layout(std430, binding = 0) readonly buffer A { float a[]; };
layout(std430, binding = 1) readonly buffer B { float b[]; };
layout(std430, binding = 2) buffer Partial { float partial[]; };
layout(std430, binding = 3) buffer Result { float result[]; };
shared float sums[256];
void main() {
  const uint lane = gl_LocalInvocationID.x;
  float acc = 0.0;
  if (params.pass_index == 0) {
    const uint stride = gl_NumWorkGroups.x * 256;
    for (uint i = gl_GlobalInvocationID.x; i < params.n; i += stride) acc += a[i] * b[i];
  } else {
    acc = partial[lane];
  }
  sums[lane] = acc;
  barrier();
  for (uint s = 128; s > 0; s >>= 1) {
    if (lane < s) sums[lane] += sums[lane + s];
    barrier();
  }
  if (lane == 0) {
    if (params.pass_index == 0) partial[gl_WorkGroupID.x] = sums[0];
    else result[0] = sums[0];
  }
}
