#version 450
// Lane i runs i % 13 + 20 iterations with a barrier in between halves: warp runs long enough
// to fill several instruction batches (simt/observer.h: kInstructionBatch), loops that diverge
// and a pause at the barrier.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Data { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint sum = 0u;
  for (uint k = 0u; k < i % 13u + 20u; ++k) sum += k * i;  // @loop
  barrier();
  if (i % 3u == 0u) sum ^= 0x55u;  // @tail
  data[i] = sum;
}
