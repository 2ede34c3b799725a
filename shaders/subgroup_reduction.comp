// Sum of n uints with subgroup arithmetic: every in-range invocation loads one element, the
// subgroup adds its lanes' values with subgroupAdd, and one elected lane per subgroup adds that
// to the total with an atomic. The bounds test makes the last workgroup's subgroups partial, so
// subgroupAdd must see exactly the active lanes. Each elected lane also records gl_SubgroupSize
// (atomic min and max), so the host can report and check the size the device really used.
#version 450
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

layout(local_size_x = 256) in;

layout(push_constant) uniform Params { uint n; } params;

layout(std430, set = 0, binding = 0) readonly buffer Input { uint values[]; };
// The host sets total = 0, subgroups = 0, min_size = ~0u, max_size = 0.
layout(std430, set = 0, binding = 1) buffer Result {
  uint total;
  uint subgroups;  // subgroups that contributed
  uint min_size;
  uint max_size;
} result;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i < params.n) {
    const uint sum = subgroupAdd(values[i]);
    if (subgroupElect()) {
      atomicAdd(result.total, sum);
      atomicAdd(result.subgroups, 1);
      atomicMin(result.min_size, gl_SubgroupSize);
      atomicMax(result.max_size, gl_SubgroupSize);
    }
  }
}
