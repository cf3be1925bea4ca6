#version 330 core
// Chapter 12: physically based shading. The lights of chapter 08 (uniforms of chapter 04), the
// Cook-Torrance BRDF (cook_torrance.glsl) on a material that may come from chapter 11's textures
// (material_maps.glsl), then a tone map and chapter 11's sRGB encode.
#include "07_attenuation/lights_with_range.glsl"
#include "cook_torrance.glsl"
#include "material_maps.glsl"
#include "tone_map.glsl"

in vec3 v_normal;
in vec3 v_world_position;
in vec2 v_uv;
out vec4 o_color;

// [main]
void main() {
  Material m = surface_material(v_uv);
  vec3 radiance =
      reflected_radiance(normalize(v_normal), v_world_position, m.albedo, m.roughness, m.metallic);
  o_color = vec4(display_encode(radiance), 1.0);
}
// [main]
