// Chapter 06's material: the shininess exponent a highlight needs, which every chapter that
// shades with specular.glsl declares for its objects through this function.
#pragma once

#include "common/scene/options.hpp"

namespace lesson {

// "shininess": Phong 1975's exponent n in (R.V)^n, per object; the shader's u_shininess.
void declare_shininess(shadelab::OptionSet& object_parameters);

}  // namespace lesson
