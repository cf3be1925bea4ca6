// Chapters 04-09: each lighting formula on values worked out by hand. The C++ functions mirror
// the shaders' GLSL line for line, so a formula is checked once here and once by the goldens.
#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "common/lighting/light_uniforms.hpp"
#include "05_lambert/lambert.hpp"
#include "06_phong/phong.hpp"
#include "07_attenuation/attenuation.hpp"
#include "08_point_and_spot_lights/spot.hpp"
#include "09_light_structs/light_buffer.hpp"

namespace {

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5F) {
  return glm::length(a - b) <= eps;
}

// A light's parameters as chapter 08 (and so 09) declares them, at their defaults.
shadelab::Options spot_parameters() {
  shadelab::OptionSet declared;
  lesson::declare_spot_light(declared);
  return shadelab::Options(declared);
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

TEST_SUITE("06_phong") {
  const glm::vec3 up{0.0F, 1.0F, 0.0F};
  const glm::vec3 white{1.0F};
  // Light 45 degrees to one side of the normal; its mirror direction 45 degrees to the other.
  const glm::vec3 to_light = glm::normalize(glm::vec3{-1.0F, 1.0F, 0.0F});
  const glm::vec3 mirror = glm::normalize(glm::vec3{1.0F, 1.0F, 0.0F});

  TEST_CASE("the Phong highlight at the mirror direction is 1, whatever the exponent") {
    for (const float shininess : {1.0F, 32.0F, 1000.0F}) {
      // Float rounding leaves R.V a few ulps below 1; ^1000 turns that into about 1e-4.
      CHECK(near(lesson::phong_specular(up, to_light, mirror, shininess, white, white), white,
                 1e-3F));
    }
  }
  TEST_CASE("Phong falls off away from the mirror direction; looking back at the light gives 0") {
    const glm::vec3 half_off = glm::normalize(glm::vec3{0.5F, 1.0F, 0.0F});
    CHECK(lesson::phong_specular(up, to_light, half_off, 32.0F, white, white).x < 0.5F);
    CHECK(near(lesson::phong_specular(up, to_light, to_light, 32.0F, white, white), {0, 0, 0}));
  }
  TEST_CASE("Blinn-Phong at the mirror direction is 1: there H is the normal") {
    CHECK(near(lesson::blinn_phong_specular(up, to_light, mirror, 64.0F, white, white), white,
               1e-4F));
  }
  TEST_CASE("4x the exponent makes Blinn-Phong's falloff close to Phong's") {
    const float a = glm::radians(10.0F);  // the eye 10 degrees off the mirror direction
    const glm::vec3 eye{std::sin(glm::radians(45.0F) + a), std::cos(glm::radians(45.0F) + a), 0};
    const float phong = lesson::phong_specular(up, to_light, eye, 20.0F, white, white).x;
    const float blinn = lesson::blinn_phong_specular(up, to_light, eye, 80.0F, white, white).x;
    CHECK(blinn == doctest::Approx(static_cast<double>(phong)).epsilon(0.02));
  }
  TEST_CASE("shininess 0 is defined as x^0 = 1, also where the cosine is 0") {
    CHECK(lesson::specular_power(0.0F, 0.0F) == 1.0F);
    CHECK(lesson::specular_power(0.3F, 0.0F) == 1.0F);
  }
  TEST_CASE("L = -V has no half vector: Blinn-Phong gives 0, not NaN") {
    const glm::vec3 s = lesson::blinn_phong_specular(up, up, -up, 16.0F, white, white);
    CHECK(std::isfinite(s.x));
    CHECK(near(s, {0, 0, 0}));
    CHECK(near(lesson::safe_normalize({0, 0, 0}), {0, 0, 0}));
  }
}

TEST_SUITE("07_attenuation") {
  TEST_CASE("range attenuation at half the range is (1 - 1/4)^2 = 0.5625") {
    CHECK(lesson::range_attenuation(2.0F, 4.0F) == doctest::Approx(0.5625));
  }
  TEST_CASE("range attenuation is 1 at the light and 0 at and beyond the range") {
    CHECK(lesson::range_attenuation(0.0F, 4.0F) == doctest::Approx(1.0));
    CHECK(lesson::range_attenuation(4.0F, 4.0F) == 0.0F);
    CHECK(lesson::range_attenuation(9.0F, 4.0F) == 0.0F);
  }
  TEST_CASE("range 0 reaches nothing, also at d = 0 (no 0/0)") {
    CHECK(lesson::range_attenuation(0.0F, 0.0F) == 0.0F);
    CHECK(lesson::range_attenuation(1.0F, 0.0F) == 0.0F);
  }
  TEST_CASE("classic attenuation: 1 at d = 0, 1/(1 + a d + b d^2) elsewhere, never 0") {
    CHECK(lesson::classic_attenuation(0.0F, 0.7F, 1.8F) == doctest::Approx(1.0));
    CHECK(lesson::classic_attenuation(2.0F, 0.5F, 0.25F) == doctest::Approx(1.0 / 3.0));
    CHECK(lesson::classic_attenuation(1e3F, 0.5F, 0.25F) > 0.0F);
    CHECK(lesson::classic_attenuation(5.0F, 0.0F, 0.0F) == doctest::Approx(1.0));
  }
}

TEST_SUITE("08_point_and_spot_lights") {
  const glm::vec3 down{0.0F, -1.0F, 0.0F};  // the spot shines straight down

  TEST_CASE("on the spot's axis the cone gives 1") {
    CHECK(lesson::spot_amount({0, 1, 0}, down, 64.0F) == doctest::Approx(1.0));
  }
  TEST_CASE("30 degrees off the axis with falloff 2 gives cos^2 30 = 0.75") {
    const float a = glm::radians(30.0F);
    CHECK(lesson::spot_amount({std::sin(a), std::cos(a), 0}, down, 2.0F) == doctest::Approx(0.75));
  }
  TEST_CASE("outside the cone with a high falloff almost nothing arrives") {
    const float a = glm::radians(40.0F);
    CHECK(lesson::spot_amount({std::sin(a), std::cos(a), 0}, down, 128.0F) < 1e-10F);
  }
  TEST_CASE("behind the spot nothing arrives, for any falloff above 0") {
    CHECK(lesson::spot_amount({0, -1, 0}, down, 1.0F) == 0.0F);
  }
}

TEST_SUITE("09_light_structs") {
  TEST_CASE("a spot light packs field by field, its type as LIGHT_TYPE_SPOT") {
    shadelab::LightSpec spec;
    spec.type = shadelab::LightType::spot;
    spec.color = {0.5F, 0.25F, 1.0F};
    spec.intensity = 2.0F;
    spec.direction = {0.0F, 0.0F, -1.0F};
    spec.position = {1.0F, 2.0F, 3.0F};
    spec.parameters = spot_parameters();
    spec.parameters["range"] = 4.0;
    spec.parameters["linear"] = 0.5;
    spec.parameters["quadratic"] = 0.25;
    spec.parameters["spot_falloff"] = 16.0;
    const lesson::Light light = lesson::pack_light(spec);
    CHECK(light.type == LIGHT_TYPE_SPOT);
    CHECK(near(light.color, spec.color));
    CHECK(light.intensity == 2.0F);
    CHECK(near(light.direction, spec.direction));
    CHECK(near(light.position, spec.position));
    CHECK(light.range == 4.0F);
    CHECK(light.linear == 0.5F);
    CHECK(light.quadratic == 0.25F);
    CHECK(light.spot_falloff == 16.0F);
    CHECK(light.padding == 0.0F);
  }
  TEST_CASE("no range packs as a negative range; range 0 stays 0 (a light that reaches nothing)") {
    shadelab::LightSpec spec;
    spec.type = shadelab::LightType::point;
    spec.parameters = spot_parameters();
    CHECK(lesson::pack_light(spec).range < 0.0F);
    spec.parameters["range"] = 0.0;
    CHECK(lesson::pack_light(spec).range == 0.0F);
  }
  TEST_CASE("the block holds the count and the lights in order, the rest zero") {
    std::vector<shadelab::LightSpec> lights(3);
    for (shadelab::LightSpec& light : lights) light.parameters = spot_parameters();
    lights[1].type = shadelab::LightType::point;
    lights[2].type = shadelab::LightType::spot;
    const lesson::LightBlock block = lesson::pack_lights(lights);
    CHECK(block.count == 3);
    CHECK(block.lights[0].type == LIGHT_TYPE_DIRECTIONAL);
    CHECK(block.lights[1].type == LIGHT_TYPE_POINT);
    CHECK(block.lights[2].type == LIGHT_TYPE_SPOT);
    CHECK(block.lights[3].intensity == 0.0F);
  }
  TEST_CASE("more lights than the buffer holds is an error, not a silent cut") {
    shadelab::LightSpec light;
    light.parameters = spot_parameters();
    const std::vector<shadelab::LightSpec> lights(lesson::kMaxBufferLights + 1, light);
    CHECK_THROWS_WITH(static_cast<void>(lesson::pack_lights(lights)),
                      doctest::Contains("at most 64 lights"));
    CHECK_NOTHROW(static_cast<void>(lesson::pack_lights(
        std::vector<shadelab::LightSpec>(lesson::kMaxBufferLights, light))));
  }
}
