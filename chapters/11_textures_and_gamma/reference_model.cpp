// Chapter 11's model in the reference (reference/reference_model.hpp): chapter 08's lights and
// sum on textured surfaces. The albedo, the white highlight's strength and the emitted light
// come from the object's maps (surface_maps.hpp) at the shape's texture coordinates, scaled by
// its parameters; Blinn-Phong at the object's own exponent; the emitted light joins the reflected
// light in linear values and the sum is encoded to sRGB. The gamma option's mistakes decode the
// colour maps never or after filtering, or leave the output unencoded.
#include "08_point_and_spot_lights/reference_model.hpp"
#include "11_textures_and_gamma/surface_maps.hpp"
#include "reference/texture_sampling.hpp"

#include <memory>
#include <string>

namespace {

using shadelab::reference::Decode;
using shadelab::reference::map_source;
using shadelab::reference::MapSource;
using shadelab::reference::Vec3;

struct TexturedSurface {
  lesson::reference::Reflectance reflectance;
  Vec3 emission{0.0};
};

TexturedSurface textured_surface(const shadelab::reference::SurfacePoint& point,
                                 glm::dvec2 uv, bool bilinear, Decode colors,
                                 shadelab::reference::TextureCache& textures) {
  const shadelab::Options& parameters = *point.parameters;
  // `decode` is how the chapter reads a built-in map of this role (a colour map through the
  // gamma option, a data map never). A view's file is decoded as the view says it is stored,
  // as the lesson uploads it: an sRGB data file by the sampler; a linear colour file never,
  // except by the shader's decode_in_shader mistake, which takes whatever the sampler returns.
  const auto sample = [&](const MapSource& map, Decode decode, bool color) {
    if (map.file == nullptr) {
      return shadelab::reference::sample_texture(textures.get(*map.builtin), uv, bilinear, decode);
    }
    Decode stored = map.file->srgb ? Decode::before_filter : Decode::none;
    if (color) {
      stored = map.file->srgb ? decode : (decode == Decode::after_filter ? decode : Decode::none);
    }
    return shadelab::reference::sample_texture(textures.get(*map.file), uv, bilinear, stored);
  };
  uv *= static_cast<double>(parameters.number("uv_scale"));
  TexturedSurface surface;
  lesson::reference::Reflectance& r = surface.reflectance;
  r.diffuse = point.color;
  if (const MapSource map = map_source(parameters, "albedo_map", lesson::kAlbedoFiles);
      !map.empty()) {
    r.diffuse *= sample(map, colors, true);
  }
  double specular = static_cast<double>(parameters.number("specular"));
  if (const MapSource map = map_source(parameters, "specular_map", lesson::kSpecularFiles);
      !map.empty()) {
    // A data texture: never decoded, whatever the gamma option does to colours.
    specular *= sample(map, Decode::none, false).x;
  }
  r.specular = Vec3(specular);
  surface.emission = Vec3(parameters.color("emission")) *
                     static_cast<double>(parameters.number("emission_strength"));
  if (const MapSource map = map_source(parameters, "emissive_map", lesson::kEmissiveFiles);
      !map.empty()) {
    surface.emission *= sample(map, colors, true);
  }
  r.exponent = static_cast<double>(parameters.number("shininess"));
  return surface;
}

shadelab::reference::Shading textured(const shadelab::Options& options) {
  const std::string& gamma = options.choice("gamma");
  const bool bilinear = !options.is("filter", "nearest");
  Decode colors = Decode::before_filter;
  if (gamma == "texture_as_linear" || gamma == "both_wrong") colors = Decode::none;
  if (gamma == "decode_in_shader") colors = Decode::after_filter;
  const bool encode = gamma != "output_not_encoded" && gamma != "both_wrong";
  shadelab::reference::Shading shading;
  shading.shade = [=, arrival = lesson::reference::spot_arrival(options),
                   textures = std::make_shared<shadelab::reference::TextureCache>()](
                      const shadelab::reference::SurfacePoint& point,
                      const shadelab::reference::Lighting& lighting) {
    // The object's own exponent, not chapter 06's 4x.
    const lesson::reference::Specular specular = shadelab::reference::blinn_phong_specular;
    TexturedSurface surface{lesson::reference::plain_surface(point)};
    // A shape the reference has no texture coordinates for (the torus, OBJ meshes) is lit
    // untextured and not held to the bound.
    const auto uv = shadelab::reference::surface_uv(point.shape, point.local_position);
    if (uv) surface = textured_surface(point, *uv, bilinear, colors, *textures);
    Vec3 total = lesson::reference::light_sum(arrival, specular, surface.reflectance, point,
                                              lighting) +
                 surface.emission;
    if (encode) total = shadelab::reference::srgb_encode(total);
    return shadelab::reference::Shaded{total, uv.has_value()};
  };
  return shading;
}

}  // namespace

SHADELAB_REFERENCE_MODEL("textured", textured)
