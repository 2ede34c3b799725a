#version 450
// A data-dependent endless loop: the watchdog must stop it.
layout(local_size_x = 32) in;
layout(std430, binding = 0) buffer Data { uint data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  while (data[0] == 0u) { data[i + 1] += 1u; }
}
