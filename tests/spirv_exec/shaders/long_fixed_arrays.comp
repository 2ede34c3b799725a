// Fixed arrays far past 2^20 elements in memory: a 4M-float storage block, and a private array
// of 2^20 + 16 bytes. Each invocation writes and reads a few elements at both ends.
#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_int8 : require
layout(local_size_x = 4) in;
const uint kLength = 4194304u;
layout(std430, binding = 0) buffer Big { float data[kLength]; } big;
int8_t scratch[1048592];
void main() {
  const uint i = gl_LocalInvocationIndex;
  scratch[i] = int8_t(i + 1u);
  scratch[1048591u - i] = int8_t(-int(i) - 1);
  big.data[kLength - 1u - i] = big.data[i] * 2.0 + float(scratch[i]) + float(scratch[1048591u - i]) * 0.5;
}
