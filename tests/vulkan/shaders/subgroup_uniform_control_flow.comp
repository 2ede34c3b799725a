#version 450
// Each invocation writes the sum of the invocation ids of its subgroup. The entry point is
// declared [[subgroup_uniform_control_flow]] (SPV_KHR_subgroup_uniform_control_flow).
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_EXT_subgroup_uniform_control_flow : require
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Out { uint sums[]; };
void main() [[subgroup_uniform_control_flow]] {
  uint i = gl_GlobalInvocationID.x;
  sums[i] = subgroupAdd(i);
}
