#include "08_point_and_spot_lights/spot.hpp"

#include <glm/geometric.hpp>

#include "05_lambert/lambert.hpp"
#include "06_phong/phong.hpp"

namespace lesson {

float spot_amount(const glm::vec3& to_light, const glm::vec3& spot_direction, float spot_falloff) {
  return specular_power(saturate(glm::dot(-to_light, spot_direction)), spot_falloff);
}

}  // namespace lesson
