#version 450
// Reads an r32f storage image: the translator writes suld.b (SpirvToPtx.StorageImagesBecomeSurfaceAccesses).
layout(local_size_x = 1) in;
layout(binding = 0, r32f) uniform readonly image2D image;
layout(std430, binding = 1) buffer Out { float v; };
void main() { v = imageLoad(image, ivec2(0, 0)).x; }
