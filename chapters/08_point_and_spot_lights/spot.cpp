#include "08_point_and_spot_lights/spot.hpp"

#include "07_attenuation/attenuation.hpp"

namespace lesson {

void declare_spot_light(shadelab::OptionSet& light_parameters) {
  declare_attenuation_light(light_parameters);
  // Up to 1e5, like a shininess: a pinpoint cone long before that, and no overflow in pow().
  light_parameters.add_number("spot_falloff", 8.0, 0.0, 1e5,
                              "the exponent on the cosine to the spot's axis: higher is narrower");
  light_parameters.only_for({"spot"});
}

}  // namespace lesson
