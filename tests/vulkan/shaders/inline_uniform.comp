#version 450
// results[i] = i * scale + offset + table[i % 4] + bias, where Params (binding 0) and Bias
// (binding 2) are inline uniform blocks: plain Uniform blocks to the shader.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform Params {
  uint scale;
  uint offset;
  uvec4 table;  // std140: at byte 16
} params;
layout(set = 0, binding = 1) buffer Out { uint results[]; };
layout(set = 0, binding = 2) uniform Bias { uint bias; } other;
void main() {
  uint i = gl_GlobalInvocationID.x;
  results[i] = i * params.scale + params.offset + params.table[i % 4u] + other.bias;
}
