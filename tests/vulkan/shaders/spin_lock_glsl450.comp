#version 450
// The spin lock of spin_lock_vmm.comp under the GLSL.450 memory model (issue 10, item 12):
// relaxed atomics, with memoryBarrier() after taking the lock and before releasing it.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Lock { uint lock; };
layout(set = 0, binding = 1) coherent buffer Counter { uint counter; uint order[]; };
void main() {
  if (gl_LocalInvocationIndex != 0) return;
  while (atomicCompSwap(lock, 0u, 1u) != 0u) {
  }
  memoryBarrier();  // acquire
  const uint c = counter;
  order[c] = gl_WorkGroupID.x;
  counter = c + 1u;
  memoryBarrier();  // release
  atomicExchange(lock, 0u);
}
