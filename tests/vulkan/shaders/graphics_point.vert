// Graphics tests (graphics_state_test.cpp): graphics_color.vert for points, whose PointSize is
// 16 times the vertex color's alpha (the color reaches the fragment shader with alpha 1).
#version 450

layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 v_color;

layout(push_constant) uniform Push {
  vec2 instance_step;
} push;

void main() {
  gl_Position = vec4(position.xy + push.instance_step * float(gl_InstanceIndex), position.z, 1.0);
  gl_PointSize = 16.0 * color.a;
  v_color = vec4(color.rgb, 1.0);
}
