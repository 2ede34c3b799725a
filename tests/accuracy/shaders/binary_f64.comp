#version 450
// The binary accuracy shader for 64-bit floats (the body is binary_body.glsl).
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 64
#include "common_types.glsl"
#include "binary_body.glsl"
