#version 330 core
#include "shade.glsl"

in vec3 v_normal;
out vec4 o_color;

void main() {
  o_color = shade(v_normal)  // the semicolon is missing
}
