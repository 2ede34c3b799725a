// Writes its interpolated inputs to two color attachments and discards pixels whose flat id
// is 8 (the second triangle's provoking vertex), for tests/graphics/shader_stages_test.cpp.
#version 450

layout(location = 0) in vec4 in_color;
layout(location = 1) noperspective in float in_linear;
layout(location = 2) flat in uint in_id;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_extra;

void main() {
  if (in_id == 8u) discard;
  out_color = in_color;
  out_extra = vec4(in_linear, float(in_id) / 255.0, gl_FrontFacing ? 1.0 : 0.0, dFdx(gl_FragCoord.x));
}
