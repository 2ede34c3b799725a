// Prefix sum, pass 2 of 2 (see samples/prefix_sum.cpp): after the block totals have themselves
// been scanned, block b + 1 of a level adds the inclusive sum of blocks 0..b to each of its
// elements, which turns the per-block scans into one scan of the whole level. Workgroup w
// handles block w + 1 (block 0 needs nothing), with strided accesses so that neighbouring lanes
// touch neighbouring words.
#version 450

#define WORKGROUP_SIZE 256
#define ITEMS 4
#define BLOCK (WORKGROUP_SIZE * ITEMS)
layout(local_size_x = WORKGROUP_SIZE) in;

layout(push_constant) uniform Params {
  uint data_offset;
  uint sums_offset;  // the scanned block totals of this level
  uint n;
} params;

layout(std430, set = 0, binding = 0) buffer Data { uint data[]; };

void main() {
  const uint block = gl_WorkGroupID.x + 1;
  const uint offset = data[params.sums_offset + block - 1];
  for (uint item = 0; item < ITEMS; ++item) {
    const uint i = block * BLOCK + item * WORKGROUP_SIZE + gl_LocalInvocationID.x;
    if (i < params.n) data[params.data_offset + i] += offset;
  }
}
