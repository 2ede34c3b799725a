#version 450
// d[i] *= kFactor, with the factor and the workgroup width given as specialization constants.
layout(local_size_x_id = 1) in;
layout(constant_id = 0) const int kFactor = 1;
layout(set = 0, binding = 0) buffer Data { int d[]; };
void main() { d[gl_GlobalInvocationID.x] *= kFactor; }
