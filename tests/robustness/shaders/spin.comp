#version 450
// Loops until d[0] becomes non-zero, which never happens: the watchdog must lose the device.
layout(local_size_x = 1) in;
layout(set = 0, binding = 0) buffer Data { uint d[]; };
void main() {
  uint i = 0;
  while (d[0] == 0u) { i++; }
  d[1] = i;
}
