// Multisampled input attachments (subpassInputMS), which vksim refuses by name
// (tests/vulkan/graphics_subpass_test.cpp).
#version 450

layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInputMS gbuffer_color;
layout(location = 0) out vec4 color;

void main() { color = subpassLoad(gbuffer_color, gl_SampleID); }
