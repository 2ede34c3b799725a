// Graphics tests: graphics_counter.frag with early fragment tests declared, so fragments that
// fail the depth test never run and never count.
#version 450

layout(early_fragment_tests) in;
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;
layout(set = 0, binding = 0) buffer Counter { uint invocations; } counter;

void main() {
  atomicAdd(counter.invocations, 1u);
  color = v_color;
}
