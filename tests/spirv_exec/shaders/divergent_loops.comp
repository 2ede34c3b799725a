#version 450
// Every lane runs a different number of iterations, breaks out of a switch inside a loop,
// continues, and returns early: the warp must reconverge and every lane get its own answer.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Out { int result[]; };
layout(push_constant) uniform P { uint n; } pc;

int Collatz(int x) {
  int steps = 0;
  while (x != 1) {
    if (steps > 1000) return -1;
    x = (x % 2 == 0) ? x / 2 : 3 * x + 1;
    ++steps;
  }
  return steps;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.n) return;
  int acc = 0;
  for (int k = 0; k < int(i % 37); ++k) {
    switch (k % 4) {
      case 0: acc += k; break;
      case 1:
        if (k > 20) break;
        acc -= 1;
        continue;
      case 2: acc ^= k; break;
      default:
        for (int j = 0; j < k; ++j) {
          if (j == 5) break;
          acc += j;
        }
    }
    if (acc > 100000) break;
  }
  result[i] = acc * 1000 + Collatz(int(i) + 1);
}
