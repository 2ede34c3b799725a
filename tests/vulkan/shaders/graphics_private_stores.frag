// Graphics tests: stores only to function-local memory (no side effect): the color goes
// through a local array indexed at run time.
#version 450

layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 color;

void main() {
  vec4 slots[4];
  for (int i = 0; i < 4; ++i) slots[i] = v_color * float(i);
  color = slots[int(v_color.a * 0.5 + 1.0)];
}
