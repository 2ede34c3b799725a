#version 450
#extension GL_ARB_sparse_texture2 : enable
// A sparse-residency sample, which the interpreter does not run (vksim has no sparse images):
// pipeline creation must fail naming the instruction, not crash or run wrongly.
layout(local_size_x = 1) in;
layout(binding = 0) uniform sampler2D tex;
layout(std430, binding = 1) buffer Out { float v; };
void main() {
  vec4 texel;
  const int code = sparseTextureLodARB(tex, vec2(0.5), 0.0, texel);
  v = texel.x + float(code);
}
