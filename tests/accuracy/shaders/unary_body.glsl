// One invocation applies operation params.op (a row of ops_unary.def) to one input.
layout(std430, binding = 0) readonly buffer Inputs { FLOAT xs[]; };
layout(std430, binding = 1) writeonly buffer Results { FLOAT rs[]; };
layout(std430, binding = 2) writeonly buffer SecondResults { FLOAT r2s[]; };
#define ACC_UNARY ACC_CASE
#define ACC_UNARY_F ACC_NARROW_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FLOAT x = xs[i];
  FLOAT r = FLOAT(0), r2 = FLOAT(0);
  switch (params.op) {
#include "ops_unary.def"
  }
  rs[i] = r;
  r2s[i] = r2;
}
