// The chapter's bench suites (bench/suite.hpp), the many-lights comparison (issue 12): three
// layouts at 16 to 4096 lights, drawn by the chapter's methods (naive, per_object, tiled,
// clustered) and by two bench-only variants on the chapter's shader and buffers:
//   oracle       (suite many_lights) each pixel's list holds exactly the lights that reach the
//                reference's hit point of that pixel (lists built on the CPU, one per pixel):
//                the bound a list method can approach, not beat;
//   classic cut-off  (suite attenuation) per-object lists under the classic curve, which never
//                reaches 0, leaving out lights whose contribution stays below an epsilon (an
//                approximation whose error the bench measures).
// Both suites' rows belong to chapters 07 and 08 too, whose attenuation and spots they light with.
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "10_light_culling/bench_lists.hpp"
#include "10_light_culling/bench_scenes.hpp"
#include "10_light_culling/light_culling.hpp"
#include "10_light_culling/light_lists.hpp"
#include "10_light_culling/tile_bounds.hpp"
#include "bench/measure.hpp"
#include "common/app/lesson.hpp"
#include "common/app/lesson_registry.hpp"
#include "common/core/json.hpp"
#include "common/platform/render_target.hpp"
#include "reference/error_metrics.hpp"
#include "reference/reference_render.hpp"

