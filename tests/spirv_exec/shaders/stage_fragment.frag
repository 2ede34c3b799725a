// A fragment entry point for the stage-runner seam test (tests/spirv_exec/stage_runner_test.cpp):
// fine and coarse derivatives inside 2x2 quads, helper lanes whose stores are dropped,
// demote-to-helper (with the helper query) and discard (OpKill: compiled for Vulkan 1.1).
#version 450
#extension GL_EXT_demote_to_helper_invocation : require

layout(location = 0) in float in_value;
layout(location = 1) flat in uint in_action;  // 0: keep, 1: discard, 2: demote
layout(location = 0) out vec4 out_derivatives;  // dFdxFine, dFdyFine, dFdxCoarse, dFdyCoarse
layout(location = 1) out vec2 out_extra;        // fwidth, helper (1) or not (0)

layout(set = 0, binding = 0, std430) buffer Stores { uint word[]; } stores;

void main() {
  float v = in_value;
  out_derivatives = vec4(dFdxFine(v), dFdyFine(v), dFdxCoarse(v), dFdyCoarse(v));
  float width = fwidth(v);
  uint pixel = uint(gl_FragCoord.y) * 4u + uint(gl_FragCoord.x);
  stores.word[pixel] = 1u;  // helper lanes' stores are dropped
  if (in_action == 1u) discard;
  if (in_action == 2u) demote;
  stores.word[16u + pixel] = 2u;  // dropped for demoted lanes too; killed ones never get here
  out_extra = vec2(width, helperInvocationEXT() ? 1.0 : 0.0);
}
