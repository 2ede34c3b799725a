// Cube and cube-array sampling (tests/vulkan/image_cube_test.cpp checks every result against a
// CPU reference of the spec's face selection and seamless edge rules): per invocation one
// direction and LOD, sampled nearest, linear (with linear mipmapping) and from a cube array;
// invocation 0 also asks for sizes, a storage read of one face, gathers and gradient sampling.
#version 450

layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform samplerCube cube_nearest;            // nearest, nearest mips
layout(set = 0, binding = 1) uniform samplerCube cube_linear;             // linear, linear mips
layout(set = 0, binding = 2) uniform samplerCubeArray cube_array_linear;  // two cubes
layout(set = 0, binding = 3, rgba8) uniform readonly imageCube cube_storage;
layout(set = 0, binding = 4) readonly buffer Samples { vec4 at[64]; vec4 grad[8]; } samples;
layout(set = 0, binding = 5) writeonly buffer Results {
  vec4 nearest[64];
  vec4 linear[64];
  vec4 layered[64];
  vec4 gathered[4];
  vec4 graded[4];
  vec4 misc[4];
} results;

void main() {
  const uint i = gl_LocalInvocationIndex;
  const vec4 s = samples.at[i];
  results.nearest[i] = textureLod(cube_nearest, s.xyz, s.w);
  results.linear[i] = textureLod(cube_linear, s.xyz, s.w);
  results.layered[i] = textureLod(cube_array_linear, vec4(s.xyz, float(i % 2u)), s.w);
  if (i < 4) {
    const vec3 g = samples.at[i * 3].xyz;
    results.gathered[i] = i == 0 ? textureGather(cube_linear, g, 0) : i == 1 ? textureGather(cube_linear, g, 1)
                        : i == 2 ? textureGather(cube_linear, g, 2) : textureGather(cube_linear, g, 3);
    results.graded[i] = textureGrad(cube_linear, samples.grad[2 * i].xyz, samples.grad[2 * i + 1].xyz,
                                    samples.grad[2 * i + 1].xyz * samples.grad[2 * i].w);
  }
  if (i == 0) {
    results.misc[0] = vec4(textureSize(cube_linear, 0), textureSize(cube_linear, 2));
    results.misc[1] = vec4(textureSize(cube_array_linear, 1), float(textureQueryLevels(cube_linear)));
    results.misc[2] = imageLoad(cube_storage, ivec3(5, 2, 3));
    results.misc[3] = vec4(imageSize(cube_storage), 0.0, 0.0);
  }
}
