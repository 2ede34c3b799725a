// Prefix sum, pass 1 of 2 (see samples/prefix_sum.cpp): inclusive scan of one 1024-element block
// per workgroup, in place, plus the block's total for the next level. Each of the 256
// invocations scans its 4 consecutive elements serially; subgroupInclusiveAdd scans those
// per-invocation totals within each subgroup; the subgroups' totals are scanned in shared memory
// (Hillis-Steele, a barrier after each read and each write, since gl_NumSubgroups depends on the
// device's subgroup size); then every element gets its invocation's exclusive prefix added.
//
// All levels of the multi-level scan live in one buffer: `data_offset` and `sums_offset` say
// where this level's elements and the next level's block totals begin.
#version 450
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#define WORKGROUP_SIZE 256
#define ITEMS 4
#define BLOCK (WORKGROUP_SIZE * ITEMS)
layout(local_size_x = WORKGROUP_SIZE) in;

layout(push_constant) uniform Params {
  uint data_offset;
  uint sums_offset;
  uint n;  // elements at this level
} params;

layout(std430, set = 0, binding = 0) buffer Data { uint data[]; };

// One entry per subgroup; a subgroup may be as small as one invocation.
shared uint subgroup_totals[WORKGROUP_SIZE];

void main() {
  const uint local = gl_LocalInvocationID.x;
  const uint first = gl_WorkGroupID.x * BLOCK + local * ITEMS;

  uint scanned[ITEMS];
  uint running = 0;
  for (uint item = 0; item < ITEMS; ++item) {
    const uint i = first + item;
    running += i < params.n ? data[params.data_offset + i] : 0;
    scanned[item] = running;
  }

  // Every invocation stays active up to here (out-of-range ones contribute 0), so subgroups are
  // full and the barriers below are in uniform control flow.
  const uint within_subgroup = subgroupInclusiveAdd(running);
  const uint subgroup_total = subgroupAdd(running);
  if (subgroupElect()) subgroup_totals[gl_SubgroupID] = subgroup_total;
  barrier();
  for (uint offset = 1; offset < gl_NumSubgroups; offset *= 2) {
    uint addend = 0;
    if (local < gl_NumSubgroups && local >= offset) addend = subgroup_totals[local - offset];
    barrier();
    if (local < gl_NumSubgroups) subgroup_totals[local] += addend;
    barrier();
  }

  const uint before_subgroup = gl_SubgroupID > 0 ? subgroup_totals[gl_SubgroupID - 1] : 0;
  const uint exclusive = before_subgroup + within_subgroup - running;
  for (uint item = 0; item < ITEMS; ++item) {
    const uint i = first + item;
    if (i < params.n) data[params.data_offset + i] = scanned[item] + exclusive;
  }
  if (local == 0) {
    data[params.sums_offset + gl_WorkGroupID.x] = subgroup_totals[gl_NumSubgroups - 1];
  }
}
