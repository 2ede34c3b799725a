// Sum of uints with subgroup arithmetic: subgroupAdd across each subgroup (a warp in vksim), then
// one elected invocation per subgroup adds to the total with an atomic. No shared memory and no
// barriers: this is what warp-level operations buy over reduce_shared.
#version 450
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) readonly buffer Values { uint values[]; };
layout(std430, set = 0, binding = 1) buffer Total { uint total; };

void main() {
  const uint i = gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x) +
                 gl_GlobalInvocationID.x;
  const uint value = i < params.count ? values[i] : 0u;
  const uint subgroup_sum = subgroupAdd(value);
  if (subgroupElect()) {
    atomicAdd(total, subgroup_sum);
  }
}
