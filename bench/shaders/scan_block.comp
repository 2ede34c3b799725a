// One level of a work-efficient exclusive prefix sum (Blelloch 1990; Harris, Sengupta and Owens,
// GPU Gems 3 ch. 39): each workgroup of 256 invocations scans a block of 512 uints in shared
// memory with an up-sweep and a down-sweep (9 levels each, a barrier per level), writes the
// block's exclusive scan to `scanned` and the block's total to `block_sums`. The host scans the
// block sums with this same kernel, level by level, and scan_add_offsets.comp adds them back.
#version 450

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  uint count;
} params;

layout(std430, set = 0, binding = 0) readonly buffer Input { uint input_values[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Scanned { uint scanned[]; };
layout(std430, set = 0, binding = 2) writeonly buffer BlockSums { uint block_sums[]; };

const uint kBlock = 512;
shared uint temp[kBlock];

void main() {
  const uint block = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  const uint lane = gl_LocalInvocationID.x;
  const uint first = block * kBlock + lane;
  const uint second = first + kBlock / 2;
  temp[lane] = first < params.count ? input_values[first] : 0u;
  temp[lane + kBlock / 2] = second < params.count ? input_values[second] : 0u;

  uint offset = 1;
  for (uint width = kBlock / 2; width > 0; width >>= 1) {
    barrier();
    if (lane < width) {
      temp[offset * (2 * lane + 2) - 1] += temp[offset * (2 * lane + 1) - 1];
    }
    offset <<= 1;
  }
  barrier();
  if (lane == 0) {
    block_sums[block] = temp[kBlock - 1];
    temp[kBlock - 1] = 0u;
  }
  for (uint width = 1; width < kBlock; width <<= 1) {
    offset >>= 1;
    barrier();
    if (lane < width) {
      const uint left = offset * (2 * lane + 1) - 1;
      const uint right = offset * (2 * lane + 2) - 1;
      const uint carried = temp[left];
      temp[left] = temp[right];
      temp[right] += carried;
    }
  }
  barrier();
  if (first < params.count) scanned[first] = temp[lane];
  if (second < params.count) scanned[second] = temp[lane + kBlock / 2];
}
