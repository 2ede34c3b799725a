// One invocation applies operation params.op (a row of ops_geometry.def) to 24 input scalars
// and writes 16 output scalars (unused ones stay zero).
layout(std430, binding = 0) readonly buffer Inputs { FLOAT ins[]; };
layout(std430, binding = 1) writeonly buffer Results { FLOAT outs[]; };
FLOAT m[24];
FLOAT o[16];
VEC2 v2(int k) { return VEC2(m[k], m[k + 1]); }
VEC3 v3(int k) { return VEC3(m[k], m[k + 1], m[k + 2]); }
VEC4 v4(int k) { return VEC4(m[k], m[k + 1], m[k + 2], m[k + 3]); }
MAT2 m2(int k) { return MAT2(v2(k), v2(k + 2)); }
MAT3 m3(int k) { return MAT3(v3(k), v3(k + 3), v3(k + 6)); }
MAT4 m4(int k) { return MAT4(v4(k), v4(k + 4), v4(k + 8), v4(k + 12)); }
void store(FLOAT s) { o[0] = s; }
void store(VEC3 v) { for (int c = 0; c < 3; ++c) o[c] = v[c]; }
void store(VEC4 v) { for (int c = 0; c < 4; ++c) o[c] = v[c]; }
void store(MAT2 a) { for (int c = 0; c < 2; ++c) for (int r = 0; r < 2; ++r) o[c * 2 + r] = a[c][r]; }
void store(MAT3 a) { for (int c = 0; c < 3; ++c) for (int r = 0; r < 3; ++r) o[c * 3 + r] = a[c][r]; }
void store(MAT4 a) { for (int c = 0; c < 4; ++c) for (int r = 0; r < 4; ++r) o[c * 4 + r] = a[c][r]; }
#define ACC_GEOMETRY ACC_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  for (int k = 0; k < 24; ++k) m[k] = ins[i * 24 + k];
  for (int k = 0; k < 16; ++k) o[k] = FLOAT(0);
  switch (params.op) {
#include "ops_geometry.def"
  }
  for (int k = 0; k < 16; ++k) outs[i * 16 + k] = o[k];
}
