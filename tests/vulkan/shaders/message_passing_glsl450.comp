#version 450
// The message passing of message_passing_vmm.comp under the GLSL.450 memory model (issue 10,
// item 12): plain device-scope atomics, ordered by memoryBarrier() on both sides of the flag
// (OpMemoryBarrier, Device scope, AcquireRelease), on a coherent buffer.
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
  memoryBarrierBuffer();
  barrier();
  if (lid == 0) {
    memoryBarrier();  // release: the data before the flag
    atomicExchange(sync.flags[t], 1u);
    uint got = 1u;
    if (t > 0u) {
      got = 0u;
      for (uint spin = 0u; spin < kSpinLimit && got == 0u; ++spin) got = atomicAdd(sync.flags[t - 1u], 0u);
    }
    memoryBarrier();  // acquire: the flag before the data
    seen = got;
  }
  memoryBarrierBuffer();
  barrier();
  if (t == 0u) {
    if (lid == 0) result[0] = 1u;
  } else if (seen == 0u) {
    if (lid == 0) result[t] = 4u;
  } else {
    const bool right = data[(t - 1u) * 64u + lid] == (t - 1u) * 1000u + lid + 1u;
    atomicOr(result[t], right ? 1u : 2u);
  }
}
