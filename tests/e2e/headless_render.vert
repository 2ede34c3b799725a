// headless_render's vertex shader: positions in pixels of a 160x120 target, mapped to clip space
// here, and a color per vertex.
#version 450

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_color;
layout(location = 0) out vec3 out_color;

void main() {
  gl_Position = vec4(in_position.x / 80.0 - 1.0, in_position.y / 60.0 - 1.0, in_position.z, 1.0);
  out_color = in_color;
}
