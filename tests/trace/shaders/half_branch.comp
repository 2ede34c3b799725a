#version 450
// Even lanes take the branch: exactly half of every warp runs its body.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) buffer Data { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i % 2u == 0u) {
    data[i] = i * 3u;  // @half
  } else {
    data[i] = i + 7u;  // @other
  }
  data[i] += 1u;  // @merge
}
