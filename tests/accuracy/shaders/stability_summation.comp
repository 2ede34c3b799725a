#version 450
// A long reduction: sum of 1 / (k^2 + i) for k = 1..n, naive and Kahan-compensated, in fp32.
// Kahan's correction term only works if every add and subtract is rounded as written.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Results { float rs[]; };
layout(push_constant) uniform Params { uint count; uint terms; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  float naive = 0.0, sum = 0.0, compensation = 0.0;
  for (uint k = 1u; k <= params.terms; ++k) {
    float term = 1.0 / (float(k) * float(k) + float(i));
    naive += term;
    float y = term - compensation;
    float t = sum + y;
    compensation = (t - sum) - y;
    sum = t;
  }
  rs[i * 2u + 0u] = naive;
  rs[i * 2u + 1u] = sum;
}
