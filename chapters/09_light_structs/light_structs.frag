#version 330 core
// Chapter 09: the same lighting as chapter 08 (ambient + the sum over every light of (diffuse +
// specular) * attenuation * spot cone), but the lights come from a uniform buffer of Light
// structs. Only the declaration of the lights is new; every formula is an earlier chapter's.
#include "light_block.glsl"
#include "08_point_and_spot_lights/spot.glsl"

in vec3 v_normal;
in vec3 v_world_position;
out vec4 o_color;

void main() { o_color = vec4(total_lighting(normalize(v_normal), v_world_position), 1.0); }
