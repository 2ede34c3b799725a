#version 450
// Uses a storage image, which the interpreter does not run yet: pipeline creation must fail
// naming the instruction, not crash or run wrongly.
layout(local_size_x = 1) in;
layout(binding = 0, r32f) uniform readonly image2D image;
layout(std430, binding = 1) buffer Out { float v; };
void main() { v = imageLoad(image, ivec2(0, 0)).x; }
