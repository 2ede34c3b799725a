#version 450
// The unary accuracy shader for 64-bit floats (the body is unary_body.glsl).
#extension GL_GOOGLE_include_directive : require
#define ACC_WIDTH 64
#include "common_types.glsl"
#include "unary_body.glsl"
