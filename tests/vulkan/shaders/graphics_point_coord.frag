// Graphics tests: PointCoord as the color (red: x, green: y).
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;

void main() { color = vec4(gl_PointCoord, 0.0, 1.0); }
