#version 450
// Buffer device addresses (GL_EXT_buffer_reference): dst[i] = src[i] * 2 + 1, where src comes
// in the push constants as a reference and dst as a raw 64-bit address plus a byte offset, so
// that both OpLoad through a PhysicalStorageBuffer pointer and OpConvertUToPtr are exercised.
// The last element's value is also stored through a pointer read from a buffer (Node.next).
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
layout(local_size_x = 64) in;
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Ints { int v[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) buffer Node {
  Ints next;
  int value;
};
layout(push_constant) uniform Push {
  Ints src;
  uint64_t dst_address;
  Node node;
  uint count;
} pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  Ints dst = Ints(pc.dst_address + 16);  // the results start 16 bytes into the buffer
  dst.v[i] = pc.src.v[i] * 2 + 1;
  if (i == 0) pc.node.next.v[0] = pc.node.value;
}
