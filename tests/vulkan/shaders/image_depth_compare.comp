// Depth-compare sampling (tests/vulkan/image_depth_compare_test.cpp): one point per invocation,
// through sixteen depth-compare samplers (every compare op, nearest and linear): explicit LOD 0
// and 1, projective at LOD 0, and the compare gather. glslang writes OpImageSampleDrefExplicitLod,
// OpImageSampleProjDrefExplicitLod and OpImageDrefGather; ImplicitLod needs a fragment shader.
#version 450

layout(local_size_x = 64) in;

// Sampler 2k compares with op k and filters nearest, 2k + 1 linear (percentage-closer).
layout(set = 0, binding = 0) uniform sampler2DShadow shadows[16];
layout(set = 0, binding = 1) buffer Points { vec4 at[64]; } points;  // (s, t, dref, 0)
layout(set = 0, binding = 2) buffer Results { vec4 v[16 * 64 * 2]; } results;

void main() {
  const uint i = gl_LocalInvocationIndex;
  const vec4 p = points.at[i];
  for (uint s = 0; s < 16u; ++s) {
    const float level0 = textureLod(shadows[s], vec3(p.xy, p.z), 0.0);
    const float level1 = textureLod(shadows[s], vec3(p.xy, p.z), 1.0);
    const float projected = textureProjLod(shadows[s], vec4(p.xy * 2.0, p.z * 2.0, 2.0), 0.0);
    results.v[(s * 64u + i) * 2u] = vec4(level0, level1, projected, 0.0);
    results.v[(s * 64u + i) * 2u + 1u] = textureGather(shadows[s], p.xy, p.z);
  }
}
