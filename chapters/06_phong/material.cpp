#include "06_phong/material.hpp"

namespace lesson {

void declare_shininess(shadelab::OptionSet& object_parameters) {
  // Up to 1e5: far past any visible change (an exponent of 1e4 is already a pinpoint) and far
  // from float overflow in pow().
  object_parameters.add_number("shininess", 32.0, 0.0, 1e5,
                               "the specular exponent: higher is a smaller, sharper highlight");
}

}  // namespace lesson
