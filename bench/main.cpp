// shadelab_bench: times each technique variant the chapters teach and measures its error against
// the double-precision reference (reference/) in the same run; writes bench.csv and
// bench.svg (time against error, one point per variant). Every chapter renders in-process through
// common/app/pipeline.hpp, so a frame time is a frame time, not a process start.
//   shadelab_bench [CHAPTER...] [--quick | --smoke] [--out DIR]
#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>

#include "03_inverse_transpose/normal_matrix.hpp"
#include "bench/cook_torrance.hpp"
#include "bench/frame_timer.hpp"
#include "bench/machine.hpp"
#include "bench/many_lights.hpp"
#include "bench/report.hpp"
#include "bench/texture_filtering.hpp"
#include "common/platform/context.hpp"
#include "common/core/error.hpp"
#include "common/app/lesson_registry.hpp"
#include "common/app/pipeline.hpp"
#include "reference/error_metrics.hpp"
#include "reference/reference_render.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace bench;

namespace {

struct Config {
  std::vector<int> sizes;
  std::vector<int> segments;
  int grid = 8;
  int lights = 256;
  int many_size = 256;
  FrameBudget budget;
  fs::path out;
};

struct Task {
  std::string chapter;  // for the CHAPTER filter
  std::string label;
  std::function<Result()> run;
};

// Renders `view` with `driver` at w x h, times it, and compares the last frame with the
// reference for `reference_chapter`. The view is written to DIR/views/NAME.json first: the
// reference reads it from there, and a person can re-render any point with the chapter itself.
Result measure(shadelab::Pipeline& driver, const json& view, const std::string& name,
               const std::string& reference_chapter, int width, int height, const Config& config,
               const fs::path& shaders = {}) {
  const fs::path file = config.out / "views" / (name + ".json");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << view.dump(2);
  driver.setup(shadelab::load_view(file, driver.schema()), shaders);
  const shadelab::RenderTarget target(width, height);
  Result result;
  result.chapter = reference_chapter;
  result.width = width;
  result.height = height;
  result.time = time_frames([&] { driver.render(target); }, config.budget);
  const shadelab::Image image = target.read();
  const shadelab::ChapterInfo& chapter = shadelab::registered_chapter(reference_chapter);
  const auto model = shadelab::reference::chapter_model(reference_chapter, chapter.directory,
                                                        driver.schema());
  const auto reference = shadelab::reference::render_reference(
      shadelab::load_view(file, model.schema), model, width, height);
  // Approximate options (per-vertex, flat, mat3(model)) are what is being measured here.
  const auto metrics = shadelab::reference::compare_to_reference(image, reference, {true});
  result.max_8bit = metrics.max_8bit;
  result.p99_8bit = metrics.p99_8bit;
  result.rmse_8bit = metrics.rmse_8bit;
  return result;
}

json one_sphere(int segments, const json& options, const json& scale = 1.0) {
  return {{"camera", {{"position", {0, 0.5, 3.2}}, {"target", {0, 0, 0}}}},
          {"ambient", {0.05, 0.05, 0.05}},
          {"objects",
           {{{"mesh", "sphere"}, {"segments", segments}, {"scale", scale},
             {"rotation", {0, 0, 30}}, {"color", {0.8, 0.6, 0.4}}}}},
          {"lights",
           {{{"type", "point"}, {"position", {1.5, 1.5, 2.0}}, {"intensity", 1.2}},
            {{"type", "directional"}, {"direction", {-0.3, -0.5, -1}}, {"intensity", 0.4}}}},
          {"options", options}};
}

Task chapter_task(const std::string& suite, const std::string& chapter, const std::string& variant,
                  const json& view, int segments, int size, const Config& config) {
  const std::string label = variant + " " + std::to_string(segments) + "seg " +
                            std::to_string(size) + "px";
  return {chapter, suite + ": " + label, [=, &config] {
            shadelab::Pipeline driver(chapter);
            std::string name = suite + "_" + label;
            for (char& c : name) c = (c == ' ') ? '_' : c;
            Result r = measure(driver, view, name, chapter, size, size, config);
            r.suite = suite;
            r.variant = label;
            r.segments = segments;
            return r;
          }};
}

Task many_lights_task(const std::string& suite, const std::string& variant, LightPath path,
                      const std::string& attenuation, float epsilon, const Config& config) {
  return {"09_light_structs", suite + ": " + variant, [=, &config] {
            const auto& chapter = shadelab::registered_chapter("09_light_structs");
            shadelab::Pipeline driver(make_many_lights_lesson(path, {true, epsilon}), chapter);
            const json view = many_lights_view(config.grid, config.lights, attenuation);
            Result r = measure(driver, view, suite + "_" + variant, "09_light_structs",
                               config.many_size, config.many_size, config);
            r.suite = suite;
            r.variant = variant;
            r.note = std::to_string(config.grid * config.grid) + " spheres, " +
                     std::to_string(config.lights) + " lights";
            return r;
          }};
}

// Chapter 12's grid with one factor of its BRDF replaced by a constant (bench/cook_torrance.hpp).
Task brdf_term_task(const ShaderVariant& variant, int size, const Config& config) {
  return {"12_cook_torrance", "brdf_terms: " + variant.label, [=, &config] {
            shadelab::Pipeline driver("12_cook_torrance");
            Result r = measure(driver, cook_torrance_view("cook_torrance"),
                               "brdf_terms_" + variant.folder.filename().string(),
                               "12_cook_torrance", size, size, config, variant.folder);
            r.suite = "brdf_terms";
            r.variant = variant.label;
            return r;
          }};
}

// The three forms of chapter 03's normal matrix, timed on the CPU (it is computed once per object,
// not per pixel), with the largest angle between the normal it gives and the double-precision
// inverse-transpose's, over random unit normals.
Task normal_matrix_task(const std::string& form, bool uniform, const Config& config) {
  const std::string label = form + (uniform ? " uniform" : " non-uniform") + " scale";
  return {"03_inverse_transpose", "normal_matrix: " + label, [=, &config] {
            const glm::vec3 scale = uniform ? glm::vec3(1.7F) : glm::vec3(1.3F, 0.35F, 1.0F);
            const glm::mat4 model = glm::scale(
                glm::rotate(glm::mat4(1.0F), 0.7F, glm::normalize(glm::vec3(1, 2, 3))), scale);
            glm::mat3 result(1.0F);
            const auto compute = [&](const glm::mat4& m) {
              if (form == "model") return glm::mat3(m);
              if (form == "cofactor") return lesson::cofactor(glm::mat3(m));
              return lesson::normal_matrix(m);
            };
            volatile float sink = 0.0F;  // keeps the loop from being optimised away
            constexpr int kCalls = 10000;
            Result r;
            r.time = time_calls(
                [&] {
                  for (int i = 0; i < kCalls; ++i) {
                    result = compute(model);
                    sink = sink + result[0][0];
                  }
                },
                config.budget);
            // Per call, in ms like every other row (the CSV's note says ns).
            for (double* t : {&r.time.median_ms, &r.time.p10_ms, &r.time.p90_ms}) *t /= kCalls;
            const glm::dmat3 exact = glm::inverseTranspose(glm::dmat3(glm::dmat4(model)));
            std::mt19937 random(7);
            std::normal_distribution<double> gauss;
            double worst = 0.0;
            for (int i = 0; i < 2000; ++i) {
              const glm::dvec3 n = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
              const glm::dvec3 want = glm::normalize(exact * n);
              const glm::dvec3 got = glm::normalize(glm::dvec3(result * glm::vec3(n)));
              worst = std::max(worst, std::acos(std::clamp(glm::dot(want, got), -1.0, 1.0)));
            }
            r.suite = "normal_matrix";
            r.variant = label;
            r.chapter = "03_inverse_transpose";
            r.note = std::to_string(r.time.median_ms * 1e6) + " ns per matrix; worst normal " +
                     std::to_string(worst * 180.0 / M_PI) + " degrees off";
            return r;
          }};
}

std::vector<Task> all_tasks(const Config& config) {
  std::vector<Task> tasks;
  for (const int size : config.sizes) {
    for (const int segments : config.segments) {
      for (const char* lighting : {"per_pixel", "per_vertex"}) {
        tasks.push_back(chapter_task("lighting", "05_lambert", lighting,
                                     one_sphere(segments, {{"lighting", lighting}}), segments,
                                     size, config));
      }
    }
  }
  const int size = config.sizes.back();
  for (const int segments : {config.segments.front(), config.segments.back()}) {
    for (const char* normals : {"smooth", "flat"}) {
      tasks.push_back(chapter_task("normals", "02_smooth_normals", normals,
                                   one_sphere(segments, {{"normals", normals}}), segments, size,
                                   config));
    }
  }
  for (const char* specular : {"phong", "blinn_phong"}) {
    tasks.push_back(chapter_task("specular", "06_phong", specular,
                                 one_sphere(64, {{"specular", specular}}), 64, size, config));
  }
  for (const char* matrix : {"inverse_transpose", "model"}) {
    tasks.push_back(chapter_task("normal_matrix_image", "03_inverse_transpose",
                                 std::string(matrix) + " non-uniform",
                                 one_sphere(64, {{"normal_matrix", matrix}}, {1.3, 0.35, 1.0}), 64,
                                 size, config));
  }
  for (const bool uniform : {true, false}) {
    for (const char* form : {"model", "inverse_transpose", "cofactor"}) {
      tasks.push_back(normal_matrix_task(form, uniform, config));
    }
  }
  for (const char* brdf : {"blinn_phong", "cook_torrance"}) {
    tasks.push_back(
        chapter_task("brdf", "12_cook_torrance", brdf, cook_torrance_view(brdf), 48, size, config));
  }
  const auto& chapter_12 = shadelab::registered_chapter("12_cook_torrance");
  for (const ShaderVariant& variant :
       brdf_term_variants(chapter_12.directory, config.out / "brdf_terms")) {
    tasks.push_back(brdf_term_task(variant, size, config));
  }
  tasks.push_back(many_lights_task("many_lights", "naive", LightPath::naive, "range", 0, config));
  tasks.push_back(many_lights_task("many_lights", "culled", LightPath::culled, "range", 0, config));
  tasks.push_back(many_lights_task("many_lights", "culled+specialised", LightPath::specialised,
                                   "range", 0, config));
  tasks.push_back(many_lights_task("many_lights", "ideal", LightPath::ideal, "range", 0, config));
  tasks.push_back(many_lights_task("attenuation", "classic, no cut-off", LightPath::naive,
                                   "classic", 0, config));
  for (const float epsilon : {1e-1F, 1e-2F, 1e-3F, 1e-4F}) {
    std::ostringstream label;
    label << "classic, cut-off " << epsilon;
    tasks.push_back(many_lights_task("attenuation", label.str(), LightPath::specialised, "classic",
                                     epsilon, config));
  }
  tasks.push_back(many_lights_task("attenuation", "range (exact cut-off)", LightPath::specialised,
                                   "range", 0, config));
  for (const char* filter : {"nearest", "linear", "trilinear"}) {
    tasks.push_back({"11_textures_and_gamma", std::string("texture_filter: ") + filter,
                     [=, &config] {
                       return texture_filter_result(filter, size, config.budget, config.out);
                     }});
  }
  return tasks;
}

bool selected(const std::string& chapter, const std::vector<std::string>& wanted) {
  if (wanted.empty()) return true;
  for (const std::string& w : wanted) {
    const std::string padded = w.size() == 1 ? "0" + w : w;
    if (chapter.rfind(padded, 0) == 0 || chapter.find(w) != std::string::npos) return true;
    // Chapters 07 and 08 teach attenuation and spots: the many-lights rows belong to them too.
    if ((padded == "07" || padded == "08") && chapter == "09_light_structs") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Times the chapters' technique variants and measures their error");
  std::vector<std::string> chapters;
  bool quick = false;
  bool smoke = false;
  std::string out = "build/bench";
  app.add_option("chapters", chapters, "only these chapters (05, 5 or 05_lambert)");
  app.add_flag("--quick", quick, "fewer sizes and frames (under a minute)");
  app.add_flag("--smoke", smoke, "one frame per variant at small sizes (for the tests)");
  app.add_option("--out", out, "where bench.csv, bench.svg and the views go");
  CLI11_PARSE(app, argc, argv);
  try {
    Config config;
    config.out = out;
    if (smoke) {
      config.sizes = {64};
      config.segments = {8, 32};
      config.grid = 4;
      config.lights = 64;
      config.many_size = 64;
      config.budget = {0, 1, 1, 0.0};
    } else if (quick) {
      config.sizes = {128, 256};
      config.segments = {8, 16, 32, 64, 128, 256};
      config.budget = {2, 5, 40, 0.25};
    } else {
      config.sizes = {128, 256, 512};
      config.segments = {8, 16, 32, 64, 128, 256};
      config.many_size = 512;
      config.budget = {5, 20, 300, 2.0};
    }
    const auto context = shadelab::make_offscreen_context(shadelab::Backend::automatic);
    const Machine machine{gl_renderer(), cpu_model()};
    std::vector<Task> tasks;
    for (Task& task : all_tasks(config)) {
      if (selected(task.chapter, chapters)) tasks.push_back(std::move(task));
    }
    std::vector<Result> results;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      std::cerr << "\rbench [" << i + 1 << "/" << tasks.size() << "] " << tasks[i].label
                << "\033[K" << std::flush;
      results.push_back(tasks[i].run());
    }
    std::cerr << "\n";
    write_csv(results, machine, fs::path(out) / "bench.csv");
    write_svg(results, machine, fs::path(out) / "bench.svg");
    std::cout << "machine: " << machine.renderer << "; " << machine.cpu << "\n";
    for (const Result& r : results) {
      std::printf("%-20s %-36s %10.4f ms [%.4f, %.4f]  max %6.1f  rmse %7.3f\n", r.suite.c_str(),
                  r.variant.c_str(), r.time.median_ms, r.time.p10_ms, r.time.p90_ms, r.max_8bit,
                  r.rmse_8bit);
    }
    std::cout << "wrote " << (fs::path(out) / "bench.csv").string() << " and "
              << (fs::path(out) / "bench.svg").string() << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "\nshadelab_bench: " << error.what() << "\n";
    return 1;
  }
}
