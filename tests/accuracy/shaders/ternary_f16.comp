#version 450
// The ternary accuracy shader for 16-bit floats (the body is ternary_body.glsl).
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 16
#include "common_types.glsl"
#include "ternary_body.glsl"
