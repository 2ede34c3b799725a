// Image instructions, one result each into `results` (tests/vulkan/image_shader_test.cpp checks
// them against a CPU reference): storage reads in and out of bounds, fetch of a mip level,
// nearest sampling with a constant offset, gathers (plain, with an offset), size and level
// queries, uniform and storage texel buffers, and atomics on an R32_UINT storage image. One
// workgroup of 64 invocations. (Depth-compare sampling: image_depth_compare.comp; BC textures:
// image_bc.comp.)
#version 450

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D storage_in;      // 4x3
layout(set = 0, binding = 1) uniform sampler2D texture_in;                      // 4x4 RGBA8, 3 levels
layout(set = 0, binding = 2) uniform samplerBuffer uniform_texels;              // R32_SFLOAT x 8
layout(set = 0, binding = 3, r32ui) uniform uimageBuffer storage_texels;        // R32_UINT x 64
layout(set = 0, binding = 4, r32ui) uniform uimage2D counters;                  // 2x1 R32_UINT
layout(set = 0, binding = 5, rgba8) uniform writeonly image2D storage_out;      // 2x2 RGBA8
layout(set = 0, binding = 6) buffer Results { vec4 v[16]; uint old[64]; } results;

void main() {
  const uint i = gl_LocalInvocationIndex;
  // Every invocation: one atomic (its old value) and one texel-buffer store; the store past the
  // end is dropped.
  results.old[i] = imageAtomicAdd(counters, ivec2(0, 0), 1u);
  imageAtomicMax(counters, ivec2(1, 0), i * 3u);
  imageAtomicAdd(counters, ivec2(2, 0), 1u);  // outside: does nothing, returns 0
  imageStore(storage_texels, int(i), uvec4(i * 7u + 1u));
  imageStore(storage_texels, int(i) + 64, uvec4(99u));
  if (i != 0) return;
  results.v[0] = imageLoad(storage_in, ivec2(1, 2));
  results.v[1] = imageLoad(storage_in, ivec2(-1, 0)) + imageLoad(storage_in, ivec2(4, 0)) +
                 imageLoad(storage_in, ivec2(0, 3));  // each zero
  results.v[2] = texelFetch(texture_in, ivec2(1, 0), 1);
  results.v[3] = textureLodOffset(texture_in, vec2(0.3, 0.6), 0.0, ivec2(1, -1));  // nearest
  results.v[4] = textureGather(texture_in, vec2(0.5, 0.5), 1);
  results.v[5] = textureGatherOffset(texture_in, vec2(0.25, 0.25), ivec2(1, 1), 2);
  results.v[6] = textureLod(texture_in, vec2(0.6, 0.1), 1.4);  // nearest level: round(1.4) = 1
  results.v[7] = textureGrad(texture_in, vec2(0.1, 0.9), vec2(0.5, 0.0), vec2(0.0, 0.5));  // LOD 1
  results.v[8] = vec4(textureQueryLevels(texture_in), textureSize(texture_in, 1), textureSize(uniform_texels));
  results.v[9] = vec4(imageSize(storage_in), imageSize(storage_texels), imageSize(counters).x);
  results.v[10] = vec4(texelFetch(uniform_texels, 3).r, texelFetch(uniform_texels, 8).r,
                       texelFetch(uniform_texels, -1).r, texelFetch(texture_in, ivec2(0, 0), 3).r);
  imageStore(storage_out, ivec2(1, 1), vec4(0.25, 1.5, -2.0, 0.6));  // clamped to [0, 1]
  imageStore(storage_out, ivec2(2, 0), vec4(1.0));                    // outside: dropped
}
