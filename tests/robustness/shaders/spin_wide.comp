#version 450
// spin.comp in a workgroup of 1024 invocations: every warp loops until d[0] becomes non-zero,
// which never happens. The watchdog's workgroup budget grows with the warps, so it must stop
// this one after the same instructions per warp as the one-invocation loop.
layout(local_size_x = 1024) in;
layout(set = 0, binding = 0) buffer Data { uint d[]; };
void main() {
  uint i = 0;
  while (d[0] == 0u) { i++; }
  d[1 + gl_LocalInvocationIndex] = i;
}
