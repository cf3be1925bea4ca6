#version 330 core
#include "01_flat_normals/shade.glsl"

in vec3 v_normal;
out vec4 o_color;

void main() {
  // TODO(exercise 02): the rasterizer blends the three vertex normals component by component,
  // and a blend of two different unit vectors is shorter than 1. Make it unit length again.
  vec3 normal = v_normal;
  o_color = shade(normal);
}
