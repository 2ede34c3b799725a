// Graphics tests: the interpolated color, written to samples 0 and 2 only (SampleMask output).
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;

void main() {
  color = v_color;
  gl_SampleMask[0] = 0x5;
}
