// BC6H/BC7 textures of every mode and partition (tests/vulkan/image_bc_test.cpp): every texel of
// a 128x64 image (32x16 blocks) fetched. One workgroup of 64 invocations, 128 texels each.
#version 450

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform sampler2D blocks;
layout(set = 0, binding = 1) buffer Results { vec4 texels[128 * 64]; } results;

void main() {
  for (uint i = gl_LocalInvocationIndex; i < 128u * 64u; i += 64u) {
    results.texels[i] = texelFetch(blocks, ivec2(i % 128u, i / 128u), 0);
  }
}
