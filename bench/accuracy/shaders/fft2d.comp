// One pass of a 256 x 256 complex 2-D FFT: each workgroup transforms one line (a row with
// stride 1, or a column with stride 256) in shared memory, radix-2 decimation in time, one
// butterfly per invocation per stage. Twiddles come from cos/sin of the angle, so fast mode's
// single-precision sin/cos shows in the result.
#version 450
layout(local_size_x = 128) in;
layout(push_constant) uniform Params { uint pitch; uint stride; } params;
layout(std430, binding = 0) buffer Data { vec2 data[]; };
const uint N = 256u, LOG_N = 8u;
shared vec2 line[N];
void main() {
  const uint t = gl_LocalInvocationID.x;
  const uint base = gl_WorkGroupID.x * params.pitch;
  for (uint k = t; k < N; k += 128u) line[bitfieldReverse(k) >> (32u - LOG_N)] = data[base + k * params.stride];
  barrier();
  for (uint half_size = 1u; half_size < N; half_size <<= 1u) {
    const uint j = t % half_size;
    const uint i0 = (t / half_size) * 2u * half_size + j, i1 = i0 + half_size;
    const float angle = -3.14159265358979323846 * float(j) / float(half_size);
    const vec2 w = vec2(cos(angle), sin(angle));
    const vec2 a = line[i0], b = line[i1];
    const vec2 wb = vec2(w.x * b.x - w.y * b.y, w.x * b.y + w.y * b.x);
    line[i0] = a + wb;
    line[i1] = a - wb;
    barrier();
  }
  for (uint k = t; k < N; k += 128u) data[base + k * params.stride] = line[k];
}
