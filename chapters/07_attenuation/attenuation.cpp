#include "07_attenuation/attenuation.hpp"

#include "05_lambert/lambert.hpp"

namespace lesson {

void declare_attenuation_options(shadelab::OptionSet& options) {
  options.add_choice("attenuation", {"range", "classic"},
                     "range: lights with a range fade to 0 there; classic: 1/(1 + a d + b d^2) "
                     "for every light");
  options.add_choice("specular", {"phong", "blinn_phong"}, "the specular model of chapter 06");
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
  const float falloff = saturate(1.0F - (d * d) / (range * range));
  return falloff * falloff;
}

}  // namespace lesson
