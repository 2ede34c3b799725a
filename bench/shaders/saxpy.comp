// SAXPY, y = alpha * x + y over floats: memory bound with one multiply-add per element.
// `precise` forbids fusing the multiply and the add, so every driver and the CPU reference
// round the same way and the check can demand exact equality.
#version 450

layout(local_size_x = 256) in;

layout(push_constant) uniform Params {
  float alpha;
  uint count;
} params;

layout(std430, set = 0, binding = 0) readonly buffer X { float x[]; };
layout(std430, set = 0, binding = 1) buffer Y { float y[]; };

void main() {
  const uint i = gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x) +
                 gl_GlobalInvocationID.x;
  if (i < params.count) {
    precise float product = params.alpha * x[i];
    precise float sum = product + y[i];
    y[i] = sum;
  }
}
