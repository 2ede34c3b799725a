// A vertex entry point for the stage-runner seam test (tests/spirv_exec/stage_runner_test.cpp):
// Location inputs and outputs, VertexIndex / InstanceIndex inputs and the gl_PerVertex block.
#version 450

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 0) out vec2 out_uv;
layout(location = 1) out float out_id;

void main() {
  gl_Position = vec4(in_position * 2.0, 1.0);
  gl_PointSize = 3.0;
  out_uv = in_uv.yx + vec2(float(gl_VertexIndex), 0.5);
  out_id = float(gl_VertexIndex * 10 + gl_InstanceIndex);
}
