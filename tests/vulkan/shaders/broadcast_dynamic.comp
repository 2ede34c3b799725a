#version 450
// results[i] = 3 * (the invocation index of lane `pc.lane % subgroup size` of i's subgroup):
// subgroupBroadcast with an id that is dynamically uniform but not a constant (Vulkan 1.2
// subgroupBroadcastDynamicId; SPIR-V 1.5+).
#extension GL_KHR_shader_subgroup_ballot : require
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Out { uint results[]; };
layout(push_constant) uniform Push { uint lane; } pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  results[i] = subgroupBroadcast(i * 3u, pc.lane % gl_SubgroupSize);
}
