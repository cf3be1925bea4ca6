#version 330 core
// Chapter 11: chapter 03's world-space normal and position, plus the texture coordinates each
// mesh carries (common/scene/primitives.cpp: u along the surface, v up it), scaled per object so
// a texture can repeat across a large surface (GL_REPEAT wraps them into [0, 1)).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;  // chapter 03's inverse-transpose
uniform float u_uv_scale;      // the object's "uv_scale": how many times the texture repeats

out vec3 v_normal;
out vec3 v_world_position;
out vec2 v_uv;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world_position = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_uv = a_uv * u_uv_scale;
  gl_Position = u_view_projection * world;
}
