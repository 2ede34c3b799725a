// Copies a 70000-float array between two buffers as one value: a load of the whole array puts
// 70000 scalars in one register value, past vksim's register limit, which must be refused by
// name (element-by-element access to such arrays is fine).
#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) readonly buffer Source { float data[70000]; } source;
layout(std430, binding = 1) writeonly buffer Destination { float data[70000]; } destination;
void main() { destination.data = source.data; }
