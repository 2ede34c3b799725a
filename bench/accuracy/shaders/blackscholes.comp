// Black-Scholes call and put prices (the CUDA sample's formulation, with the Abramowitz-Stegun
// polynomial for the normal CDF): exp, log and sqrt per option.
#version 450
layout(local_size_x = 64) in;
layout(push_constant) uniform Params { uint n; float r; float v; } params;
layout(std430, binding = 0) readonly buffer Options { vec4 options[]; };  // S, X, T, unused
layout(std430, binding = 1) writeonly buffer Prices { vec2 prices[]; };   // call, put
float Cnd(float d) {
  const float k = 1.0 / (1.0 + 0.2316419 * abs(d));
  const float c = 0.39894228040143267794 * exp(-0.5 * d * d) *
                  (k * (0.31938153 + k * (-0.356563782 + k * (1.781477937 + k * (-1.821255978 + k * 1.330274429)))));
  return d > 0.0 ? 1.0 - c : c;
}
void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= params.n) return;
  const float s = options[i].x, x = options[i].y, t = options[i].z;
  const float sqrt_t = sqrt(t);
  const float d1 = (log(s / x) + (params.r + 0.5 * params.v * params.v) * t) / (params.v * sqrt_t);
  const float d2 = d1 - params.v * sqrt_t;
  const float cnd1 = Cnd(d1), cnd2 = Cnd(d2);
  const float exp_rt = exp(-params.r * t);
  prices[i] = vec2(s * cnd1 - x * exp_rt * cnd2, x * exp_rt * (1.0 - cnd2) - s * (1.0 - cnd1));
}
