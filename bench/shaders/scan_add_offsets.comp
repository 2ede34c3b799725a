// Second half of a prefix-sum level (see scan_block.comp): adds each 512-element block's offset,
// the exclusive scan of the block sums, to every element of the block.
#version 450

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) buffer Scanned { uint scanned[]; };
layout(std430, set = 0, binding = 1) readonly buffer Offsets { uint offsets[]; };

const uint kBlock = 512;

void main() {
  const uint block = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  const uint first = block * kBlock + gl_LocalInvocationID.x;
  const uint second = first + kBlock / 2;
  const uint offset = offsets[block];
  if (first < params.count) scanned[first] += offset;
  if (second < params.count) scanned[second] += offset;
}
