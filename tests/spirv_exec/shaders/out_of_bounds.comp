#version 450
// Reads and writes far past the end of the bound range: loads give zero, stores are dropped.
layout(local_size_x = 32) in;
layout(std430, binding = 0) buffer Data { uint data[]; };
layout(push_constant) uniform P { uint offset; } pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint v = data[i + pc.offset];
  data[i + pc.offset] = 0xdeadbeefu;
  data[i] = v + 1u;
}
