#include "bench/many_lights.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "common/lighting/light_uniforms.hpp"
#include "07_attenuation/attenuation.hpp"
#include "08_point_and_spot_lights/spot.hpp"
#include "09_light_structs/light_buffer.hpp"

namespace bench {

nlohmann::json many_lights_view(int grid, int lights, const std::string& attenuation) {
  const double spacing = 1.5;
  const double half = (grid - 1) * spacing / 2;
  nlohmann::json view = {
      {"camera", {{"position", {0, half * 1.9 + 2, half * 0.9 + 1}}, {"target", {0, 0, 0}}}},
      {"ambient", {0.02, 0.02, 0.03}},
      {"options", {{"attenuation", attenuation}}}};
  for (int i = 0; i < grid * grid; ++i) {
    view["objects"].push_back({{"position", {(i % grid) * spacing - half, 0, (i / grid) * spacing - half}},
                               {"scale", 0.55},
                               {"segments", 32},
                               {"color", {0.6 + 0.3 * ((i * 7) % 5) / 4.0, 0.7, 0.8}},
                               {"shininess", 24}});
  }
  // A deterministic scatter (golden-angle steps) over the grid, just above the spheres.
  for (int i = 0; i < lights; ++i) {
    const double u = std::fmod(i * 0.618034, 1.0);
    const double v = std::fmod(i * 0.754878 + 0.1, 1.0);
    nlohmann::json light = {{"type", i % 2 == 0 ? "point" : "spot"},
                            {"position", {(u - 0.5) * 2 * (half + 0.5), 0.9, (v - 0.5) * 2 * (half + 0.5)}},
                            {"range", 1.1 + 0.3 * std::fmod(i * 0.37, 1.0)},
                            {"quadratic", 6.0},
                            {"linear", 1.0},
                            {"color", {0.4 + 0.6 * u, 0.5, 0.4 + 0.6 * v}},
                            {"intensity", 0.6}};
    if (i % 2 == 1) light["direction"] = {std::cos(i * 2.1) * 0.6, -1.0, std::sin(i * 2.1) * 0.6};
    view["lights"].push_back(light);
  }
  return view;
}

namespace {

class ManyLights final : public shadelab::Lesson {
 public:
  ManyLights(LightPath path, const lesson::CullRule& rule) : path_(path), rule_(rule) {}

  void declare(shadelab::OptionSet& options) override {
    lesson::declare_attenuation_options(options);  // the options chapter 09 reads
  }
  void declare_object(shadelab::OptionSet& parameters) override {
    lesson::declare_attenuation_object(parameters);
  }
  void declare_light(shadelab::OptionSet& parameters) override {
    lesson::declare_spot_light(parameters);
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    shaders_ = &shaders;
    objects_.load(scene);
    buffer_ = std::make_unique<lesson::ObjectLightBuffer>();
    for (const shadelab::SceneObject& object : scene.objects) {
      bounds_.push_back(lesson::world_bounds(object));
    }
    rule_.range_attenuation = !scene.view.options.is("attenuation", "classic");
    const auto total = static_cast<int>(scene.view.lights.size());
    all_lights_ = &program(total);
    if (path_ == LightPath::naive) {  // one full list per object, sent once: no per-frame work
      lists_.assign(bounds_.size(), std::vector<std::uint32_t>(scene.view.lights.size()));
      for (auto& list : lists_) {
        for (std::size_t i = 0; i < list.size(); ++i) list[i] = static_cast<std::uint32_t>(i);
      }
      buffer_->upload(scene.view.lights, lists_, total);
    }
    if (path_ == LightPath::ideal) {
      const int longest = cull(scene.view.lights);
      ideal_ = &program(longest);
      buffer_->upload(scene.view.lights, lists_, longest);
    }
  }

  void draw(const shadelab::Frame& frame) override {
    const std::vector<shadelab::LightSpec>& lights = frame.scene.view.lights;
    const shadelab::ShaderProgram* used = ideal_;
    if (path_ == LightPath::naive) {
      used = all_lights_;
    } else if (path_ == LightPath::culled) {
      cull(lights);
      buffer_->upload(lights, lists_, static_cast<int>(lights.size()));
      used = all_lights_;
    } else if (path_ == LightPath::specialised) {
      const int longest = lesson::specialised_max_lights(static_cast<std::size_t>(cull(lights)));
      used = &program(longest);
      buffer_->upload(lights, lists_, longest);
    }
    used->bind_uniform_block("LightBlock", lesson::kLightBlockBinding);
    used->use();
    lesson::set_attenuation_options(*used, frame.options);
    objects_.draw_without_lights(*used, frame, [&](std::size_t i) { buffer_->bind(i); });
  }

 private:
  // Fills lists_; returns the longest list's length.
  int cull(const std::vector<shadelab::LightSpec>& lights) {
    lists_.clear();
    std::size_t longest = 1;
    for (const shadelab::BoundingSphere& bounds : bounds_) {
      lists_.push_back(lesson::lights_reaching(lights, bounds, rule_));
      longest = std::max(longest, lists_.back().size());
    }
    return static_cast<int>(longest);
  }

  const shadelab::ShaderProgram& program(int max_lights) {
    const shadelab::ShaderProgram*& found = programs_[max_lights];
    if (found == nullptr) {
      found = &shaders_->program({"03_inverse_transpose/world_normals.vert", "light_structs.frag",
                                  {"MAX_LIGHTS " + std::to_string(max_lights)}});
    }
    return *found;
  }

  LightPath path_;
  lesson::CullRule rule_;
  shadelab::ShaderLibrary* shaders_ = nullptr;
  lesson::LitObjects objects_;
  std::unique_ptr<lesson::ObjectLightBuffer> buffer_;
  std::vector<shadelab::BoundingSphere> bounds_;
  std::vector<std::vector<std::uint32_t>> lists_;
  std::map<int, const shadelab::ShaderProgram*> programs_;
  const shadelab::ShaderProgram* all_lights_ = nullptr;
  const shadelab::ShaderProgram* ideal_ = nullptr;
};

}  // namespace

std::unique_ptr<shadelab::Lesson> make_many_lights_lesson(LightPath path,
                                                          const lesson::CullRule& rule) {
  return std::make_unique<ManyLights>(path, rule);
}

}  // namespace bench
