// Chapter 11: the surface's properties read from textures instead of one number per object.
// Each map is optional per object (the view's "albedo_map", "specular_map", "emissive_map"; 0 is
// "none"). The colour maps (albedo, emission) are sRGB images: with the right upload
// (GL_SRGB8_ALPHA8) the sampler has already decoded them to linear values here.
#include "srgb.glsl"

uniform sampler2D u_albedo_texture;    // texture unit 0
uniform sampler2D u_specular_texture;  // texture unit 1: linear data, never decoded
uniform sampler2D u_emissive_texture;  // texture unit 2
uniform int u_albedo_map;              // which map each object uses; 0: none
uniform int u_specular_map;
uniform int u_emissive_map;
uniform float u_specular;           // the object's specular strength, times its map
uniform vec3 u_emission;            // the object's emitted colour, times its map
uniform float u_emission_strength;  // emission above 1 (view colours stop at 1)
// 1 when the colour textures were uploaded as plain GL_RGBA8 on purpose (gamma=decode_in_shader):
// the shader then decodes what the sampler returns, AFTER filtering, which is exact only for
// nearest sampling (the book shows the fringe it leaves between texels of different colour).
uniform int u_decode_in_shader;

vec3 color_texel(sampler2D map, vec2 uv) {
  vec3 texel = texture(map, uv).rgb;
  return u_decode_in_shader != 0 ? srgb_decode(texel) : texel;
}

// [albedo]
// The diffuse colour: the object's colour (a tint, glTF's baseColorFactor) times the texel.
vec3 surface_albedo(vec2 uv) {
  if (u_albedo_map == 0) return u_surface_color;
  return u_surface_color * color_texel(u_albedo_texture, uv);
}
// [albedo]

// [specular-map]
// The specular strength: a number, not a colour, so its map holds linear values, used as read.
float surface_specular(vec2 uv) {
  if (u_specular_map == 0) return u_specular;
  return u_specular * texture(u_specular_texture, uv).r;
}
// [specular-map]

// [emission]
// L_e, the light the surface gives off by itself (Kajiya 1986's emitted term): the same from
// every direction, with no light source involved, so nothing lights it and nothing shadows it.
vec3 surface_emission(vec2 uv) {
  vec3 emitted = u_emission * u_emission_strength;
  if (u_emissive_map == 0) return emitted;
  return emitted * color_texel(u_emissive_texture, uv);
}
// [emission]
