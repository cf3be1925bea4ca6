// Chapters 04-09: each lighting formula on values worked out by hand. The C++ functions mirror
// the shaders' GLSL line for line, so a formula is checked once here and once by the goldens.
#include <doctest/doctest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "04_ambient/light_uniforms.hpp"

namespace {

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5F) {
  return glm::length(a - b) <= eps;
}

}  // namespace

TEST_SUITE("04_ambient") {
  TEST_CASE("ambient multiplies component by component") {
    CHECK(near(lesson::ambient_term({0.5F, 0.2F, 1.0F}, {0.4F, 1.0F, 0.0F}), {0.2F, 0.2F, 0.0F}));
  }
  TEST_CASE("a pure red light on a pure blue surface leaves nothing") {
    CHECK(near(lesson::ambient_term({1, 0, 0}, {0, 0, 1}), glm::vec3(0.0F)));
  }
}
