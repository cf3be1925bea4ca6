// Chapter 12: roughness and metallic per pixel, from chapter 11's textures. The albedo comes from
// chapter 11's albedo map (decoded from sRGB by the sampler); the two material numbers from its
// specular map, linear data, read the way glTF 2.0 reads a metallic-roughness texture: the
// object's own roughness and metallic are factors that the texel scales. A view's (or an .mtl's)
// roughness and metallic maps scale them the same way, each from its own file's red channel.
#include "11_textures_and_gamma/surface_maps.glsl"

uniform int u_material_map;  // the object's "material_map": 0 none, 1 the tiles' specular map
uniform int u_roughness_map;  // 0 none, else an image file on u_roughness_texture
uniform int u_metallic_map;   // 0 none, else an image file on u_metallic_texture
uniform sampler2D u_roughness_texture;  // linear data, never decoded
uniform sampler2D u_metallic_texture;

struct Material {
  vec3 albedo;
  float roughness;
  float metallic;
};

// [material-maps]
// The tiles' specular strength s is high on the glazed teal tiles (0.90), middling on the
// terracotta (0.50) and near zero in the grout (0.03). Read as a material: roughness scales with
// 1 - s (glaze smooth, grout matte) and metallic with s^2 (the glaze 0.81, the terracotta 0.25).
// Both stay smooth functions of the filtered texel: a threshold on s would switch between metal
// and dielectric inside one pixel at every tile edge, where another rasterizer's filtering
// (softpipe's, measured: 0.5% of the pixels off instead of 0.14%) decides differently.
Material surface_material(vec2 uv) {
  Material m = Material(surface_albedo(uv), u_roughness, u_metallic);
  if (u_material_map != 0) {
    float s = texture(u_specular_texture, uv).r;
    m.roughness *= 1.0 - s;
    m.metallic *= s * s;
  }
  if (u_roughness_map != 0) m.roughness *= texture(u_roughness_texture, uv).r;
  if (u_metallic_map != 0) m.metallic *= texture(u_metallic_texture, uv).r;
  return m;
}
// [material-maps]
