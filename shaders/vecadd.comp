// Vector add from the seed thesis (Chandra 2018, Appendix B): A[i] = A[i] + B[i] over ints.
// The thesis declares fixed 16384-element arrays and launches one invocation per workgroup;
// here the arrays are runtime-sized and workgroups hold 64 invocations, which is how an
// ordinary application would write it (and exercises whole warps rather than single lanes).
#version 450

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) buffer ArrayA { int data[]; } array_a;
layout(std430, set = 0, binding = 1) readonly buffer ArrayB { int data[]; } array_b;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  array_a.data[i] = array_a.data[i] + array_b.data[i];
}
