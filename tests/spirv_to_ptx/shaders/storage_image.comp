#version 450
// Reads a storage image, which the SPIR-V path runs but the translator does not yet: the
// translation must fail naming what it cannot translate (SpirvToPtx.RefusalsName...).
layout(local_size_x = 1) in;
layout(binding = 0, r32f) uniform readonly image2D image;
layout(std430, binding = 1) buffer Out { float v; };
void main() { v = imageLoad(image, ivec2(0, 0)).x; }
