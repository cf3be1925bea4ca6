// Chapter 05: Lambert diffuse. How bright a matte surface looks depends only on the angle
// between its normal and the light, never on where the camera is. The same formula can run per
// vertex (Gouraud) or per pixel; a coarse sphere shows the difference.
#include <vector>

#include "02_smooth_normals/vertex_normals.hpp"
#include "03_inverse_transpose/normal_matrix.hpp"
#include "04_ambient/light_uniforms.hpp"
#include "common/draw_objects.hpp"
#include "common/lesson.hpp"

namespace {

class Lambert final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("lighting", {"per_pixel", "per_vertex"},
                       "per_pixel: lit in the fragment shader; per_vertex: lit in the vertex "
                       "shader, colours interpolated (Gouraud)");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    per_pixel_ = &shaders.program({"03_inverse_transpose/world_normals.vert", "lambert.frag", {}});
    per_vertex_ = &shaders.program({"gouraud.vert", "gouraud.frag", {}});
    for (const shadelab::SceneObject& object : scene.objects) {
      meshes_.emplace_back(lesson::with_normals(object.geometry));
      normal_matrices_.push_back(lesson::normal_matrix(object.model));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    const shadelab::ShaderProgram& program =
        frame.options.is("lighting", "per_vertex") ? *per_vertex_ : *per_pixel_;
    program.use();
    program.set("u_ambient_color", frame.scene.view.ambient);
    lesson::set_lights(program, frame.scene.view.lights);
    shadelab::draw_objects(program, frame, meshes_, [&](std::size_t i) {
      program.set("u_normal_matrix", normal_matrices_[i]);
    });
  }

 private:
  const shadelab::ShaderProgram* per_pixel_ = nullptr;
  const shadelab::ShaderProgram* per_vertex_ = nullptr;
  std::vector<shadelab::GpuMesh> meshes_;
  std::vector<glm::mat3> normal_matrices_;
};

}  // namespace

SHADELAB_LESSON(Lambert)
