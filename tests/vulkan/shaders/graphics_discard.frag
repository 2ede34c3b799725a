// Graphics tests: the interpolated color, discarding fragments whose alpha is below 0.5.
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;

void main() {
  if (v_color.a < 0.5) discard;
  color = v_color;
}
