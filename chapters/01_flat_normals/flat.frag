#version 330 core
#include "shade.glsl"

in vec3 v_normal;
out vec4 o_color;

void main() {
  // [renormalize]
  // The three vertices of a face hold the same normal, so interpolating between them gives
  // that normal back unchanged: every pixel of the face is shaded alike. It is unit length in
  // the mesh but not after mat3(u_model) when the object is scaled (a scale of 0.7 made N.L
  // 0.7 times too small, 45/255 darker, as the reference check measured): normalise it.
  o_color = shade(normalize(v_normal));
  // [renormalize]
}
