// Chapter 08's cone on the CPU, the same arithmetic as spot.glsl (for the unit tests).
#pragma once

#include <glm/vec3.hpp>

#include "common/scene/options.hpp"

namespace lesson {

// Chapter 07's light parameters and a spot's "spot_falloff", the exponent on its cone.
void declare_spot_light(shadelab::OptionSet& light_parameters);

// OpenGL's spot exponent: pow(saturate(dot(-L, spotDirection)), spotFalloff); L points from the
// surface to the light, spot_direction is the way the spot shines.
float spot_amount(const glm::vec3& to_light, const glm::vec3& spot_direction, float spot_falloff);

}  // namespace lesson
