// Chapters 01 and 02: face normals and vertex-normal weighting.
#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "01_flat_normals/face_normals.hpp"
#include "02_smooth_normals/vertex_normals.hpp"
#include "common/scene/obj_loader.hpp"
#include "common/scene/primitives.hpp"
#include "tests/unit/near.hpp"

using lesson::NormalWeighting;

namespace {

using unit::near;

}  // namespace

TEST_SUITE("01_flat_normals") {
  TEST_CASE("a counter-clockwise triangle in the XY plane faces +Z") {
    CHECK(near(lesson::face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {0, 0, 1}));
    // Clockwise corners give the opposite normal: winding decides the front.
    CHECK(near(lesson::face_normal({0, 0, 0}, {0, 1, 0}, {1, 0, 0}), {0, 0, -1}));
  }

  TEST_CASE("the face normal is unit length whatever the triangle's size") {
    CHECK(glm::length(lesson::face_normal({0, 0, 0}, {1e-3F, 0, 0}, {0, 0, -1e-3F})) ==
          doctest::Approx(1.0));
    CHECK(near(lesson::face_normal({0, 0, 0}, {1e4F, 0, 0}, {0, 0, -1e4F}), {0, 1, 0}));
  }

  TEST_CASE("a zero-area triangle has the zero normal, never NaN") {
    CHECK(lesson::face_normal({0, 0, 0}, {1, 0, 0}, {2, 0, 0}) == glm::vec3(0.0F));
    CHECK(lesson::face_normal({1, 1, 1}, {1, 1, 1}, {1, 1, 1}) == glm::vec3(0.0F));
  }

  TEST_CASE("flat_shaded gives each face its own three vertices and drops degenerate faces") {
    const shadelab::MeshData mesh =
        shadelab::load_obj(SHADELAB_ASSETS_DIR "/meshes/degenerate.obj");
    const shadelab::MeshData flat = lesson::flat_shaded(mesh);
    REQUIRE(flat.triangle_count() == 1);
    CHECK(flat.positions.size() == 3);
    for (const glm::vec3& n : flat.normals) CHECK(near(n, {0, 0, 1}));
  }

  TEST_CASE("every primitive winds counter-clockwise seen from outside") {
    for (const char* name : {"sphere", "cube", "plane", "torus"}) {
      CAPTURE(std::string(name));
      const shadelab::MeshData mesh = shadelab::make_primitive(name, 12);
      REQUIRE(mesh.has_normals());
      for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3& a = mesh.positions[mesh.indices[i]];
        const glm::vec3& b = mesh.positions[mesh.indices[i + 1]];
        const glm::vec3& c = mesh.positions[mesh.indices[i + 2]];
        const glm::vec3 face = lesson::face_normal(a, b, c);
        REQUIRE(face != glm::vec3(0.0F));
        // The face's normal agrees with the exact normal at its corners.
        CHECK(glm::dot(face, mesh.normals[mesh.indices[i]]) > 0.0F);
      }
    }
  }
}

TEST_SUITE("02_smooth_normals") {
  TEST_CASE("a UV sphere's smoothed normals are close to the exact ones, and agree at the seam") {
    const int segments = 64;
    const shadelab::MeshData sphere = shadelab::make_sphere(segments);
    const shadelab::MeshData smooth = lesson::smooth_shaded(sphere, NormalWeighting::angle);
    float worst = 0.0F;
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
      worst = std::max(worst, glm::length(smooth.normals[i] - sphere.normals[i]));
    }
    // Averaging flat faces leans a normal by less than one facet's angle (2 pi / 64 = 0.098);
    // the rings next to the poles, where triangles replace quads, lean the most.
    CHECK(worst < 0.06F);
    // The seam repeats its vertices (first and last column); welding makes both halves agree.
    const std::size_t columns = segments + 1;
    for (std::size_t row = 0; row < sphere.positions.size() / columns; ++row) {
      CHECK(smooth.normals[row * columns] == smooth.normals[row * columns + segments]);
    }
  }

  TEST_CASE("angle weighting ignores how a face is cut into triangles, uniform does not") {
    // A cube corner where the top face is cut into many thin triangles: by angle each of the
    // three faces counts 90 degrees, so the normal is the diagonal; counted per triangle the top
    // face wins and the normal leans up.
    const shadelab::MeshData box = shadelab::load_obj(SHADELAB_ASSETS_DIR "/meshes/uneven_box.obj");
    const shadelab::MeshData by_angle = lesson::smooth_shaded(box, NormalWeighting::angle);
    const shadelab::MeshData by_count = lesson::smooth_shaded(box, NormalWeighting::uniform);
    const glm::vec3 diagonal = glm::normalize(glm::vec3(-1, 1, 1));
    for (std::size_t i = 0; i < box.positions.size(); ++i) {
      if (box.positions[i] != glm::vec3(-1, 1, 1)) continue;  // the corner the top fan starts at
      CHECK(near(by_angle.normals[i], diagonal, 1e-4F));
      CHECK(by_count.normals[i].y > diagonal.y + 0.1F);
    }
  }

  TEST_CASE("area weighting lets the big face dominate") {
    // Two triangles share vertex 0: a big one in the XY plane and a tiny one in the XZ plane.
    shadelab::MeshData mesh;
    mesh.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, -0.1F}, {0.1F, 0, 0}};
    mesh.indices = {0, 1, 2, 0, 4, 3};
    const shadelab::MeshData smooth = lesson::smooth_shaded(mesh, NormalWeighting::area);
    CHECK(smooth.normals[0].z > 0.99F);
    const shadelab::MeshData uniform = lesson::smooth_shaded(mesh, NormalWeighting::uniform);
    CHECK(near(uniform.normals[0], glm::normalize(glm::vec3(0, 1, 1))));
  }

  TEST_CASE("a vertex touched only by a zero-area face still gets a unit normal") {
    const shadelab::MeshData mesh =
        shadelab::load_obj(SHADELAB_ASSETS_DIR "/meshes/degenerate.obj");
    const shadelab::MeshData smooth = lesson::smooth_shaded(mesh, NormalWeighting::angle);
    for (const glm::vec3& n : smooth.normals) CHECK(glm::length(n) == doctest::Approx(1.0));
  }

  TEST_CASE("with_normals keeps a file's normals and computes missing ones") {
    const shadelab::MeshData quad =
        shadelab::load_obj(SHADELAB_ASSETS_DIR "/meshes/quad_polygon.obj");
    CHECK(lesson::with_normals(quad).normals == quad.normals);
    const shadelab::MeshData tetra =
        shadelab::load_obj(SHADELAB_ASSETS_DIR "/meshes/tetrahedron_no_normals.obj");
    CHECK_FALSE(tetra.has_normals());
    CHECK(lesson::with_normals(tetra).has_normals());
  }
}
