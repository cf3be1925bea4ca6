// Chapter 03: the normal matrix.
#include "03_inverse_transpose/normal_matrix.hpp"

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <initializer_list>

#include "common/scene/transform.hpp"
#include "tests/unit/near.hpp"

namespace {

using unit::near;

}  // namespace

TEST_SUITE("03_inverse_transpose") {
  TEST_CASE("for a rotation the normal matrix is the rotation itself") {
    shadelab::Transform t;
    t.rotation_degrees = {30, 45, 60};
    const glm::mat4 model = t.model();
    const glm::mat3 n = lesson::normal_matrix(model);
    for (int c = 0; c < 3; ++c) CHECK(near(n[c], glm::mat3(model)[c]));
  }

  TEST_CASE("translation never reaches the normal") {
    shadelab::Transform t;
    t.position = {5, -7, 100};
    CHECK(near(lesson::normal_matrix(t.model()) * glm::vec3(0, 1, 0), {0, 1, 0}));
    // Treating the normal as a point (w = 1) would add the translation: the mistake shown.
    CHECK_FALSE(near(glm::vec3(t.model() * glm::vec4(0, 1, 0, 1)), {0, 1, 0}));
  }

  TEST_CASE("under a non-uniform scale only the inverse-transpose keeps normals perpendicular") {
    shadelab::Transform t;
    t.scale = {4, 1, 1};
    t.rotation_degrees = {0, 0, 30};
    const glm::mat4 model = t.model();
    // A surface tangent and normal at 45 degrees in the XY plane, before the transform.
    const glm::vec3 tangent = glm::normalize(glm::vec3(1, -1, 0));
    const glm::vec3 normal = glm::normalize(glm::vec3(1, 1, 0));
    const glm::vec3 world_tangent = glm::mat3(model) * tangent;
    const glm::vec3 right = lesson::normal_matrix(model) * normal;
    const glm::vec3 wrong = glm::mat3(model) * normal;
    CHECK(std::abs(glm::dot(glm::normalize(right), glm::normalize(world_tangent))) < 1e-5F);
    CHECK(std::abs(glm::dot(glm::normalize(wrong), glm::normalize(world_tangent))) > 0.5F);
  }

  TEST_CASE("a mirror (negative scale) keeps outward normals outward") {
    shadelab::Transform t;
    t.scale = {-1, 1, 1};
    CHECK(near(lesson::normal_matrix(t.model()) * glm::vec3(1, 0, 0), {-1, 0, 0}));
  }

  TEST_CASE("a singular matrix (zero scale) falls back to the cofactor matrix, finite") {
    shadelab::Transform t;
    t.scale = {1, 0, 1};
    const glm::mat3 n = lesson::normal_matrix(t.model());
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) CHECK(std::isfinite(n[c][r]));
    }
    // The flattened object's surface is the XZ plane; its normal stays +Y.
    CHECK(near(glm::normalize(n * glm::normalize(glm::vec3(0.3F, 1, 0.2F))), {0, 1, 0}));
  }

  TEST_CASE("the test for singular does not depend on the overall scale") {
    for (const float s : {1e-6F, 1.0F, 1e6F}) {
      CAPTURE(s);
      shadelab::Transform t;
      t.scale = {s, s * 0.5F, s * 2.0F};
      const glm::vec3 n = lesson::normal_matrix(t.model()) * glm::vec3(0, 1, 0);
      CHECK(near(glm::normalize(n), {0, 1, 0}));
    }
  }

  TEST_CASE("cofactor(M) is det(M) times the inverse-transpose") {
    const glm::mat3 m(glm::vec3(2, 0.5F, 0), glm::vec3(0.1F, 3, 0.2F), glm::vec3(0, 1, 1.5F));
    const glm::mat3 expected = glm::determinant(m) * glm::transpose(glm::inverse(m));
    const glm::mat3 got = lesson::cofactor(m);
    for (int c = 0; c < 3; ++c) CHECK(near(got[c], expected[c], 1e-4F));
  }
}
