#version 450
// Every lane adds to one counter; every fourth lane also adds to its own slot.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Counters { uint counter; uint slots[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  atomicAdd(counter, 1u);  // @contended
  if (i % 4u == 0u) atomicAdd(slots[i], 1u);  // @distinct
}
