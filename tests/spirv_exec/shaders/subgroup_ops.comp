#version 450
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require
#extension GL_KHR_shader_subgroup_vote : require
// Subgroup operations under divergence: only odd lanes take part in the second half.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Out { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint base = i * 8;
  data[base + 0] = subgroupAdd(i);
  data[base + 1] = subgroupInclusiveAdd(1u);
  data[base + 2] = subgroupExclusiveAdd(i);
  data[base + 3] = subgroupBallotBitCount(subgroupBallot(i % 3 == 0));
  data[base + 4] = subgroupShuffleXor(i, 1u);
  data[base + 5] = gl_SubgroupSize;
  if ((gl_SubgroupInvocationID & 1u) == 1u) {
    data[base + 6] = subgroupMax(i);
    data[base + 7] = subgroupAll(i > 0u) ? 1u : 0u;
  } else {
    data[base + 6] = subgroupElect() ? 1u : 0u;
    data[base + 7] = subgroupBroadcastFirst(i);
  }
}
