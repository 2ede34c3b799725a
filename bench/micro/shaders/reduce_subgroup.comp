#version 450
#extension GL_KHR_shader_subgroup_arithmetic : require
layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer In { uint values[]; };
layout(std430, binding = 1) buffer Out { uint total; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint v = i < values.length() ? values[i] : 0u;
  uint s = subgroupAdd(v);
  if (subgroupElect()) atomicAdd(total, s);
}
