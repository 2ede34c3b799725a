#version 450
// An endless loop with a workgroup barrier in it, over many warps: the watchdog must stop the
// dispatch after about its budget in total, not after the budget once per warp.
layout(local_size_x = 1024) in;
layout(std430, binding = 0) buffer Data { uint d[]; };
void main() {
  uint i = 0;
  while (d[0] == 0u) {
    barrier();
    i++;
  }
  d[1 + gl_LocalInvocationID.x] = i;
}
