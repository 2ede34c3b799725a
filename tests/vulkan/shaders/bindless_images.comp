#version 450
#extension GL_EXT_nonuniform_qualifier : require
// Bindless images (tests/vulkan/bindless_images_test.cpp): arrays of sampled images, storage
// images, uniform and storage texel buffers, each indexed with a different element per lane
// (nonuniformEXT). Lane i uses texture which[i] (a runtime-sized, partially bound array) and
// element which[i] % 8 of the others.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer Which { uint which[64]; };
layout(set = 0, binding = 1) writeonly buffer Seen { vec4 fetched[64]; vec4 sampled[64]; uvec4 tags[64]; } seen;
layout(set = 0, binding = 2, r32ui) uniform uimage2D counters[8];   // 2x1: (0, 0) counts, (1, 0) a tag
layout(set = 0, binding = 3) uniform usamplerBuffer tag_buffers[8];  // R32_UINT x 4
layout(set = 0, binding = 4, r32ui) uniform uimageBuffer slots[8];  // R32_UINT x 64
layout(set = 0, binding = 5) uniform sampler2D textures[];          // 2x2 RGBA8 each
void main() {
  const uint i = gl_LocalInvocationIndex;
  const uint k = which[i], j = k % 8u;
  const ivec2 texel = ivec2(i % 2u, (i / 2u) % 2u);
  seen.fetched[i] = texelFetch(textures[nonuniformEXT(k)], texel, 0);
  seen.sampled[i] = textureLod(textures[nonuniformEXT(k)], (vec2(texel) + 0.5) / 2.0, 0.0);
  const uint counter_tag = imageLoad(counters[nonuniformEXT(j)], ivec2(1, 0)).x;
  imageAtomicAdd(counters[nonuniformEXT(j)], ivec2(0, 0), 1u);
  imageStore(slots[nonuniformEXT(j)], int(i), uvec4(i + 1u));
  seen.tags[i] = uvec4(texelFetch(tag_buffers[nonuniformEXT(j)], 2).x, counter_tag, k, j);
}
