#version 450
layout(local_size_x = 256) in;
layout(std430, binding = 0) buffer A { int a[]; };
layout(std430, binding = 1) readonly buffer B { int b[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < a.length()) a[i] = a[i] + b[i];
}
