#include "07_attenuation/attenuation.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "06_phong/material.hpp"

namespace lesson {

void declare_attenuation_options(shadelab::OptionSet& options) {
  options.add_choice("attenuation", {"range", "classic"},
                     "range: lights with a range fade to 0 there; classic: 1/(1 + a d + b d^2) "
                     "for every light");
  options.add_choice("specular", {"phong", "blinn_phong"}, "the specular model of chapter 06");
}

void declare_attenuation_light(shadelab::OptionSet& light_parameters) {
  // A directional light has no distance to attenuate over, so only these types take them.
  const std::vector<std::string> positioned = {"point", "spot"};
  light_parameters.add_optional_number(
      "range", 0.0, 1e7, "where range-based attenuation reaches 0 (none: classic attenuation)");
  light_parameters.only_for(positioned);
  light_parameters.add_number("linear", 0.0, 0.0, 1e6, "classic attenuation's a in 1/(1 + a d + b d^2)");
  light_parameters.only_for(positioned);
  light_parameters.add_number("quadratic", 0.0, 0.0, 1e6, "classic attenuation's b in 1/(1 + a d + b d^2)");
  light_parameters.only_for(positioned);
}

void declare_attenuation_object(shadelab::OptionSet& object_parameters) {
  declare_shininess(object_parameters);
}

void set_attenuation_options(const shadelab::ShaderProgram& program,
                             const shadelab::Options& options) {
  // The values of ATTENUATION_* in attenuation.glsl and SPECULAR_* in specular.glsl.
  program.set("u_attenuation_mode", options.is("attenuation", "classic") ? 1 : 0);
  program.set("u_specular_model", options.is("specular", "blinn_phong") ? 1 : 0);
  // Chapter 06's matched exponent: a Blinn-Phong highlight about the size of Phong's.
  program.set("u_blinn_exponent_scale", 4.0F);
}

float classic_attenuation(float d, float linear, float quadratic) {
  return 1.0F / (1.0F + linear * d + quadratic * d * d);
}

float range_attenuation(float d, float range) {
  if (range <= 0.0F) return 0.0F;
  const float falloff = std::clamp(1.0F - (d * d) / (range * range), 0.0F, 1.0F);
  return falloff * falloff;
}

}  // namespace lesson
