#version 450
// out[i] = 3 * in[i] + i: the kernel newer_compiler_module dresses up as a newer compiler's
// module. Compiled twice: with glslang -g (OpSource with the source text) and with -gV
// (NonSemantic.Shader.DebugInfo.100 instructions instead).
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer In { uint values[]; };
layout(set = 0, binding = 1) buffer Out { uint results[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  uint tripled = 3u * values[i];
  results[i] = tripled + i;
}
