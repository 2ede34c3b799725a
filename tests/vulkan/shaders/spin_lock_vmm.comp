#version 450
#pragma use_vulkan_memory_model
#extension GL_KHR_memory_scope_semantics : require
// A spin lock under the Vulkan memory model (issue 10, item 12): one invocation of every
// workgroup takes the lock (compare-exchange with acquire), increments a plain, non-atomic
// counter, appends its workgroup to a list, and releases the lock (store with release). A
// holder waits for nothing, so every wait ends; a lost increment or a duplicated slot shows a
// broken lock. With the lock held from the start (the host writes 1), nothing ever releases
// it: the watchdog must lose the device.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Lock { uint lock; };
layout(set = 0, binding = 1) coherent buffer Counter { uint counter; uint order[]; };
void main() {
  if (gl_LocalInvocationIndex != 0) return;
  while (atomicCompSwap(lock, 0u, 1u, gl_ScopeDevice, gl_StorageSemanticsBuffer,
                        gl_SemanticsAcquire | gl_SemanticsMakeVisible, gl_StorageSemanticsBuffer,
                        gl_SemanticsRelaxed) != 0u) {
  }
  const uint c = counter;
  order[c] = gl_WorkGroupID.x;
  counter = c + 1u;
  atomicStore(lock, 0u, gl_ScopeDevice, gl_StorageSemanticsBuffer, gl_SemanticsRelease | gl_SemanticsMakeAvailable);
}
