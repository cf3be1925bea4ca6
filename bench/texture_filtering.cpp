#include "bench/texture_filtering.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "common/app/pipeline.hpp"
#include "common/core/image.hpp"
#include "common/core/json.hpp"
#include "common/platform/render_target.hpp"

namespace bench {
namespace {

constexpr int kSupersampling = 8;  // 64 bilinear samples per pixel for the ground truth

nlohmann::json receding_checker(const std::string& filter) {
  return {{"camera", {{"position", {0, 0.35, 2.0}}, {"target", {0, 0, -4}}, {"fov_y", 50}}},
          {"background", {0.25, 0.3, 0.4}},
          {"objects",
           {{{"mesh", "plane"}, {"position", {0, 0, -6}}, {"scale", {3, 1, 8}},
             {"color", {1, 1, 1}}, {"albedo_map", "checker"}, {"uv_scale", 24},
             {"specular", 0}}}},
          {"lights", {{{"type", "directional"}, {"direction", {0, -1, 0}}}}},
          {"options", {{"filter", filter}}}};
}

// A fresh pipeline per render: setup() builds a new shader library, so a lesson's programs from
// an earlier setup do not outlive it.
shadelab::Image render(const std::filesystem::path& view, int size, const FrameBudget* budget,
                       FrameTimes* times) {
  shadelab::Pipeline driver("11_textures_and_gamma");
  driver.setup(shadelab::load_view(view, driver.schema()));
  const shadelab::RenderTarget target(size, size);
  if (budget != nullptr) {
    *times = time_frames([&] { driver.render(target); }, *budget);
  } else {
    driver.render(target);
  }
  return target.read();
}

}  // namespace

Result texture_filter_result(const std::string& filter, int size, const FrameBudget& budget,
                             const std::filesystem::path& out) {
  std::filesystem::create_directories(out / "views");
  const auto write = [&](const std::string& name, const nlohmann::json& view) {
    const std::filesystem::path file = out / "views" / (name + ".json");
    std::ofstream(file) << shadelab::json_text(view);
    return file;
  };
  const std::filesystem::path view = write("texture_filter_" + filter, receding_checker(filter));
  const std::filesystem::path truth_view =
      write("texture_filter_supersampled", receding_checker("linear"));

  Result result;
  result.suite = "texture_filter";
  result.variant = filter + " " + std::to_string(size) + "px";
  result.chapter = "11_textures_and_gamma";
  result.width = size;
  result.height = size;
  const shadelab::Image image = render(view, size, &budget, &result.time);
  const shadelab::Image fine = render(truth_view, size * kSupersampling, nullptr, nullptr);

  // Error of each pixel against the mean of its 8 x 8 supersamples, in 8-bit units of the
  // encoded output (what a viewer sees).
  std::vector<double> errors;
  errors.reserve(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  double sum_squares = 0.0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      glm::dvec3 mean(0.0);
      for (int j = 0; j < kSupersampling; ++j) {
        for (int i = 0; i < kSupersampling; ++i) {
          mean += glm::dvec3(
              glm::vec3(fine.at(x * kSupersampling + i, y * kSupersampling + j)));
        }
      }
      mean /= static_cast<double>(kSupersampling * kSupersampling);
      const glm::dvec3 got(glm::vec3(image.at(x, y)));
      const glm::dvec3 d = glm::abs(got - mean) * 255.0;
      const double worst = std::max({d.x, d.y, d.z});
      errors.push_back(worst);
      sum_squares += (d.x * d.x + d.y * d.y + d.z * d.z) / 3.0;
    }
  }
  std::sort(errors.begin(), errors.end());
  result.max_8bit = std::round(errors.back());
  result.p99_8bit = std::round(errors[errors.size() * 99 / 100]);
  result.rmse_8bit = std::sqrt(sum_squares / static_cast<double>(errors.size()));
  result.note = "error against the chapter's linear render supersampled 8x8, box-filtered";
  return result;
}

}  // namespace bench
