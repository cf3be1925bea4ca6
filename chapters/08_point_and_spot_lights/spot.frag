#version 330 core
// Chapter 08: every light type at once, summed: ambient + sum of (diffuse + specular) *
// attenuation * spot cone. Only the included file differs from chapter 07's shader.
#include "07_attenuation/lights_with_range.glsl"
#include "spot.glsl"

in vec3 v_normal;
in vec3 v_world_position;
out vec4 o_color;

void main() { o_color = vec4(total_lighting(normalize(v_normal), v_world_position), 1.0); }
