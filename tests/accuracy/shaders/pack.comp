#version 450
// GLSL.std.450 packing and unpacking (rows of ops_pack.def); fp32 only.
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 32
#include "common_types.glsl"
layout(std430, binding = 0) readonly buffer Floats { vec4 fs[]; };
layout(std430, binding = 1) readonly buffer Words { uint us[]; };
layout(std430, binding = 2) writeonly buffer Packed { uint ps[]; };
layout(std430, binding = 3) writeonly buffer Unpacked { vec4 qs[]; };
#define ACC_PACK ACC_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  vec4 f = fs[i];
  uint u = us[i];
  uint p = 0;
  vec4 q = vec4(0);
  switch (params.op) {
#include "ops_pack.def"
  }
  ps[i] = p;
  qs[i] = q;
}
