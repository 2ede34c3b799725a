#version 450
// A four-way switch on the lane: one split of the warp into four paths.
layout(local_size_x = 32) in;
layout(set = 0, binding = 0) buffer Data { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint v = 0u;
  switch (i % 4u) {
    case 0u: v = 10u; break;
    case 1u: v = 20u; break;
    case 2u: v = 30u; break;
    default: v = 40u; break;
  }
  data[i] = v;  // @after_switch
}
