#version 450
// Builtin ids for a 3-D workgroup shape and a 3-D grid.
layout(local_size_x = 4, local_size_y = 3, local_size_z = 5) in;
layout(std430, binding = 0) buffer Out { uvec4 ids[]; };
void main() {
  uvec3 n = gl_NumWorkGroups * gl_WorkGroupSize;
  uvec3 g = gl_GlobalInvocationID;
  uint flat_index = (g.z * n.y + g.y) * n.x + g.x;
  ids[flat_index] = uvec4(g, gl_LocalInvocationIndex + 1000u * (gl_WorkGroupID.x + 10u * gl_WorkGroupID.y + 100u * gl_WorkGroupID.z));
}
