// Chapter 11: what a pixel finally holds: the emitted light plus the reflected light, encoded to
// sRGB. The exercise rewrites this file and srgb.glsl.
#include "textured.glsl"

uniform int u_encode_output;  // 0 only for the gamma mistakes that leave the output linear

// [output]
// The lighting is computed in linear light, where adding and scaling mean what they say: the
// emitted light is added there, to the reflected light. Only the sum is encoded, once, at the end,
// because a display (and a PNG viewer) reads the bytes as sRGB.
vec4 output_color(vec3 normal, vec3 position, vec2 uv) {
  vec3 outgoing = surface_emission(uv) + textured_lighting(normal, position, uv);
  return vec4(u_encode_output != 0 ? srgb_encode(outgoing) : outgoing, 1.0);
}
// [output]
