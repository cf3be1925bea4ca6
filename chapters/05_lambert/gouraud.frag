#version 330 core
// Per-vertex lighting: the colour was computed in the vertex shader; only pass it on.
in vec3 v_color;
out vec4 o_color;

void main() { o_color = vec4(v_color, 1.0); }
