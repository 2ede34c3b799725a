// Large grids: every workgroup of a dispatch adds a value derived from its gl_WorkGroupID and
// gl_NumWorkGroups to its own word of the output, once per invocation (atomically, plus the
// invocation's index + 1), so the host can tell a workgroup that ran twice, not at all, with the
// wrong id or with a missing invocation. The invocations per workgroup are specialization
// constant 0, so one module serves every workgroup size. `base` places each dispatch's words in
// the shared output buffer.
#version 450

layout(local_size_x_id = 0) in;

layout(push_constant) uniform Params { uint base; } params;

layout(std430, set = 0, binding = 0) buffer Output { uint words[]; };

void main() {
  const uvec3 id = gl_WorkGroupID;
  const uvec3 count = gl_NumWorkGroups;
  const uint index = (id.z * count.y + id.y) * count.x + id.x;
  // Same formula as WorkgroupValue in samples/large_grid.cpp (uint arithmetic wraps on both).
  const uint value = id.x * 0x9E3779B1u + id.y * 0x85EBCA77u + id.z * 0xC2B2AE3Du +
                     (count.x ^ (count.y << 8) ^ (count.z << 16));
  atomicAdd(words[params.base + index], value + gl_LocalInvocationIndex + 1);
}
