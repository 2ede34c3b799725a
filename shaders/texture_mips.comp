// texture_mips sample: samples a mipmapped texture with trilinear filtering at a level of detail
// that varies across the output (textureLod: explicit LOD, as compute shaders have no
// derivatives) and writes each result into a storage image. Coordinates reach a little past
// [0, 1] on both sides, so clamp-to-edge addressing is exercised too.
#version 450

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D texture_in;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D result;

layout(push_constant) uniform Push {
  uint width;       // of the result image
  uint height;
  float lod_scale;  // LOD = x * lod_scale + lod_bias
  float lod_bias;
} push;

void main() {
  const uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= push.width || id.y >= push.height) return;
  const vec2 uv = (vec2(id) + 0.5) / vec2(push.width, push.height) * 1.25 - 0.125;
  const float lod = float(id.x) * push.lod_scale + push.lod_bias;
  imageStore(result, ivec2(id), textureLod(texture_in, uv, lod));
}
