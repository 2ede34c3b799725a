#version 450
// a[i] += b[i] + bias over a 2-D grid of `width` columns; the vecadd of issue 2 when height 1.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer A { int a[]; };
layout(set = 0, binding = 1) readonly buffer B { int b[]; };
layout(push_constant) uniform Push {
  uint width;
  uint count;
  int bias;
} pc;
void main() {
  uint x = gl_GlobalInvocationID.x;
  uint i = gl_GlobalInvocationID.y * pc.width + x;
  if (x < pc.width && i < pc.count) a[i] = a[i] + b[i] + pc.bias;
}
