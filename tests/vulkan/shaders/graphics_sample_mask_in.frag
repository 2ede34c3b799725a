// Graphics tests: the fragment's SampleMaskIn (its covered samples AND the pipeline's sample
// mask) divided by 16 as the red channel.
#version 450

layout(location = 0) out vec4 color;

void main() { color = vec4(float(gl_SampleMaskIn[0]) / 16.0, 0.0, 0.0, 1.0); }
