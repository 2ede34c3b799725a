#version 450
// An ill-conditioned solve: the 6x6 Hilbert matrix plus a per-invocation shift (cond ~ 1e7
// at shift 0), solved by Gaussian elimination with partial pivoting in fp32.
layout(local_size_x = 64) in;
layout(std430, binding = 0) writeonly buffer Results { float rs[]; };
layout(push_constant) uniform Params { uint count; } params;
const int N = 6;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= params.count) return;
  float shift = float(i) * 1e-4;
  float a[N][N + 1];
  for (int r = 0; r < N; ++r) {
    float row_sum = 0.0;
    for (int c = 0; c < N; ++c) {
      a[r][c] = 1.0 / float(r + c + 1) + (r == c ? shift : 0.0);
      row_sum += a[r][c];
    }
    a[r][N] = row_sum;  // the exact solution is all ones (up to the rounding of the sums)
  }
  for (int p = 0; p < N; ++p) {
    int best = p;
    for (int r = p + 1; r < N; ++r) if (abs(a[r][p]) > abs(a[best][p])) best = r;
    for (int c = 0; c <= N; ++c) { float t = a[p][c]; a[p][c] = a[best][c]; a[best][c] = t; }
    for (int r = p + 1; r < N; ++r) {
      float f = a[r][p] / a[p][p];
      for (int c = p; c <= N; ++c) a[r][c] -= f * a[p][c];
    }
  }
  float x[N];
  for (int r = N - 1; r >= 0; --r) {
    float s = a[r][N];
    for (int c = r + 1; c < N; ++c) s -= a[r][c] * x[c];
    x[r] = s / a[r][r];
  }
  for (int r = 0; r < N; ++r) rs[i * uint(N) + uint(r)] = x[r];
}
