// Chapter 04: ambient light. The ambient term is a guess at all the light bouncing around a
// scene, one constant colour; with one tinted directional light it also shows how colours
// combine: lights add, surfaces multiply.
#include <vector>

#include "02_smooth_normals/vertex_normals.hpp"
#include "03_inverse_transpose/normal_matrix.hpp"
#include "04_ambient/light_uniforms.hpp"
#include "common/draw_objects.hpp"
#include "common/lesson.hpp"

namespace {

class Ambient final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("term", {"total", "ambient", "light"},
                       "total: ambient + directional light; ambient: the ambient term alone; "
                       "light: the light times the surface alone");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ = &shaders.program({"03_inverse_transpose/world_normals.vert", "ambient.frag", {}});
    for (const shadelab::SceneObject& object : scene.objects) {
      meshes_.emplace_back(lesson::with_normals(object.geometry));
      normal_matrices_.push_back(lesson::normal_matrix(object.model));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();
    program_->set("u_ambient_color", frame.scene.view.ambient);
    program_->set("u_term", term(frame.options));
    lesson::set_lights(*program_, frame.scene.view.lights);
    shadelab::draw_objects(*program_, frame, meshes_, [&](std::size_t i) {
      program_->set("u_normal_matrix", normal_matrices_[i]);
    });
  }

 private:
  static int term(const shadelab::Options& options) {
    if (options.is("term", "ambient")) return 1;
    return options.is("term", "light") ? 2 : 0;
  }

  const shadelab::ShaderProgram* program_ = nullptr;
  std::vector<shadelab::GpuMesh> meshes_;
  std::vector<glm::mat3> normal_matrices_;
};

}  // namespace

SHADELAB_LESSON(Ambient)
