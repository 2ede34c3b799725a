#version 450
// Reads with a stride of `stride` elements and writes contiguously: the read's sectors grow
// with the stride, the write's stay at 4 per warp.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer In { uint src[]; };
layout(set = 0, binding = 1) writeonly buffer Out { uint dst[]; };
layout(push_constant) uniform Push { uint stride; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint v = src[i * stride];  // @read
  dst[i] = v;  // @write
}
