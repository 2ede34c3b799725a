// Graphics tests (graphics_state_test.cpp, fragment_traits_test.cpp): the interpolated color,
// and one atomic increment per invocation of a storage-buffer counter (a side effect, so the
// draw may neither infer early fragment tests nor skip occluded quads).
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;
layout(set = 0, binding = 0) buffer Counter { uint invocations; } counter;

void main() {
  atomicAdd(counter.invocations, 1u);
  color = v_color;
}
