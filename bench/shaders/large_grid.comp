// A grid of millions of one-invocation workgroups (the large_grid sample's last grid): each
// workgroup adds a value derived from its gl_WorkGroupID and gl_NumWorkGroups to its own word,
// so the time is the driver's per-workgroup overhead, not the shader's work. The host checks
// every word, which catches a workgroup that is skipped, run twice or given the wrong id.
#version 450

layout(local_size_x = 1) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) buffer Output { uint words[]; };

void main() {
  const uvec3 id = gl_WorkGroupID;
  const uvec3 count = gl_NumWorkGroups;
  const uint index = (id.z * count.y + id.y) * count.x + id.x;
  // The same formula as LargeGridValue in workloads.cpp (uint arithmetic wraps on both).
  const uint value = id.x * 0x9E3779B1u + id.y * 0x85EBCA77u + id.z * 0xC2B2AE3Du +
                     (count.x ^ (count.y << 8) ^ (count.z << 16));
  if (index < params.count) {
    atomicAdd(words[index], value + 1u);
  }
}
