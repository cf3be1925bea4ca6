#version 330 core
// Chapter 11: textured surfaces, emission and the sRGB output (textured.glsl, output.glsl).
#include "07_attenuation/lights_with_range.glsl"
#include "output.glsl"

in vec3 v_normal;
in vec3 v_world_position;
in vec2 v_uv;
out vec4 o_color;

void main() { o_color = output_color(normalize(v_normal), v_world_position, v_uv); }
