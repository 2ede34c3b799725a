// SAXPY, y = a * x + y over floats. The scale and the element count arrive as push constants;
// the count is deliberately not a multiple of the workgroup size, so the last workgroup has
// invocations past the end that must leave memory alone (the bounds test below).
#version 450

layout(local_size_x = 64) in;

layout(push_constant) uniform Params {
  float a;
  uint n;
} params;

layout(std430, set = 0, binding = 0) readonly buffer X { float x[]; };
layout(std430, set = 0, binding = 1) buffer Y { float y[]; };

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i < params.n) {
    y[i] = params.a * x[i] + y[i];
  }
}
