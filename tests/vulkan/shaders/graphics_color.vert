// Graphics tests (tests/vulkan/graphics_test.cpp): a position (clip-space x, y, z; w = 1) and a
// color per vertex; each instance moves by `instance_step` in clip space.
#version 450

layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 v_color;

layout(push_constant) uniform Push {
  vec2 instance_step;
} push;

void main() {
  gl_Position = vec4(position.xy + push.instance_step * float(gl_InstanceIndex), position.z, 1.0);
  v_color = color;
}
