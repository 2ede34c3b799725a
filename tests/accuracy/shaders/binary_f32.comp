#version 450
// The binary accuracy shader for 32-bit floats (the body is binary_body.glsl).
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 32
#include "common_types.glsl"
#include "binary_body.glsl"
