#version 450
#extension GL_EXT_shader_atomic_float : enable
// A float atomic on an image texel, which vksim does not advertise (shaderImageFloat32AtomicAdd):
// pipeline creation must fail naming the feature, not run the atomic as a no-op.
layout(local_size_x = 1) in;
layout(binding = 0, r32f) uniform image2D texels;
layout(std430, binding = 1) buffer Out { float v; };
void main() { v = imageAtomicAdd(texels, ivec2(0, 0), 1.0); }
