#version 450
// The stress test's dispatch: out[i] = i * seed + tag, one small grid per submission, so that
// every submission's result is distinct and can be checked on its own.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) writeonly buffer Out { uint v[]; };
layout(push_constant) uniform Push {
  uint seed;
  uint tag;
  uint count;
} pc;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) v[i] = i * pc.seed + pc.tag;
}
