#version 330 core
// Chapter 03: the normal goes into world space through its own matrix, computed on the CPU once
// per object (see normal_matrix.cpp), not through the model matrix.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;  // transpose(inverse(mat3(u_model)))

out vec3 v_normal;          // world space, not yet unit length
out vec3 v_world_position;  // for the lighting chapters that follow

void main() {
  // [normal-to-world]
  // Under a non-uniform scale, mat3(u_model) would tilt normals towards the stretched axis;
  // the inverse-transpose tilts them the other way, keeping them perpendicular to the surface.
  v_normal = u_normal_matrix * a_normal;
  // [normal-to-world]
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world_position = world.xyz;
  gl_Position = u_view_projection * world;
}
