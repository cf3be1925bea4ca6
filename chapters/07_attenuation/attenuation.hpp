// Chapter 07's options and parameters, which the chapters that shade with attenuation.glsl share,
// and its two curves on the CPU for the window's plot (the same arithmetic as attenuation.glsl,
// whose own formulas are tested in chapter.json's "formulas").
#pragma once

#include "common/scene/options.hpp"
#include "common/gpu/shader_program.hpp"

namespace lesson {

// The options of every chapter that shades with attenuation.glsl: the curve, and chapter 06's
// specular model. Later chapters declare and set them through these, so that they stay one.
void declare_attenuation_options(shadelab::OptionSet& options);
// The parameters of a positioned light that attenuation.glsl reads: "range" (optional: without
// one a light attenuates the classic way), "linear" and "quadratic". Chapter 06's shininess
// comes with declare_attenuation_object().
void declare_attenuation_light(shadelab::OptionSet& light_parameters);
void declare_attenuation_object(shadelab::OptionSet& object_parameters);
// Sets u_attenuation_mode, u_specular_model and u_blinn_exponent_scale on `program` (in use).
void set_attenuation_options(const shadelab::ShaderProgram& program,
                             const shadelab::Options& options);

// Classic (OpenGL fixed-function) attenuation: 1 / (1 + a d + b d^2); 1 at d = 0, never 0.
float classic_attenuation(float d, float linear, float quadratic);

// Range-based: saturate(1 - d^2 / r^2)^2; 0 from d = r on, and 0 everywhere for r <= 0.
float range_attenuation(float d, float range);

}  // namespace lesson
