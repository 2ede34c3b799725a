#version 450
// Tree reduction in shared memory with barriers, then one atomic per workgroup.
layout(local_size_x_id = 0) in;
layout(constant_id = 0) const uint kGroupSize = 256;
layout(std430, binding = 0) readonly buffer In { uint values[]; };
layout(std430, binding = 1) buffer Out { uint total; uint partial[]; };
shared uint scratch[1024];
void main() {
  uint lid = gl_LocalInvocationID.x;
  uint gid = gl_GlobalInvocationID.x;
  scratch[lid] = gid < values.length() ? values[gid] : 0u;
  barrier();
  for (uint stride = kGroupSize / 2; stride > 0; stride >>= 1) {
    if (lid < stride) scratch[lid] += scratch[lid + stride];
    barrier();
  }
  if (lid == 0) {
    partial[gl_WorkGroupID.x] = scratch[0];
    atomicAdd(total, scratch[0]);
  }
}
