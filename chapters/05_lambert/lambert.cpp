#include "05_lambert/lambert.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace lesson {

float saturate(float x) { return std::clamp(x, 0.0F, 1.0F); }

glm::vec3 lambert_diffuse(const glm::vec3& normal, const glm::vec3& to_light,
                          const glm::vec3& radiance, const glm::vec3& surface_color) {
  return saturate(glm::dot(normal, to_light)) * radiance * surface_color;
}

}  // namespace lesson
