// Passes a color (perspective-correct), a NoPerspective value and a flat integer to the
// fragment stage, for tests/graphics/shader_stages_test.cpp.
#version 450

layout(location = 0) in vec4 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 out_color;
layout(location = 1) noperspective out float out_linear;
layout(location = 2) flat out uint out_id;

void main() {
  gl_Position = in_position;
  out_color = in_color;
  out_linear = in_color.x;
  out_id = uint(gl_VertexIndex) * 7u + 1u;
}
