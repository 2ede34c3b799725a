#version 450
#extension GL_EXT_shader_image_load_formatted : require
// Storage formats round trip (tests/vulkan/storage_formats_test.cpp): every texel of a 4x4
// storage image and of a 16-element storage texel buffer, read and written without a declared
// format, so the view's format decodes and encodes it (float texel class).
layout(local_size_x = 16) in;
layout(set = 0, binding = 0) uniform readonly image2D source_image;
layout(set = 0, binding = 1) uniform writeonly image2D destination_image;
layout(set = 0, binding = 2) uniform readonly imageBuffer source_texels;
layout(set = 0, binding = 3) uniform writeonly imageBuffer destination_texels;
void main() {
  const uint i = gl_LocalInvocationIndex;
  const ivec2 texel = ivec2(i % 4u, i / 4u);
  imageStore(destination_image, texel, imageLoad(source_image, texel));
  imageStore(destination_texels, int(i), imageLoad(source_texels, int(i)));
}
