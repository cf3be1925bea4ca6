// Vector comparison for the unit tests: a and b within eps of each other (Euclidean distance).
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace unit {

inline bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5F) {
  return glm::length(a - b) <= eps;
}

}  // namespace unit
