#version 450
// The soak test's small dispatch: adds a specialization constant (one per pipeline) to a slot.
layout(local_size_x = 4) in;
layout(constant_id = 0) const uint kAdd = 1;
layout(std430, set = 0, binding = 0) buffer Data { uint d[]; };
layout(push_constant) uniform P { uint slot; } pc;
void main() {
  atomicAdd(d[pc.slot * 4u + gl_LocalInvocationID.x], kAdd);
}
