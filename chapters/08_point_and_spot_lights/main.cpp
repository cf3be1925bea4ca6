// Chapter 08: point and spot lights. Several lights of all three types, each one's (diffuse +
// specular) scaled by its attenuation and, for a spot, by its cone, all summed over ambient.
#include <vector>

#include "02_smooth_normals/vertex_normals.hpp"
#include "03_inverse_transpose/normal_matrix.hpp"
#include "04_ambient/light_uniforms.hpp"
#include "common/draw_objects.hpp"
#include "common/lesson.hpp"

namespace {

class PointAndSpotLights final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("attenuation", {"range", "classic"}, "chapter 07's curve choice");
    options.add_choice("specular", {"phong", "blinn_phong"}, "chapter 06's specular model");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ = &shaders.program({"03_inverse_transpose/world_normals.vert", "spot.frag", {}});
    for (const shadelab::SceneObject& object : scene.objects) {
      meshes_.emplace_back(lesson::with_normals(object.geometry));
      normal_matrices_.push_back(lesson::normal_matrix(object.model));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();
    program_->set("u_ambient_color", frame.scene.view.ambient);
    program_->set("u_attenuation_mode", frame.options.is("attenuation", "classic") ? 1 : 0);
    program_->set("u_specular_model", frame.options.is("specular", "blinn_phong") ? 1 : 0);
    program_->set("u_blinn_exponent_scale", 4.0F);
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

SHADELAB_LESSON(PointAndSpotLights)
