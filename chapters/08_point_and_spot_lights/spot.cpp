#include "08_point_and_spot_lights/spot.hpp"

#include <glm/geometric.hpp>

#include "05_lambert/lambert.hpp"
#include "06_phong/phong.hpp"
#include "07_attenuation/attenuation.hpp"

namespace lesson {

void declare_spot_light(shadelab::OptionSet& light_parameters) {
  declare_attenuation_light(light_parameters);
  // Up to 1e5, like a shininess: a pinpoint cone long before that, and no overflow in pow().
  light_parameters.add_number("spot_falloff", 8.0, 0.0, 1e5,
                              "the exponent on the cosine to the spot's axis: higher is narrower");
  light_parameters.only_for({"spot"});
}

float spot_amount(const glm::vec3& to_light, const glm::vec3& spot_direction, float spot_falloff) {
  return specular_power(saturate(glm::dot(-to_light, spot_direction)), spot_falloff);
}

}  // namespace lesson
