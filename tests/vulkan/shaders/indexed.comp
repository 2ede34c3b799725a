#version 450
// bufs[pc.index].v[i] += u.value: one element of a storage buffer array, chosen at run time, and
// an addend from a uniform buffer. The descriptor indexing tests bind only some elements
// (partially bound, variable count) or rewrite the set after recording (update after bind).
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform U { int value; } u;
layout(set = 0, binding = 1) buffer B { int v[]; } bufs[4];  // highest: may be variable-count
layout(push_constant) uniform Push {
  uint index;
  uint count;
} pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) bufs[pc.index].v[i] += u.value;
}
