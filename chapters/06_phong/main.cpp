// Chapter 06: specular highlights. Unlike diffuse light, a highlight depends on where the camera
// is: it is the light source's mirror image, blurred by the shininess exponent. Phong compares
// the reflected light with the view direction; Blinn-Phong compares the normal with the half
// vector, which needs about 4x the exponent for the same highlight (see specular.glsl).
#include <vector>

#include "02_smooth_normals/vertex_normals.hpp"
#include "03_inverse_transpose/normal_matrix.hpp"
#include "04_ambient/light_uniforms.hpp"
#include "common/draw_objects.hpp"
#include "common/lesson.hpp"

namespace {

class Phong final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("specular", {"phong", "blinn_phong"},
                       "phong: (R.V)^shininess; blinn_phong: (N.H)^shininess'");
    options.add_choice("blinn_exponent", {"matched", "same"},
                       "matched: Blinn-Phong uses 4 x shininess, a highlight like Phong's; "
                       "same: the object's shininess as is (a wider highlight)");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ = &shaders.program({"03_inverse_transpose/world_normals.vert", "phong.frag", {}});
    for (const shadelab::SceneObject& object : scene.objects) {
      meshes_.emplace_back(lesson::with_normals(object.geometry));
      normal_matrices_.push_back(lesson::normal_matrix(object.model));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();
    program_->set("u_ambient_color", frame.scene.view.ambient);
    program_->set("u_specular_model", frame.options.is("specular", "blinn_phong") ? 1 : 0);
    program_->set("u_blinn_exponent_scale",
                  frame.options.is("blinn_exponent", "matched") ? 4.0F : 1.0F);
    lesson::set_lights(*program_, frame.scene.view.lights);
    shadelab::draw_objects(*program_, frame, meshes_, [&](std::size_t i) {
      program_->set("u_normal_matrix", normal_matrices_[i]);
    });
  }

 private:
  const shadelab::ShaderProgram* program_ = nullptr;
  std::vector<shadelab::GpuMesh> meshes_;
  std::vector<glm::mat3> normal_matrices_;
};

}  // namespace

SHADELAB_LESSON(Phong)
