#version 450
#pragma use_vulkan_memory_model
#extension GL_KHR_memory_scope_semantics : require
// Message passing between workgroups under the Vulkan memory model (issue 10, item 12). Each
// workgroup takes a ticket in the order workgroups start, writes 64 words for its ticket, then
// releases the ticket's flag (a device-scope release store); then it acquires the flag of the
// ticket before its own and checks that ticket's 64 words. That ticket belongs to a workgroup
// that has already started, and which waits for nothing before its release, so the wait ends;
// it is still bounded (Vulkan guarantees no forward progress between workgroups), and a wait
// that gives up is reported as such, never as a wrong answer.
// result[t]: bit 0 some invocation saw the right word, bit 1 some saw a wrong one, 4: gave up.
layout(local_size_x = 64) in;
layout(constant_id = 0) const uint kSpinLimit = 524288;  // ~5M warp instructions, under the watchdog
layout(set = 0, binding = 0) buffer Sync { uint next_ticket; uint flags[]; } sync;
layout(set = 0, binding = 1) coherent buffer Data { uint data[]; };
layout(set = 0, binding = 2) buffer Result { uint result[]; };
shared uint ticket;
shared uint seen;
void main() {
  const uint lid = gl_LocalInvocationIndex;
  if (lid == 0) ticket = atomicAdd(sync.next_ticket, 1u);
  barrier();
  const uint t = ticket;
  data[t * 64 + lid] = t * 1000u + lid + 1u;
  // Every invocation's store happens before invocation 0's release.
  controlBarrier(gl_ScopeWorkgroup, gl_ScopeWorkgroup, gl_StorageSemanticsBuffer | gl_StorageSemanticsShared,
                 gl_SemanticsAcquireRelease);
  if (lid == 0) {
    atomicStore(sync.flags[t], 1u, gl_ScopeDevice, gl_StorageSemanticsBuffer,
                gl_SemanticsRelease | gl_SemanticsMakeAvailable);
    uint got = 1u;
    if (t > 0u) {
      got = 0u;
      for (uint spin = 0u; spin < kSpinLimit && got == 0u; ++spin) {
        got = atomicLoad(sync.flags[t - 1u], gl_ScopeDevice, gl_StorageSemanticsBuffer,
                         gl_SemanticsAcquire | gl_SemanticsMakeVisible);
      }
    }
    seen = got;
  }
  controlBarrier(gl_ScopeWorkgroup, gl_ScopeWorkgroup, gl_StorageSemanticsBuffer | gl_StorageSemanticsShared,
                 gl_SemanticsAcquireRelease);
  if (t == 0u) {
    if (lid == 0) result[0] = 1u;
  } else if (seen == 0u) {
    if (lid == 0) result[t] = 4u;
  } else {
    const bool right = data[(t - 1u) * 64u + lid] == (t - 1u) * 1000u + lid + 1u;
    atomicOr(result[t], right ? 1u : 2u);
  }
}
