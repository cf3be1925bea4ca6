#include "06_phong/phong.hpp"

#include <glm/geometric.hpp>

#include <cmath>

#include "05_lambert/lambert.hpp"

namespace lesson {

glm::vec3 safe_normalize(const glm::vec3& v) {
  const float length_squared = glm::dot(v, v);
  return length_squared > 1e-24F ? v / std::sqrt(length_squared) : glm::vec3(0.0F);
}

float specular_power(float cosine, float exponent) {
  return exponent > 0.0F ? std::pow(saturate(cosine), exponent) : 1.0F;
}

glm::vec3 phong_specular(const glm::vec3& normal, const glm::vec3& to_light,
                         const glm::vec3& to_camera, float shininess, const glm::vec3& radiance,
                         const glm::vec3& surface_color) {
  const glm::vec3 reflected = glm::reflect(-to_light, normal);
  return specular_power(glm::dot(reflected, to_camera), shininess) * radiance * surface_color;
}

glm::vec3 blinn_phong_specular(const glm::vec3& normal, const glm::vec3& to_light,
                               const glm::vec3& to_camera, float shininess,
                               const glm::vec3& radiance, const glm::vec3& surface_color) {
  const glm::vec3 halfway = safe_normalize(to_light + to_camera);
  return specular_power(glm::dot(normal, halfway), shininess) * radiance * surface_color;
}

}  // namespace lesson
