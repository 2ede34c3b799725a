// One n-body step's accelerations: every body sums m_j d / (|d|^2 + eps^2)^(3/2) over all bodies
// (all-pairs, no tiling). inversesqrt and the long multiply-add chains are what the precision
// modes change.
#version 450
layout(local_size_x = 64) in;
layout(push_constant) uniform Params { uint n; float softening2; } params;
layout(std430, binding = 0) readonly buffer Bodies { vec4 bodies[]; };  // xyz, w = mass
layout(std430, binding = 1) writeonly buffer Accelerations { vec4 acc[]; };
void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= params.n) return;
  const vec3 p = bodies[i].xyz;
  vec3 a = vec3(0.0);
  for (uint j = 0; j < params.n; ++j) {
    const vec4 q = bodies[j];
    const vec3 d = q.xyz - p;
    const float inv = inversesqrt(dot(d, d) + params.softening2);
    a += (q.w * inv * inv * inv) * d;
  }
  acc[i] = vec4(a, 0.0);
}
