#include "10_light_culling/bench_lists.hpp"

#include <memory>
#include <utility>
#include <vector>

#include "04_ambient/light_uniforms.hpp"
#include "07_attenuation/attenuation.hpp"
#include "08_point_and_spot_lights/spot.hpp"
#include "10_light_culling/light_lists.hpp"
#include "10_light_culling/tile_bounds.hpp"

namespace SHADELAB_BENCH_NAMESPACE {
namespace {

// The chapter's shader and buffers with lists this lesson builds itself.
class ListedLights : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    lesson::declare_attenuation_options(options);  // the options chapter 10's shader reads
  }
  void declare_object(shadelab::OptionSet& parameters) override {
    lesson::declare_attenuation_object(parameters);
  }
  void declare_light(shadelab::OptionSet& parameters) override {
    lesson::declare_spot_light(parameters);
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    objects_.load(scene);
    buffers_ = std::make_unique<lesson::LightListBuffers>();
    shaders_ = &shaders;
    lesson::culling_program(shaders, scene.view.options, scene.view.lights);  // before timing
    for (const shadelab::SceneObject& object : scene.objects) {
      bounds_.push_back(lesson::world_bounds(object));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    if (lists_.cells.empty()) lists_ = build(frame);  // once: nothing per frame
    const shadelab::ShaderProgram& program =
        lesson::culling_program(*shaders_, frame.options, frame.scene.view.lights);
    buffers_->upload(frame.scene.view.lights, lists_);
    buffers_->bind(program);
    lesson::set_attenuation_options(program, frame.options);
    program.set("u_slice_count", per_pixel_ ? 1 : 0);
    program.set("u_tile_size", 1);
    program.set("u_tiles_x", frame.size.x);
    program.set("u_tiles_y", frame.size.y);
    objects_.draw_without_lights(program, frame, [&](std::size_t object) {
      if (per_pixel_) return;
      program.set("u_list_offset", lists_.cells.at(object).x);
      program.set("u_list_count", lists_.cells.at(object).y);
    });
  }

 protected:
  virtual lesson::LightLists build(const shadelab::Frame& frame) = 0;

  bool per_pixel_ = false;
  std::vector<shadelab::BoundingSphere> bounds_;

 private:
  lesson::LitObjects objects_;
  std::unique_ptr<lesson::LightListBuffers> buffers_;
  shadelab::ShaderLibrary* shaders_ = nullptr;
  lesson::LightLists lists_;
};

// Per-pixel exact lists from the reference's hit points, for the oracle.
class Oracle final : public ListedLights {
 public:
  explicit Oracle(shadelab::reference::ReferenceImage reference)
      : reference_(std::move(reference)) {
    per_pixel_ = true;
  }

 private:
  // Each pixel's list: the lights whose exact contribution at the reference's hit point may be
  // non-zero (light_reaches on a sphere of 1% of the distance to the eye, for the difference
  // between the exact surface and its tessellation). Candidates come from 16-pixel tile lists,
  // which hold every light that reaches a pixel of the tile.
  lesson::LightLists build(const shadelab::Frame& frame) override {
    const std::vector<shadelab::LightSpec>& lights = frame.scene.view.lights;
    const lesson::CullRule rule{!frame.options.is("attenuation", "classic")};
    const lesson::TileGrid grid = lesson::make_tile_grid(frame.size, 16, frame.projection,
                                                         frame.scene.view.camera.near_plane);
    const lesson::LightLists tiles =
        lesson::grid_lists(lights, frame.view, grid, lesson::make_depth_slices(1, 1, 2), rule);
    lesson::LightLists lists;
    const int width = frame.size.x;
    const int height = frame.size.y;
    lists.cells.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    double total = 0.0;
    for (int row = 0; row < height; ++row) {  // rows bottom up, as gl_FragCoord counts them
      for (int x = 0; x < width; ++x) {
        const std::size_t cell = static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                                 static_cast<std::size_t>(x);
        lists.cells[cell] = {static_cast<int>(lists.indices.size()), 0};
        const std::size_t pixel = reference_.index(x, height - 1 - row);
        if (reference_.coverage[pixel] == shadelab::reference::Coverage::background) continue;
        const glm::vec3 hit(reference_.position[pixel]);
        const float slack = 0.01F * glm::length(hit - frame.camera_position) + 1e-3F;
        const glm::ivec2 tile = glm::ivec2(x, row) / 16;
        const glm::ivec2 candidates =
            tiles.cells[static_cast<std::size_t>(tile.y * grid.count.x + tile.x)];
        for (int k = 0; k < candidates.y; ++k) {
          const std::int32_t light = tiles.indices[static_cast<std::size_t>(candidates.x + k)];
          if (lesson::light_reaches(lights[static_cast<std::size_t>(light)], {hit, slack}, rule)) {
            lists.indices.push_back(light);
            ++lists.cells[cell].y;
          }
        }
        total += lists.cells[cell].y;
      }
    }
    lists.mean_length = total / static_cast<double>(lists.cells.size());
    return lists;
  }

