#version 330 core
#include "shade.glsl"

in vec3 v_normal;
out vec4 o_color;

void main() {
  // The three vertices of a face hold the same unit normal, so interpolating between them
  // gives that normal back unchanged: every pixel of the face is shaded alike.
  o_color = shade(v_normal);
}
