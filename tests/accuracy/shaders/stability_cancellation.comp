#version 450
// Catastrophic cancellation: for x = 1 + 2^-k the naive forms lose the low bits that the
// rewritten forms keep. Outputs per invocation: (x*x - 1), (x - 1) * (x + 1), 1 - cos(t),
// 2 sin^2(t / 2), for t = 2^-k.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Results { float rs[]; };
layout(push_constant) uniform Params { uint count; } params;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  float k = float(i % 24u + 1u);
  float x = 1.0 + exp2(-k);
  float t = exp2(-k * 0.5);
  float s = sin(t * 0.5);
  rs[i * 4u + 0u] = x * x - 1.0;
  rs[i * 4u + 1u] = (x - 1.0) * (x + 1.0);
  rs[i * 4u + 2u] = 1.0 - cos(t);
  rs[i * 4u + 3u] = 2.0 * s * s;
}
