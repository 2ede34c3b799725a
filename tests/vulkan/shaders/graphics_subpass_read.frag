// Input attachments (tests/vulkan/graphics_subpass_test.cpp): the second subpass reads the first
// subpass's color and depth at its own pixel and writes (b, g, r, depth).
#version 450

layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput gbuffer_color;
layout(input_attachment_index = 1, set = 0, binding = 1) uniform subpassInput gbuffer_depth;
layout(location = 0) out vec4 color;

void main() {
  const vec4 c = subpassLoad(gbuffer_color);
  color = vec4(c.b, c.g, c.r, subpassLoad(gbuffer_depth).r);
}
