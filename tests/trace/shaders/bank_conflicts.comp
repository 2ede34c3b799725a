#version 450
// Writes shared memory with a stride of `stride` words: a known bank-conflict pattern.
layout(local_size_x = 64) in;
layout(constant_id = 0) const uint stride = 1u;
layout(set = 0, binding = 0) buffer Out { uint dst[]; };
shared uint words[64 * 33];
void main() {
  uint i = gl_LocalInvocationID.x;
  words[i * stride] = i;  // @shared_store
  barrier();  // @barrier
  dst[i] = words[i * stride];
}
