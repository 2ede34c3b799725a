// One Jacobi sweep of the 2-D Poisson problem -lap(u) = f on an n x n grid with zero boundary:
// u'[i] = (u[n] + u[s] + u[e] + u[w] + h^2 f[i]) / 4. The host records the sweeps ping-ponging
// between two buffers.
#version 450
layout(local_size_x = 64) in;
layout(push_constant) uniform Params { uint n; } params;
layout(std430, binding = 0) readonly buffer Source { float h2f[]; };
layout(std430, binding = 1) readonly buffer From { float u[]; };
layout(std430, binding = 2) writeonly buffer To { float v[]; };
void main() {
  const uint i = gl_GlobalInvocationID.x, n = params.n;
  if (i >= n * n) return;
  const uint x = i % n, y = i / n;
  if (x == 0 || y == 0 || x == n - 1 || y == n - 1) {
    v[i] = 0.0;
    return;
  }
  v[i] = 0.25 * (u[i - 1] + u[i + 1] + u[i - n] + u[i + n] + h2f[i]);
}
