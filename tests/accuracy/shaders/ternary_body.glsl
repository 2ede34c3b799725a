// One invocation applies operation params.op (a row of ops_ternary.def) to one input triple.
layout(std430, binding = 0) readonly buffer InputsX { FLOAT xs[]; };
layout(std430, binding = 1) readonly buffer InputsY { FLOAT ys[]; };
layout(std430, binding = 2) readonly buffer InputsZ { FLOAT zs[]; };
layout(std430, binding = 3) writeonly buffer Results { FLOAT rs[]; };
#define ACC_TERNARY ACC_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FLOAT x = xs[i], y = ys[i], z = zs[i];
  FLOAT r = FLOAT(0);
  switch (params.op) {
#include "ops_ternary.def"
  }
  rs[i] = r;
}
