#version 450
// An iterated chaotic map: x <- r x (1 - x), r slightly different per invocation. After a few
// dozen steps every rounding difference is amplified to O(1), so any non-determinism shows.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Results { float rs[]; };
layout(push_constant) uniform Params { uint count; uint steps; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  float r = 3.9 + float(i) * 1e-6;
  float x = 0.5;
  for (uint n = 0u; n < params.steps; ++n) x = r * x * (1.0 - x);
  rs[i] = x;
}
