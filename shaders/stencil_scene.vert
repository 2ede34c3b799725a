// stencil_scene's vertex shader for the textured layer: clip-space positions (w = 1), a color
// and a texture coordinate.
#version 450

layout(location = 0) in vec2 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec2 out_uv;

void main() {
  gl_Position = vec4(in_position, 0.0, 1.0);
  out_color = in_color;
  out_uv = in_uv;
}
