// Dual-source blending (tests/vulkan/graphics_blend_test.cpp): the interpolated color is the
// first source, a constant the second (Location 0, Index 1).
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0, index = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 second;

void main() {
  color = v_color;
  second = vec4(0.2, 0.6, 0.4, 1.0);
}
