// Chapter 12's model in the reference (reference/reference_model.hpp): chapter 08's lights, each
// adding f(l, v) E (N . L), E = pi x colour x intensity the irradiance it gives a surface facing
// it (the course's light unit folds Lambert's pi into the light), with f Cook and Torrance
// 1982's microfacet BRDF (reference/microfacet.hpp) or, for brdf=blinn_phong, Blinn 1977's lobe
// normalised, at the GGX highlight's size (exponent 2 / alpha^2 - 2, Walter et al. 2007's
// Phong-Beckmann mapping, whose peak 1 / (pi alpha^2) GGX shares); then
// the exposure, Reinhard et al. 2002's tone map (none for tone_map=clamp) and the sRGB encode.
// The maps are sampled as material_maps.glsl reads them, on the shapes' texture coordinates
// (reference/texture_sampling.hpp, as chapter 11's model does): the albedo map's sRGB colour,
// the material map's s (roughness x (1 - s), metallic x s^2), and the roughness and metallic
// maps' red channels as factors, all data maps linear unless a view says its file is sRGB.
#include <glm/geometric.hpp>

#include <memory>
#include <numbers>
#include <optional>

#include "08_point_and_spot_lights/reference_model.hpp"
#include "material_maps.hpp"
#include "reference/microfacet.hpp"
#include "reference/texture_sampling.hpp"

namespace {

using shadelab::reference::Decode;
using shadelab::reference::Vec3;

// A map's texel at uv, decoded as the lesson uploads it: a view's file as its encoding says (sRGB
// by the sampler, before filtering), a built-in colour map as sRGB and a built-in data map never.
Vec3 sample_map(shadelab::reference::TextureCache& textures,
                const shadelab::reference::MapSource& map, glm::dvec2 uv, bool color) {
  if (map.file == nullptr) {
    return shadelab::reference::sample_texture(textures.get(*map.builtin), uv, true,
                                               color ? Decode::before_filter : Decode::none);
  }
  return shadelab::reference::sample_texture(textures.get(*map.file), uv, true,
                                             map.file->srgb ? Decode::before_filter : Decode::none);
}

// The albedo, roughness and metallic at a point; `exact` false where the object wears a map on a
// shape the reference has no texture coordinates for (the torus, OBJ meshes): lit unmapped.
struct SurfaceMaterial {
  shadelab::reference::Material material;
  bool exact = true;
};

SurfaceMaterial surface_material(const shadelab::reference::SurfacePoint& point,
                                 shadelab::reference::TextureCache& textures) {
  using shadelab::reference::map_source;
  using shadelab::reference::parameter;
  const shadelab::Options& parameters = *point.parameters;
  SurfaceMaterial surface{{point.color, parameter(parameters, "roughness", 0.5),
                           parameter(parameters, "metallic", 0.0)}};
  // A chapter that declares no maps (a test's schema) has none to read.
  if (!parameters.has("albedo_map")) return surface;
  const shadelab::reference::MapSource albedo =
      map_source(parameters, "albedo_map", lesson::kMaterialAlbedoFiles);
  const shadelab::reference::MapSource s =
      map_source(parameters, "material_map", lesson::kMaterialFiles);
  const shadelab::reference::MapSource roughness =
      map_source(parameters, "roughness_map", lesson::kFileOnlyFiles);
  const shadelab::reference::MapSource metallic =
      map_source(parameters, "metallic_map", lesson::kFileOnlyFiles);
  if (albedo.empty() && s.empty() && roughness.empty() && metallic.empty()) return surface;
  const std::optional<glm::dvec2> uv =
      shadelab::reference::surface_uv(point.shape, point.local_position);
  if (!uv) {
    surface.exact = false;
    return surface;
  }
  const glm::dvec2 at = *uv * static_cast<double>(parameters.number("uv_scale"));
  shadelab::reference::Material& m = surface.material;
  if (!albedo.empty()) m.albedo *= sample_map(textures, albedo, at, true);
  if (!s.empty()) {
    const double texel = sample_map(textures, s, at, false).x;
    m.roughness *= 1.0 - texel;
    m.metallic *= texel * texel;
  }
  if (!roughness.empty()) m.roughness *= sample_map(textures, roughness, at, false).x;
  if (!metallic.empty()) m.metallic *= sample_map(textures, metallic, at, false).x;
  return surface;
}

shadelab::reference::Shading cook_torrance(const shadelab::Options& options) {
  using shadelab::reference::chose;
  const bool blinn_phong_brdf = chose(options, "brdf", "blinn_phong");
  const bool tone_map = !chose(options, "tone_map", "clamp");
  const double exposure = options.has("exposure")
                              ? static_cast<double>(options.number("exposure"))
                              : 1.0;
  shadelab::reference::Shading shading;
  shading.shade = [=, arrival = lesson::reference::spot_arrival(options),
                   textures = std::make_shared<shadelab::reference::TextureCache>()](
                      const shadelab::reference::SurfacePoint& point,
                      const shadelab::reference::Lighting& lighting) {
    const Vec3& n = point.normal;
    const SurfaceMaterial surface = surface_material(point, *textures);
    const shadelab::reference::Material& material = surface.material;
    const Vec3 v = shadelab::reference::direction_of(lighting.camera - point.position);
    Vec3 total = lighting.ambient * material.albedo;
    for (const shadelab::LightSpec& l : lighting.lights) {
      Vec3 to_light(0.0);
      const double factor = arrival(l, point.position, to_light).value_or(0.0);
      const Vec3 irradiance = shadelab::reference::normal_irradiance(l);
      const double n_dot_l = shadelab::reference::saturate(glm::dot(n, to_light));
      Vec3 light(0.0);
      if (blinn_phong_brdf) {
        const double alpha = shadelab::reference::ggx_alpha(material.roughness);
        const double exponent = 2.0 / (alpha * alpha) - 2.0;
        light = ((1.0 - material.metallic) * material.albedo / std::numbers::pi +
                 shadelab::reference::base_reflectance(material) *
                     shadelab::reference::blinn_phong_normalisation(exponent) *
                     shadelab::reference::blinn_phong_specular(n, to_light, v, exponent)) *
                n_dot_l;
      } else {
        const shadelab::reference::BrdfValue f =
            shadelab::reference::cook_torrance_brdf(material, n, to_light, v);
        light = (f.diffuse + f.specular) * n_dot_l;
      }
      total += light * irradiance * factor;
    }
    const Vec3 exposed = total * exposure;
    return shadelab::reference::Shaded{
        shadelab::reference::srgb_encode(tone_map ? shadelab::reference::reinhard(exposed)
                                                  : exposed),
        surface.exact};
  };
  return shading;
}

}  // namespace

SHADELAB_REFERENCE_MODEL("cook_torrance", cook_torrance)
