#version 450
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// Buffer device addresses: a linked list walked through pointers, a pointer array, and pointer
// arithmetic past the end of an allocation (must read zero, and drop the store).
layout(local_size_x = 32) in;
layout(buffer_reference) buffer Node;
layout(buffer_reference, std430, buffer_reference_align = 8) buffer Node { Node next; uint value; uint pad; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Values { uint v[]; };
layout(push_constant) uniform P { Node head; Values values; uint64_t past_end; } pc;
layout(std430, binding = 0) buffer Out { uint result[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint sum = 0;
  Node n = pc.head;
  for (uint k = 0; k < i % 5 && uint64_t(n) != 0; ++k) {
    sum += n.value;
    n = n.next;
  }
  pc.values.v[i] += sum;
  Values beyond = Values(pc.past_end);
  beyond.v[i] = 0xdeadbeefu;
  result[i] = beyond.v[i] + 1u;
}
