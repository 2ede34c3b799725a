#version 450
// Half of the workgroup reaches a barrier the other half never does (undefined behaviour in
// SPIR-V: the barrier is in non-uniform control flow). The issue asks for a barrier-deadlock
// report; silently releasing the waiting half is the wrong answer.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { uint d[]; };
shared uint s[64];
void main() {
  uint lid = gl_LocalInvocationID.x;
  s[lid] = lid;
  if (lid < 32u) {
    barrier();
    d[lid] = s[63u - lid];
  } else {
    d[lid] = 7u;
  }
}
