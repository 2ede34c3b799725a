// Block-compressed textures (tests/vulkan/image_bc_test.cpp): every texel of an 8x8 image (2x2
// blocks) fetched, sampled with nearest filtering at its centre, and sampled with linear
// filtering a little off its centre (so each result mixes four texels, across block edges too).
// One workgroup of 64 invocations, one texel each.
#version 450

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform sampler2D nearest_texture;  // NEAREST, CLAMP_TO_EDGE
layout(set = 0, binding = 1) uniform sampler2D linear_texture;   // LINEAR, CLAMP_TO_EDGE
layout(set = 0, binding = 2) buffer Results { vec4 fetched[64]; vec4 nearest[64]; vec4 linear[64]; } results;

void main() {
  const uint i = gl_LocalInvocationIndex;
  const ivec2 texel = ivec2(i % 8u, i / 8u);
  results.fetched[i] = texelFetch(nearest_texture, texel, 0);
  results.nearest[i] = textureLod(nearest_texture, (vec2(texel) + 0.5) / 8.0, 0.0);
  results.linear[i] = textureLod(linear_texture, (vec2(texel) + vec2(0.25, 0.875)) / 8.0, 0.0);
}
