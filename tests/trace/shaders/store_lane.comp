#version 450
// The smallest shader with a memory access: each lane stores its index.
layout(local_size_x = 32) in;
layout(set = 0, binding = 3) buffer Data { uint data[]; };
void main() {
  data[gl_LocalInvocationID.x] = gl_LocalInvocationID.x;
}
