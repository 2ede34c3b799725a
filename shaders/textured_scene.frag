// textured_scene's fragment shader: the interpolated color times the bilinearly filtered
// texture.
#version 450

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec3 in_color;
layout(location = 1) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(in_color * texture(tex, in_uv).rgb, 1.0); }
