#version 450
// Writes and reads around its bindings: indices before the start (negative offsets), past the
// end of the descriptor range, and in workgroup memory past its array. Every such store must be
// dropped and every such load read zero (robustBufferAccess2 rules); nothing else may change.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) buffer A { uint a[]; };
layout(std430, set = 0, binding = 1) buffer B { uint b[]; };
layout(push_constant) uniform P { int offset; int stride; } pc;
shared uint s[16];
void main() {
  int i = int(gl_GlobalInvocationID.x) * pc.stride + pc.offset;
  a[i] = 0xdeadbeefu;
  s[gl_LocalInvocationID.x * 7u] = a[i + 3];  // mostly past the end of s
  barrier();
  b[gl_GlobalInvocationID.x] = a[i - 100000] + s[gl_LocalInvocationID.x % 16u] + 1u;
}
