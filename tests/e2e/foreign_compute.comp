// The shader of tests/e2e/foreign_compute.cpp: a 2-D kernel over a width x height grid of
// floats, with a uniform block, two read-only storage buffers, two outputs and push constants.
// The grid is not a multiple of the 8x4 workgroup, so edge workgroups return early on some
// lanes. It is compiled for SPIR-V 1.0 (Vulkan 1.0), as an older application would ship it.
#version 450

layout(local_size_x = 8, local_size_y = 4) in;

layout(std140, set = 0, binding = 0) uniform Grid {
  uint width;
  uint height;
  float bias;
  vec4 row_weights;
} grid;
layout(std430, set = 0, binding = 1) readonly buffer Values { float values[]; };
layout(std430, set = 0, binding = 2) readonly buffer ColumnScale { float column_scale[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Result { float result[]; };
layout(std430, set = 0, binding = 4) writeonly buffer Tags { uint tags[]; };

layout(push_constant) uniform Push {
  float gain;
  uint row_offset;
} push;

void main() {
  const uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= grid.width || p.y >= grid.height) {
    return;
  }
  const uint i = p.y * grid.width + p.x;
  const float weight = grid.row_weights[(p.y + push.row_offset) % 4u];
  result[i] = push.gain * values[i] * column_scale[p.x] + weight + grid.bias;
  // Where the invocation sat in the dispatch, so the host can check the 2-D mapping exactly.
  tags[i] = (gl_WorkGroupID.y << 20) | (gl_WorkGroupID.x << 8) | gl_LocalInvocationIndex;
}
