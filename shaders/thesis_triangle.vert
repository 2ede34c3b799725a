// The seed thesis's vertex shader (its Appendix C), for Vulkan GLSL: rotates the upright
// triangle 90 degrees clockwise on screen by replacing (x, y) with (-y, x).
#version 450

layout(location = 0) in vec3 vertex_position;

void main() {
  gl_Position = vec4(-vertex_position.y, vertex_position.x, vertex_position.z, 1.0);
}
