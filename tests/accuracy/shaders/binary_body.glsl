// One invocation applies operation params.op (a row of ops_binary.def) to one input pair.
layout(std430, binding = 0) readonly buffer InputsX { FLOAT xs[]; };
layout(std430, binding = 1) readonly buffer InputsY { FLOAT ys[]; };
layout(std430, binding = 2) writeonly buffer Results { FLOAT rs[]; };
#define ACC_BINARY ACC_CASE
#define ACC_BINARY_F ACC_NARROW_CASE
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  FLOAT x = xs[i], y = ys[i];
  FLOAT r = FLOAT(0);
  switch (params.op) {
#include "ops_binary.def"
  }
  rs[i] = r;
}
