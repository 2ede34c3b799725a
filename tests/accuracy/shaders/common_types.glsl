// Type names for the accuracy shaders: the including .comp file defines ACC_WIDTH (16, 32 or
// 64) and this header maps it to GLSL types, so each shader body is written once.
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_16bit_storage : require
#if ACC_WIDTH == 16
#define FLOAT float16_t
#define VEC2 f16vec2
#define VEC3 f16vec3
#define VEC4 f16vec4
#define MAT2 f16mat2
#define MAT3 f16mat3
#define MAT4 f16mat4
#elif ACC_WIDTH == 32
#define FLOAT float
#define VEC2 vec2
#define VEC3 vec3
#define VEC4 vec4
#define MAT2 mat2
#define MAT3 mat3
#define MAT4 mat4
#else
#define FLOAT double
#define VEC2 dvec2
#define VEC3 dvec3
#define VEC4 dvec4
#define MAT2 dmat2
#define MAT3 dmat3
#define MAT4 dmat4
#endif
// Rows marked _F exist only for 16- and 32-bit floats (GLSL.std.450's transcendentals).
#define ACC_CASE(index, name, statement) case index: { statement; } break;
#define ACC_SKIP(index, name, statement)
#if ACC_WIDTH == 64
#define ACC_NARROW_CASE ACC_SKIP
#else
#define ACC_NARROW_CASE ACC_CASE
#endif
layout(local_size_x = 64) in;
layout(push_constant) uniform Params { uint op; uint count; } params;
