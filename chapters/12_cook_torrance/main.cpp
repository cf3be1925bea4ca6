// Chapter 12: physically based shading. A surface is a field of tiny mirrors (microfacets) whose
// spread is the roughness; Cook and Torrance 1982's BRDF counts the facets that reflect the light
// towards the eye (D), the share each reflects (F) and the facets the others hide (G). Light
// intensities are radiance now, the sum is HDR, and a tone map brings it to the display.
#include "common/app/lesson.hpp"
#include "common/lighting/light_uniforms.hpp"

namespace {

class CookTorrance final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("brdf", {"cook_torrance", "blinn_phong"},
                       "cook_torrance: GGX D, Smith G, Schlick F and a Lambert diffuse; "
                       "blinn_phong: chapter 06's lobe at the same highlight size");
    options.add_choice("tone_map", {"reinhard", "clamp"},
                       "reinhard: x / (1 + x); clamp: no tone map, values above 1 clip");
    options.add_number("exposure", 1.0, 0.0, 64.0, "scales the radiance before the tone map");
  }

  // Materials are the chapter's, not the framework's: a view file's objects take these keys.
  void declare_object(shadelab::OptionSet& parameters) override {
    parameters.add_number("roughness", 0.5, 0.0, 1.0,
                          "microfacet spread: 0 a mirror (alpha clamped at 0.002), 1 fully matte");
    parameters.add_number("metallic", 0.0, 0.0, 1.0,
                          "0 a dielectric (F0 = 4%, a diffuse albedo), 1 a metal (F0 = albedo)");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ =
        &shaders.program({"03_inverse_transpose/world_normals.vert", "cook_torrance.frag", {}});
    objects_.load(scene);
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();  // the setters below act on the program in use
    program_->set("u_brdf", frame.options.is("brdf", "blinn_phong") ? 1 : 0);
    program_->set("u_tone_map", frame.options.is("tone_map", "clamp") ? 1 : 0);
    program_->set("u_exposure", frame.options.number("exposure"));
    // Chapter 07's ATTENUATION_RANGE: a light with a range fades to 0 there, others classically.
    program_->set("u_attenuation_mode", 0);
    objects_.draw(*program_, frame);  // u_roughness and u_metallic per object, as declared
  }

 private:
  const shadelab::ShaderProgram* program_ = nullptr;
  lesson::LitObjects objects_;
};

}  // namespace

SHADELAB_LESSON(CookTorrance)
