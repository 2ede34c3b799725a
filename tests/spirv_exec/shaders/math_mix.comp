#version 450
// A mixture of float math, vectors, matrices and conversions; checked against a CPU loop.
layout(local_size_x = 16) in;
layout(std430, binding = 0) buffer Out { vec4 results[]; };
struct Item { vec3 position; float weight; };
layout(std430, binding = 1) readonly buffer In { Item items[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  Item it = items[i];
  mat3 m = mat3(1.0, 2.0, 0.0, 0.0, 1.0, 0.5, 3.0, 0.0, 1.0);
  vec3 p = m * it.position;
  float l = length(p);
  vec3 c = cross(p, vec3(0.0, 0.0, 1.0));
  results[i] = vec4(dot(c, c), l * it.weight, floor(p.x) + fract(p.y), float(int(p.z * 4.0)));
}
