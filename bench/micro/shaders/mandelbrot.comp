#version 450
layout(local_size_x = 16, local_size_y = 16) in;
layout(std430, binding = 0) buffer Out { uint iterations[]; };
const uint kSize = 1024;
const uint kMaxIterations = 256;
void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= kSize || p.y >= kSize) return;
  vec2 c = vec2(-2.0, -1.5) + vec2(p) * (3.0 / float(kSize));
  vec2 z = vec2(0.0);
  uint n = 0;
  while (n < kMaxIterations && dot(z, z) <= 4.0) {
    z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
    ++n;
  }
  iterations[p.y * kSize + p.x] = n;
}
