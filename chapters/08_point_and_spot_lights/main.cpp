// Chapter 08: point and spot lights. Several lights of all three types, each one's (diffuse +
// specular) scaled by its attenuation and, for a spot, by its cone, all summed over ambient.
#include <vector>

#include "04_ambient/light_uniforms.hpp"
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
    objects_.load(scene);
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();  // the setters below act on the program in use
    program_->set("u_attenuation_mode", frame.options.is("attenuation", "classic") ? 1 : 0);
    program_->set("u_specular_model", frame.options.is("specular", "blinn_phong") ? 1 : 0);
    program_->set("u_blinn_exponent_scale", 4.0F);
    objects_.draw(*program_, frame);
  }

 private:
  const shadelab::ShaderProgram* program_ = nullptr;
  lesson::LitObjects objects_;
};

}  // namespace

SHADELAB_LESSON(PointAndSpotLights)