  shadelab::reference::ReferenceImage reference_;
};

// Per-object lists with a rule of its own (the classic cut-off rows).
class ObjectLists final : public ListedLights {
 public:
  explicit ObjectLists(const lesson::CullRule& rule) : rule_(rule) {}

 private:
  lesson::LightLists build(const shadelab::Frame& frame) override {
    return lesson::object_lists(frame.scene.view.lights, bounds_, rule_);
  }

  lesson::CullRule rule_;
};

}  // namespace

MethodLists method_lists(const shadelab::Scene& scene, const std::string& method, glm::ivec2 size) {
  const shadelab::Camera& camera = scene.view.camera;
  const std::vector<shadelab::LightSpec>& lights = scene.view.lights;
  const lesson::CullRule rule{!scene.view.options.is("attenuation", "classic")};
  MethodLists built;
  built.grid = lesson::make_tile_grid(size, 16, camera.projection(1.0F), camera.near_plane);
  built.depth = lesson::make_depth_slices(method == "clustered" ? 16 : 1, camera.near_plane,
                                          camera.far_plane);
  std::vector<shadelab::BoundingSphere> bounds;
  for (const shadelab::SceneObject& object : scene.objects)
    bounds.push_back(lesson::world_bounds(object));
  built.lists = method == "naive"        ? lesson::single_list(lights.size())
                : method == "per_object" ? lesson::object_lists(lights, bounds, rule)
                                         : lesson::grid_lists(lights, camera.view(), built.grid,
                                                              built.depth, rule, bounds);
  return built;
}

double lights_per_pixel(const shadelab::Scene& scene, const std::string& method,
                        const shadelab::reference::ReferenceImage& hits) {
  const shadelab::Camera& camera = scene.view.camera;
  const std::vector<shadelab::LightSpec>& lights = scene.view.lights;
  const lesson::CullRule rule{!scene.view.options.is("attenuation", "classic")};
  const glm::ivec2 size(hits.width, hits.height);
  const MethodLists built = method_lists(scene, method, size);
  const lesson::TileGrid& grid = built.grid;
  const lesson::DepthSlices& depth = built.depth;
  const lesson::LightLists& lists = built.lists;
  const int tile_size = grid.tile_size;
  const glm::vec3 forward = glm::normalize(camera.target - camera.position);
  double total = 0.0;
  long covered = 0;
  for (int y = 0; y < size.y; ++y) {
    for (int x = 0; x < size.x; ++x) {
      const std::size_t i = hits.index(x, y);
      if (hits.coverage[i] == shadelab::reference::Coverage::background) continue;
      ++covered;
      const glm::vec3 hit(hits.position[i]);
      if (method == "naive") {
        total += static_cast<double>(lights.size());
        continue;
      }
      if (method == "per_object") {
        total += lists.cells.at(static_cast<std::size_t>(hits.part[i] / 64)).y;
        continue;
      }
      const glm::ivec2 tile = glm::ivec2(x, size.y - 1 - y) / tile_size;
      const int slice = lesson::slice_of(glm::dot(hit - camera.position, forward), depth);
      const glm::ivec2 cell = lists.cells.at(
          static_cast<std::size_t>((slice * grid.count.y + tile.y) * grid.count.x + tile.x));
      if (method != "oracle") {
        total += cell.y;
        continue;
      }
      const float slack = 0.01F * glm::length(hit - camera.position) + 1e-3F;  // as the oracle's
      for (int k = 0; k < cell.y; ++k) {
        const std::int32_t light = lists.indices[static_cast<std::size_t>(cell.x + k)];
        total += lesson::light_reaches(lights[static_cast<std::size_t>(light)], {hit, slack}, rule);
      }
    }
  }
  return covered > 0 ? total / static_cast<double>(covered) : 0.0;
}

std::unique_ptr<shadelab::Lesson> oracle_lesson(shadelab::reference::ReferenceImage hits) {
  return std::make_unique<Oracle>(std::move(hits));
}

std::unique_ptr<shadelab::Lesson> object_lists_lesson(const lesson::CullRule& rule) {
  return std::make_unique<ObjectLists>(rule);
}

}  // namespace SHADELAB_BENCH_NAMESPACE
