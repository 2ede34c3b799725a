#version 450
// Conversions between float widths and between floats and integers (rows of ops_convert.def).
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 32
#include "common_types.glsl"
#extension GL_EXT_shader_explicit_arithmetic_types_int16 : require
layout(std430, binding = 0) readonly buffer Inputs { uint64_t vs[]; };
layout(std430, binding = 1) writeonly buffer Results { uint64_t rs[]; };
float16_t h(uint64_t v) { return uint16BitsToFloat16(uint16_t(v)); }
float s(uint64_t v) { return uintBitsToFloat(uint(v)); }
double d(uint64_t v) { return uint64BitsToDouble(v); }
uint64_t bits(float16_t x) { return uint64_t(float16BitsToUint16(x)); }
uint64_t bits(float x) { return uint64_t(floatBitsToUint(x)); }
uint64_t bits(double x) { return doubleBitsToUint64(x); }
#define ACC_CONVERT ACC_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  uint64_t v = vs[i];
  uint64_t r = 0;
  switch (params.op) {
#include "ops_convert.def"
  }
  rs[i] = r;
}
