// stencil_scene's vertex shader for the flat, blended triangles and the mask: clip-space
// positions (w = 1) and a color.
#version 450

layout(location = 0) in vec2 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 out_color;

void main() {
  gl_Position = vec4(in_position, 0.0, 1.0);
  out_color = in_color;
}
