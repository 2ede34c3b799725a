#version 450
#extension GL_EXT_nonuniform_qualifier : require
// Bindless buffers (issue 10, item 10): a runtime-sized array of storage buffers, indexed with a
// different element in every lane (nonuniformEXT). Invocation i reads the element named by
// which[i] (its tag and the length of its runtime array) and adds 1 to one of its words. An
// index past the bound count, or of an element never written, reads as a null descriptor on
// vksim: zeros, and the add is dropped.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer Which { uint which[]; };
layout(set = 0, binding = 1) writeonly buffer Seen { uvec2 seen[]; };
layout(set = 0, binding = 2) buffer Element { uint tag; uint words[]; } elements[];
layout(push_constant) uniform Push { uint count; } pc;
void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  const uint k = which[i];
  seen[i] = uvec2(elements[nonuniformEXT(k)].tag, uint(elements[nonuniformEXT(k)].words.length()));
  atomicAdd(elements[nonuniformEXT(k)].words[i % 4u], 1u);
}
