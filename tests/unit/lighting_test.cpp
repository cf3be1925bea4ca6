// Chapters 04-09: each lighting formula on values worked out by hand. The C++ functions mirror
// the shaders' GLSL line for line, so a formula is checked once here and once by the goldens.
#include <doctest/doctest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

#include "04_ambient/light_uniforms.hpp"
#include "05_lambert/lambert.hpp"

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

TEST_SUITE("05_lambert") {
  const glm::vec3 up{0.0F, 1.0F, 0.0F};
  const glm::vec3 white{1.0F};

  TEST_CASE("head-on light gives the full light times the surface") {
    CHECK(near(lesson::lambert_diffuse(up, up, {2, 2, 2}, {0.5F, 0.25F, 1.0F}), {1, 0.5F, 2}));
  }
  TEST_CASE("at 60 degrees Lambert gives cos 60 = 0.5") {
    const float a = glm::radians(60.0F);
    const glm::vec3 to_light{std::sin(a), std::cos(a), 0.0F};
    CHECK(near(lesson::lambert_diffuse(up, to_light, white, white), glm::vec3(0.5F)));
  }
  TEST_CASE("grazing and back-facing light give zero, never negative") {
    CHECK(near(lesson::lambert_diffuse(up, {1, 0, 0}, white, white), glm::vec3(0.0F)));
    CHECK(near(lesson::lambert_diffuse(up, -up, white, white), glm::vec3(0.0F)));
  }
}
