// Graphics tests (graphics_state_test.cpp): SampleId and SamplePosition as the color, which
// makes the fragment shader run once per sample.
#version 450

layout(location = 0) out vec4 color;

void main() { color = vec4(gl_SamplePosition, float(gl_SampleID), 1.0); }
