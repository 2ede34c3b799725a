#version 450
layout(local_size_x = 256) in;
layout(std430, binding = 0) buffer Y { float y[]; };
layout(std430, binding = 1) readonly buffer X { float x[]; };
layout(push_constant) uniform P { float alpha; } pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < y.length()) y[i] = pc.alpha * x[i] + y[i];
}
