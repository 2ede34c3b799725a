#version 450
// Samples a cube map, which the interpreter does not run (cube face selection and seamless
// filtering are not implemented): pipeline creation must fail naming the instruction, not crash
// or run wrongly.
layout(local_size_x = 1) in;
layout(binding = 0) uniform samplerCube cube;
layout(std430, binding = 1) buffer Out { float v; };
void main() { v = textureLod(cube, vec3(1.0, 0.0, 0.0), 0.0).x; }
