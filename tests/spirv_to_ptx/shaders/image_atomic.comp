#version 450
// An image atomic, which the SPIR-V path runs but the translator does not: the translation must
// fail naming what it cannot translate (SpirvToPtx.RefusalsName...).
layout(local_size_x = 1) in;
layout(binding = 0, r32ui) uniform uimage2D counters;
void main() { imageAtomicAdd(counters, ivec2(0, 0), 1u); }
