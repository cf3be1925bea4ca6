// Chapter 08's lights: a spot's cone needs one more parameter than chapter 07's lights.
#pragma once

#include "common/scene/options.hpp"

namespace lesson {

// Chapter 07's light parameters and a spot's "spot_falloff", the exponent on its cone.
void declare_spot_light(shadelab::OptionSet& light_parameters);

}  // namespace lesson
