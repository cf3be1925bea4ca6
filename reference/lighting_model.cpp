#include "reference/lighting_model.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <utility>

#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "reference/microfacet.hpp"
#include "reference/texture_sampling.hpp"

namespace shadelab::reference {
namespace {

double saturate(double x) {
  return std::clamp(x, 0.0, 1.0);
}

// A unit vector along v, or zero where v has no direction (a light on the surface point, L = -V
// for the half vector). The limit definition the chapters document: no light from a direction
// that does not exist. In double, only an exactly (or denormal-) zero vector has none.
Vec3 direction_of(const Vec3& v) {
  const double length = glm::length(v);
  return length > 1e-150 ? v / length : Vec3(0.0);
}

// x^e for x in [0, 1], with x^0 = 1 (the limit from x > 0), as the chapters define it.
double power(double x, double exponent) {
  return exponent > 0.0 ? std::pow(saturate(x), exponent) : 1.0;
}

Vec3 to_double(const glm::vec3& v) {
  return Vec3(v);
}

// A number parameter of a light or object, as the chapter declared it, or `fallback` when the
// chapter has no such parameter or the view left an optional one out.
double parameter(const Options& parameters, const char* name, double fallback) {
  return parameters.has(name) ? static_cast<double>(parameters.number(name)) : fallback;
}

}  // namespace

ChapterModel chapter_model(const std::string& name, const std::filesystem::path& directory,
                           ViewSchema schema) {
  const std::filesystem::path file = directory / "chapter.json";
  std::ifstream in(file);
  if (!in) throw Error("reference: cannot read " + file.string() + " (chapter " + name + ")");
  const std::string expected =
      "\"reference\": {\"equations\": one of fixed_light, ambient, lambert, phong, attenuation, "
      "spot, textured, cook_torrance}";
  nlohmann::json reference;
  try {
    reference = parse_json(in).at("reference");
  } catch (const nlohmann::json::exception& error) {
    throw Error(file.string() + ": no " + expected + " (" + error.what() + ")");
  }
  static const std::map<std::string, Equations> kByName = {
      {"fixed_light", Equations::fixed_light}, {"ambient", Equations::ambient},
      {"lambert", Equations::lambert},         {"phong", Equations::phong},
      {"attenuation", Equations::attenuation}, {"spot", Equations::spot},
      {"textured", Equations::textured},
      {"cook_torrance", Equations::cook_torrance}};
  const auto equations = reference.find("equations");
  if (equations == reference.end() || !equations->is_string() ||
      kByName.count(equations->get<std::string>()) == 0) {
    throw Error(file.string() + ": chapter " + name + " declares no equations the reference " +
                "knows; expected " + expected);
  }
  ChapterModel model;
  model.name = name;
  model.equations = kByName.at(equations->get<std::string>());
  model.flat_normals = reference.value("normals", std::string("smooth")) == "flat";
  model.schema = std::move(schema);
  return model;
}

LightingModel lighting_model(const ChapterModel& chapter, const Options& options) {
  LightingModel model;
  model.equations = chapter.equations;
  const auto has = [&](const char* name) { return options.values().count(name) > 0; };
  if (has("output")) model.show_normals = options.is("output", "normals");
  if (has("term"))
    model.ambient_term = options.is("term", "ambient") ? 1 : (options.is("term", "light") ? 2 : 0);
  if (has("specular")) model.blinn_phong = options.is("specular", "blinn_phong");
  if (has("blinn_exponent") && options.is("blinn_exponent", "same")) model.blinn_scale = 1.0;
  if (has("attenuation")) model.classic_only = options.is("attenuation", "classic");
  if (has("brdf")) model.blinn_phong_brdf = options.is("brdf", "blinn_phong");
  if (has("tone_map")) model.tone_map = !options.is("tone_map", "clamp");
  if (has("exposure")) model.exposure = static_cast<double>(options.number("exposure"));
  model.approximate = (has("normal_matrix") && options.is("normal_matrix", "model")) ||
                      (has("lighting") && options.is("lighting", "per_vertex"));
  // A chapter that declares flat normals (01) shades every face with one normal by definition.
  model.flat_normals = chapter.flat_normals || (has("normals") && options.is("normals", "flat"));
  if (model.equations == Equations::textured) {
    // Chapter 11 lights with Blinn-Phong at the object's own exponent.
    model.blinn_phong = true;
    model.blinn_scale = 1.0;
    const std::string& gamma = options.choice("gamma");
    model.encode_output = gamma != "output_not_encoded" && gamma != "both_wrong";
  }
  return model;
}

namespace {

// How much of light `l` arrives at `position` (attenuation and, for `spot` and later, the cone)
// and from which direction (to_light, zero where the light has none).
double arrival(const LightingModel& model, const LightSpec& l, const Vec3& position,
               Vec3& to_light) {
  if (l.type == LightType::directional) {
    to_light = -to_double(l.direction);
    return 1.0;  // a directional light has no distance, so it never attenuates
  }
  const Vec3 offset = to_double(l.position) - position;
  const double d = glm::length(offset);
  to_light = direction_of(offset);
  double factor = 1.0;
  if (l.parameters.has("range") && !model.classic_only) {
    // Range-based attenuation: saturate(1 - d^2/r^2)^2; range 0 reaches
    // nothing (the limit r -> 0 at every d > 0).
    const double r = parameter(l.parameters, "range", 0.0);
    const double f = r > 0.0 ? saturate(1.0 - (d / r) * (d / r)) : 0.0;
    factor = f * f;
  } else {
    // Classic (OpenGL fixed-function) attenuation: 1 / (1 + a d + b d^2).
    const double linear = parameter(l.parameters, "linear", 0.0);
    const double quadratic = parameter(l.parameters, "quadratic", 0.0);
    factor = 1.0 / (1.0 + linear * d + quadratic * d * d);
  }
  if (l.type == LightType::spot && model.equations != Equations::attenuation) {
    // OpenGL's spot exponent: (saturate(-L . spotDirection))^falloff.
    const double falloff = parameter(l.parameters, "spot_falloff", 0.0);
    factor *= power(glm::dot(-to_light, to_double(l.direction)), falloff);
  }
  return factor;
}

// Chapter 12: light intensity is radiance L_i, and each light adds f(l, v) L_i (N.L), with f the
// Cook and Torrance 1982 microfacet BRDF (reference/microfacet.hpp) or, for brdf=blinn_phong,
// Blinn 1977's lobe at the GGX highlight's size (exponent 2 / alpha^2 - 2, Walter et al. 2007),
// normalised;
// then exposure, Reinhard et al. 2002's tone map and the sRGB encode.
Vec3 shade_cook_torrance(const LightingModel& model, const SurfacePoint& point, const Vec3& camera,
                         const Vec3& ambient, const std::vector<LightSpec>& lights) {
  const Vec3& n = point.normal;
  const Options* parameters = point.parameters;
  const Material material{point.color,
                          parameters ? parameter(*parameters, "roughness", 0.5) : 0.5,
                          parameters ? parameter(*parameters, "metallic", 0.0) : 0.0};
  const Vec3 v = direction_of(camera - point.position);
  Vec3 total = ambient * point.color;
  for (const LightSpec& l : lights) {
    Vec3 to_light;
    const double factor = arrival(model, l, point.position, to_light);
    const Vec3 radiance = to_double(l.color) * static_cast<double>(l.intensity);
    const double n_dot_l = saturate(glm::dot(n, to_light));
    Vec3 light(0.0);
    if (model.blinn_phong_brdf) {
      // Normalised Blinn-Phong (Akenine-Moller, Haines and Hoffman 2008): (n + 8) / (8 pi).
      const double alpha = ggx_alpha(material.roughness);
      const Vec3 h = direction_of(to_light + v);
      const double exponent = 2.0 / (alpha * alpha) - 2.0;
      const double normalisation = (exponent + 8.0) / (8.0 * std::numbers::pi);
      light = ((1.0 - material.metallic) * point.color / std::numbers::pi +
               base_reflectance(material) * normalisation * power(glm::dot(n, h), exponent)) *
              n_dot_l;
    } else {
      const BrdfValue f = cook_torrance_brdf(material, n, to_light, v);
      light = (f.diffuse + f.specular) * n_dot_l;
    }
    total += light * radiance * factor;
  }
  const Vec3 exposed = total * model.exposure;
  const Vec3 mapped = model.tone_map ? reinhard(exposed) : exposed;
  return Vec3(srgb_encode(mapped.x), srgb_encode(mapped.y), srgb_encode(mapped.z));
}

}  // namespace

Vec3 shade(const LightingModel& model, const SurfacePoint& point, const Vec3& camera,
           const Vec3& ambient, const std::vector<LightSpec>& lights) {
  if (model.equations == Equations::cook_torrance) {
    return shade_cook_torrance(model, point, camera, ambient, lights);
  }
  const Vec3& n = point.normal;
  const Vec3& c = point.color;
  if (model.equations == Equations::fixed_light) {
    if (model.show_normals) return n * 0.5 + 0.5;
    // Chapters 01-03: one light from normalize(0.4, 0.8, 0.6), a floor of 0.25.
    const Vec3 to_light = glm::normalize(Vec3(0.4, 0.8, 0.6));
    return c * (0.25 + 0.75 * std::max(glm::dot(n, to_light), 0.0));
  }
  // Phong 1975's ambient term: ambient colour * surface colour.
  const Vec3 ambient_part = ambient * c;
  if (model.equations == Equations::ambient) {
    Vec3 light(0.0);
    for (const LightSpec& l : lights) {
      if (l.type == LightType::directional) light += to_double(l.color) * static_cast<double>(l.intensity);
    }
    if (model.ambient_term == 1) return ambient_part;
    return model.ambient_term == 2 ? light * c : ambient_part + light * c;
  }
  const bool positioned_lights = model.equations == Equations::attenuation ||
                                 model.equations == Equations::spot ||
                                 model.equations == Equations::textured;
  const Vec3 specular_color = point.specular_color.value_or(c);
  const Vec3 to_camera = direction_of(camera - point.position);
  Vec3 total = ambient_part;
  for (const LightSpec& l : lights) {
    if (!positioned_lights && l.type != LightType::directional) continue;
    const Vec3 radiance = to_double(l.color) * static_cast<double>(l.intensity);
    Vec3 to_light;
    const double factor = arrival(model, l, point.position, to_light);
    // Lambert 1760: saturate(N . L) C I_L.
    Vec3 light = saturate(glm::dot(n, to_light)) * radiance * c;
    if (model.equations != Equations::lambert) {
      double specular = 0.0;
      if (model.blinn_phong) {
        // Blinn-Phong: (N . H)^(k alpha), H = normalize(L + V).
        const Vec3 h = direction_of(to_light + to_camera);
        specular = power(glm::dot(n, h), point.shininess * model.blinn_scale);
      } else {
        // Phong 1975: (R . V)^alpha, R = 2 (N . L) N - L.
        const Vec3 r = 2.0 * glm::dot(n, to_light) * n - to_light;
        specular = power(glm::dot(r, to_camera), point.shininess);
      }
      light += specular * radiance * specular_color;
    }
    total += light * factor;
  }
  // The emitted light joins the reflected light in linear values; the sum alone is encoded.
  total += point.emission;
  if (model.encode_output) {
    total = Vec3(srgb_encode(total.x), srgb_encode(total.y), srgb_encode(total.z));
  }
  return total;
}

}  // namespace shadelab::reference
