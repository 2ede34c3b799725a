#version 450
// A workgroup atomic between two barriers: its memory events are in the workgroup space.
layout(local_size_x = 32) in;
layout(set = 0, binding = 0) buffer Out { uint total_out; };
shared uint total;
void main() {
  if (gl_LocalInvocationID.x == 0u) total = 0u;
  barrier();
  atomicAdd(total, 1u);
  barrier();
  if (gl_LocalInvocationID.x == 0u) total_out = total;
}
