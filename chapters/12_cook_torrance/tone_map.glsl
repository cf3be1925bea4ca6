// Chapter 12: from the HDR radiance the lights add up to the display's 0..1. Cook-Torrance's
// highlights exceed 1 by orders of magnitude (D's peak is 1 / (pi alpha^2)); clamping them
// bleaches a coloured highlight to white and flattens everything bright to one value.
#include "11_textures_and_gamma/srgb.glsl"

#define TONE_MAP_REINHARD 0
#define TONE_MAP_CLAMP 1

uniform int u_tone_map;     // TONE_MAP_REINHARD or TONE_MAP_CLAMP
uniform float u_exposure;   // scales the radiance before the tone map

// [reinhard]
// Reinhard et al. 2002's global operator on luminance, Y / (1 + Y): about Y for dark values,
// approaching 1 (never reaching it) for bright ones. The colour is scaled by the same factor, so
// its hue and saturation stay (applied per channel instead, x / (1 + x) pulls every bright colour
// towards white). Y is the Rec. 709 luminance of linear RGB (ITU-R BT.709).
vec3 reinhard(vec3 x) {
  float luminance = dot(x, vec3(0.2126, 0.7152, 0.0722));
  return x / (1.0 + luminance);
}
// [reinhard]

// [display-encode]
vec3 display_encode(vec3 radiance) {
  vec3 exposed = radiance * u_exposure;
  vec3 mapped = u_tone_map == TONE_MAP_REINHARD ? reinhard(exposed) : clamp(exposed, 0.0, 1.0);
  return srgb_encode(mapped);  // chapter 11: linear values to the display's sRGB
}
// [display-encode]
