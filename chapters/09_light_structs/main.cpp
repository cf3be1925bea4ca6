// Chapter 09: light structs. Chapter 08's lighting, unchanged, but every light is one Light
// struct (the same for all three types, `type` says which) in an array in a std140 uniform
// buffer, sent with one upload instead of ten uniforms per light. See light_buffer.hpp for why
// one uniform per field (dirLight1Color, dirLight1Intensity, ...) does not scale, and
// light_block.glsl for the std140 layout.
//
// Option "culling" (on by default): each object gets its own block with only the lights that
// reach it (light_culling.hpp), and a program compiled for at most that many lights. The image is
// the same to the bit; "off" is the plain lesson above, every light for every pixel.
#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/lighting/light_uniforms.hpp"
#include "07_attenuation/attenuation.hpp"
#include "08_point_and_spot_lights/spot.hpp"
#include "09_light_structs/light_buffer.hpp"
#include "09_light_structs/light_culling.hpp"
#include "common/app/lesson.hpp"

namespace {

class LightStructs final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    lesson::declare_attenuation_options(options);  // chapter 07's, unchanged
    options.add_choice("culling", {"on", "off"},
                       "on: each object is drawn with only the lights that reach it (the same "
                       "image, faster); off: every light for every pixel");
  }

  void declare_object(shadelab::OptionSet& parameters) override {
    lesson::declare_attenuation_object(parameters);
  }
  void declare_light(shadelab::OptionSet& parameters) override {
    lesson::declare_spot_light(parameters);  // chapter 08's, unchanged
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ =
        &shaders.program({"03_inverse_transpose/world_normals.vert", "light_structs.frag", {}});
    objects_.load(scene);
    lights_ = std::make_unique<lesson::LightBuffer>();  // needs the GL context setup() brings
    shaders_ = &shaders;
    object_lights_ = std::make_unique<lesson::ObjectLightBuffer>();
    for (const shadelab::SceneObject& object : scene.objects) {
      bounds_.push_back(lesson::world_bounds(object));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    if (frame.options.is("culling", "on")) {
      draw_culled(frame);
      return;
    }
    // [bind-block]
    // Re-sent only when the lights changed; bound to the block's binding point every draw, since
    // a reloaded program starts again with its block unbound.
    lights_->upload(frame.scene.view.lights);
    program_->bind_uniform_block("LightBlock", lesson::kLightBlockBinding);
    // [bind-block]
    program_->use();  // the setters below act on the program in use
    lesson::set_attenuation_options(*program_, frame.options);
    objects_.draw_without_lights(*program_, frame);
  }

 private:
  // [draw-culled]
  void draw_culled(const shadelab::Frame& frame) {
    const std::vector<shadelab::LightSpec>& lights = frame.scene.view.lights;
    const lesson::CullRule rule{!frame.options.is("attenuation", "classic")};
    // The lists change only when a light (moved in the window) or the curve does: not per frame.
    if (lists_.empty() || lights != listed_lights_ || rule.range_attenuation != listed_range_) {
      lists_.clear();
      for (const shadelab::BoundingSphere& bounds : bounds_) {
        lists_.push_back(lesson::lights_reaching(lights, bounds, rule));
      }
      listed_lights_ = lights;
      listed_range_ = rule.range_attenuation;
    }
    const std::vector<std::vector<std::uint32_t>>& lists = lists_;
    std::size_t longest = 0;
    for (const std::vector<std::uint32_t>& list : lists) longest = std::max(longest, list.size());
    const int max_lights = lesson::specialised_max_lights(longest);
    const shadelab::ShaderProgram& program = specialised(max_lights, types_present(lights));
    object_lights_->upload(lights, lists, max_lights);  // re-sent only when the lights change
    program.bind_uniform_block("LightBlock", lesson::kLightBlockBinding);
    program.use();
    lesson::set_attenuation_options(program, frame.options);
    objects_.draw_without_lights(program, frame,
                                 [&](std::size_t object) { object_lights_->bind(object); });
  }
  // [draw-culled]

  // One bit per light type the scene has (LIGHT_TYPES_PRESENT in common/shaders/light_type.h).
  static int types_present(const std::vector<shadelab::LightSpec>& lights) {
    int mask = 0;
    for (const shadelab::LightSpec& light : lights) mask |= 1 << static_cast<int>(light.type);
    return mask;
  }

  // The program for at most `max_lights` lights per object and only the light types present,
  // compiled on first use and cached: a branch for an absent type folds away at compile time.
  const shadelab::ShaderProgram& specialised(int max_lights, int types) {
    const shadelab::ShaderProgram*& program = specialised_[{max_lights, types}];
    if (program == nullptr) {
      program = &shaders_->program({"03_inverse_transpose/world_normals.vert",
                                    "light_structs.frag",
                                    {"MAX_LIGHTS " + std::to_string(max_lights),
                                     "LIGHT_TYPES_PRESENT " + std::to_string(types)}});
    }
    return *program;
  }

  const shadelab::ShaderProgram* program_ = nullptr;
  lesson::LitObjects objects_;
  std::unique_ptr<lesson::LightBuffer> lights_;
  shadelab::ShaderLibrary* shaders_ = nullptr;
  std::unique_ptr<lesson::ObjectLightBuffer> object_lights_;
  std::vector<shadelab::BoundingSphere> bounds_;
  std::vector<std::vector<std::uint32_t>> lists_;   // per object: the lights that reach it
  std::vector<shadelab::LightSpec> listed_lights_;  // what lists_ was computed for
  bool listed_range_ = true;
  std::map<std::pair<int, int>, const shadelab::ShaderProgram*> specialised_;
};

}  // namespace

SHADELAB_LESSON(LightStructs)