namespace SHADELAB_BENCH_NAMESPACE {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What each scale of run measures (bench::Config::scale).
struct Settings {
  std::vector<int> light_counts;
  std::vector<Layout> layouts;
  int size = 256;
  int reference_max_lights = 256;  // the reference shades every light: slow beyond this
  int slow_max_lights = 1024;
  std::vector<std::string> methods = {"naive", "per_object", "tiled", "clustered", "oracle"};
  std::vector<float> cut_offs = {1e-1F, 1e-2F, 1e-3F, 1e-4F};
  int cut_off_size = 512;
};

Settings settings(const bench::Config& config) {
  Settings s;
  switch (config.scale) {
    case bench::Scale::smoke:
      s.light_counts = {16, 64};
      s.layouts = {Layout::objects, Layout::plane};
      s.size = 64;
      s.cut_off_size = 64;
      break;
    case bench::Scale::quick:
      s.light_counts = {256};
      s.layouts = {Layout::objects, Layout::plane};
      s.size = 512;
      s.methods = {"per_object", "tiled", "clustered", "oracle"};
      s.reference_max_lights = 0;
      s.cut_offs = {1e-2F};
      s.cut_off_size = 128;
      break;
    case bench::Scale::full:
      s.light_counts = {16, 64, 256, 1024, 4096};
      s.layouts = {Layout::objects, Layout::plane, Layout::room};
      s.size = 512;
      break;
  }
  return s;
}

// The chapter's view with one method, parsed as the chapter reads it.
shadelab::View method_view(const json& view, const std::string& method, const fs::path& file,
                           const shadelab::ViewSchema& schema) {
  json copy = view;
  if (!method.empty()) copy["options"]["method"] = method;
  return shadelab::parse_view(shadelab::json_text(copy, -1), file, schema);
}

void copy_metrics(bench::Result& r, const shadelab::reference::ErrorMetrics& metrics) {
  r.max_8bit = metrics.max_8bit;
  r.p99_8bit = metrics.p99_8bit;
  r.rmse_8bit = metrics.rmse_8bit;
}

// One layout at one light count: the chapter's four methods and the oracle, set up together and
// timed interleaved (time_interleaved), then each last frame against the reference (up to
// reference_max_lights; beyond, the reference's own cost, every light at every pixel in double,
// is too high) and against naive's image, bit for bit.
bench::Task many_lights_task(const bench::Suite& suite, Layout layout, int lights,
                             const std::vector<std::string>& methods, const Settings& settings,
                             const bench::Config& config) {
  const std::string name = std::string(layout_name(layout)) + "_" + std::to_string(lights);
  return {
      name, [=, &config] {
        const std::string& chapter_name = suite.chapter;
        const shadelab::ChapterInfo& chapter = shadelab::registered_chapter(chapter_name);
        const json view = many_lights_view(layout, lights, "range");
        const fs::path file = config.out / "views" / (suite.name + "_" + name + ".json");
        fs::create_directories(file.parent_path());
        std::ofstream(file) << shadelab::json_text(view);
        const int size = settings.size;
        const auto model = shadelab::reference::chapter_model(
            chapter_name, chapter.directory, shadelab::Pipeline(chapter_name).schema());
        // The oracle's hit points: the reference without lights (its shading is not needed).
        shadelab::View unlit = shadelab::load_view(file, model.schema);
        unlit.lights.clear();
        const auto hits = shadelab::reference::render_reference(unlit, model, size, size);

        std::vector<std::unique_ptr<shadelab::Pipeline>> drivers;
        for (const std::string& method : methods) {
          drivers.push_back(method == "oracle"
                                ? std::make_unique<shadelab::Pipeline>(oracle_lesson(hits), chapter)
                                : std::make_unique<shadelab::Pipeline>(chapter_name));
          drivers.back()->setup(
              method_view(view, method == "oracle" ? "" : method, file, drivers.back()->schema()));
        }
        std::vector<std::unique_ptr<shadelab::RenderTarget>> targets;
        std::vector<std::function<void()>> frames;
        for (std::size_t i = 0; i < drivers.size(); ++i) {
          targets.push_back(std::make_unique<shadelab::RenderTarget>(size, size));
          frames.emplace_back([&, i] { drivers[i]->render(*targets[i]); });
        }
        const double load_before = bench::load_average();
        const std::vector<bench::FrameTimes> times = bench::time_interleaved(frames, config.budget);
        const double load_after = bench::load_average();
        std::optional<shadelab::reference::ReferenceImage> reference;
        if (lights <= settings.reference_max_lights) {
          reference = shadelab::reference::render_reference(shadelab::load_view(file, model.schema),
                                                            model, size, size);
        }
        const shadelab::Image naive = targets[0]->read();
        std::vector<bench::Result> results;
        for (std::size_t i = 0; i < drivers.size(); ++i) {
          bench::Result r;
          r.suite = suite.name + "_" + layout_name(layout);
          r.variant = methods[i];
          r.chapter = chapter_name;
          r.width = size;
          r.height = size;
          r.lights = lights;
          r.time = times[i];
          r.load = (load_before + load_after) / 2.0;
          const shadelab::Image image = targets[i]->read();
          if (reference)
            copy_metrics(r, shadelab::reference::compare_to_reference(image, *reference, {true}));
          const bool identical = image.pixels.size() == naive.pixels.size() &&
                                 std::memcmp(image.pixels.data(), naive.pixels.data(),
                                             image.pixels.size() * sizeof(glm::vec4)) == 0;
          std::ostringstream note;
          note.precision(3);
          const double per_pixel = lights_per_pixel(drivers[i]->scene(), methods[i], hits);
          r.lights_per_pixel = per_pixel;
          if (methods[i] == "per_object" || methods[i] == "tiled" || methods[i] == "clustered") {
            const shadelab::Scene& scene = drivers[i]->scene();
            r.list_ms = bench::time_calls(
                            [&] {
                              (void)method_lists(scene, methods[i], {size, size});
                            },
                            config.budget)
                            .median_ms;
          }
          note << drivers[i]->scene().objects.size() << " objects; " << per_pixel
               << " lights evaluated per covered pixel"
               << (methods[0] != "naive" ? ""
                   : identical           ? "; bit-identical to naive"
                                         : "; differs from naive");
          r.note = note.str();
          results.push_back(r);
        }
        return results;
      }};
}

bench::Task cut_off_task(const bench::Suite& suite, const std::string& variant, float epsilon,
                         const std::string& attenuation, const Settings& settings,
                         const bench::Config& config) {
  return {variant, [=, &config] {
            const shadelab::ChapterInfo& chapter = shadelab::registered_chapter(suite.chapter);
            shadelab::Pipeline driver(
                object_lists_lesson(lesson::CullRule{attenuation == "range", epsilon}), chapter);
            const json view = many_lights_view(Layout::objects, 256, attenuation);
            std::string name = suite.name + "_" + variant;
            for (char& c : name) c = (c == ' ' || c == ',') ? '_' : c;
            bench::Result r = bench::measure(driver, view, name, suite.chapter,
                                             settings.cut_off_size, settings.cut_off_size, config);
            r.suite = suite.name;
            r.variant = variant;
            r.lights = 256;
            r.load = bench::load_average();
            r.note = "64 spheres, 256 lights, per-object lists";
            return std::vector<bench::Result>{r};
          }};
}

std::vector<bench::Task> many_lights(const bench::Suite& suite, const bench::Config& config) {
  const Settings s = settings(config);
  std::vector<bench::Task> tasks;
  for (const Layout layout : s.layouts) {
    for (const int lights : s.light_counts) {
      // Every light at every pixel of a 512x512 frame costs seconds from 1024 lights on (tens of
      // seconds at 4096): naive stops at slow_max_lights, and so does per_object where one
      // object fills the image (it is naive there).
      std::vector<std::string> methods;
      for (const std::string& method : s.methods) {
        const bool slow =
            method == "naive" || (method == "per_object" && layout != Layout::objects);
        if (!slow || lights <= s.slow_max_lights) methods.push_back(method);
      }
      tasks.push_back(many_lights_task(suite, layout, lights, methods, s, config));
    }
  }
  return tasks;
}

// Classic attenuation never reaches 0: per-object lists with a cut-off epsilon trade error for
// time (layout a, 256 lights).
std::vector<bench::Task> attenuation(const bench::Suite& suite, const bench::Config& config) {
  const Settings s = settings(config);
  std::vector<bench::Task> tasks;
  tasks.push_back(cut_off_task(suite, "classic, no cut-off", 0.0F, "classic", s, config));
  for (const float epsilon : s.cut_offs) {
    std::ostringstream label;
    label << "classic, cut-off " << epsilon;
    tasks.push_back(cut_off_task(suite, label.str(), epsilon, "classic", s, config));
  }
  tasks.push_back(cut_off_task(suite, "range (exact cut-off)", 0.0F, "range", s, config));
  return tasks;
}

}  // namespace

SHADELAB_BENCH_SUITE("many_lights", many_lights, "07_attenuation", "08_point_and_spot_lights")
SHADELAB_BENCH_SUITE("attenuation", attenuation, "07_attenuation", "08_point_and_spot_lights")

}  // namespace SHADELAB_BENCH_NAMESPACE
