#version 450
// Extreme inputs: each invocation applies 16 operations to (x, y) drawn from a table of
// infinities, NaN, zeros, denormals and huge values; the test checks the IEEE results.
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Inputs { vec2 xy[]; };
layout(std430, binding = 1) writeonly buffer Results { float rs[]; };
layout(push_constant) uniform Params { uint count; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  float x = xy[i].x, y = xy[i].y;
  float r[16];
  r[0] = x + y;
  r[1] = x - y;
  r[2] = x * y;
  r[3] = x / y;
  r[4] = sqrt(x);
  r[5] = log(x);
  r[6] = exp(x);
  r[7] = pow(x, y);
  r[8] = fma(x, y, x);
  r[9] = dot(vec2(x, y), vec2(y, x));
  r[10] = length(vec2(x, y));
  r[11] = sin(x);
  r[12] = atan(x, y);
  r[13] = mix(x, y, 0.5);
  r[14] = x * 0.0;
  r[15] = inversesqrt(x);
  for (int k = 0; k < 16; ++k) rs[i * 16u + uint(k)] = r[k];
}
