// Buffer blocks declared as fixed arrays longer than 2^20 elements, the way an FFT library
// sizes its work buffers: a 4M-float storage block (16 MiB) and a uniform block of 2^20 + 1
// vec4s. Each invocation touches a few elements at the start and at the very end of the
// storage range and reads the uniform table near its start (a uniform binding range is small
// on most drivers; the declared length is what matters). The host program checks every value.
#version 450
layout(local_size_x = 64) in;

const uint kBigLength = 4194304u;  // 2^22 floats

layout(std430, binding = 0) buffer Big { float data[kBigLength]; } big;
layout(std140, binding = 1) uniform Table { vec4 rows[1048577]; } table;
layout(std430, binding = 2) buffer Report { uint length_seen; uint pad; float seen[]; } report;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  const uint tail = kBigLength - 64u + i;
  // Read what the host wrote at both ends, then overwrite them.
  report.seen[2u * i] = big.data[i];
  report.seen[2u * i + 1u] = big.data[tail];
  big.data[i] = table.rows[i].x + float(i);
  big.data[tail] = table.rows[i].y * 2.0 - float(i);
  if (i == 0u) report.length_seen = uint(big.data.length());
}
