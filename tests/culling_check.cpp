// culling_check: chapter 10's methods "per_object", "tiled" and "clustered" must draw exactly the
// image of "naive", to the bit, since a culled light is one whose contribution is exactly 0.
// Renders each view given (and a generated scene of many short-range point and spot lights) every
// way to float images (written as PFM next to --out, shaded output whatever the view asks) and
// fails on any difference. Tiles of 8 pixels, so that a 128-pixel image has many.
//   culling_check --out DIR VIEW.json...
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/app/pipeline.hpp"
#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/platform/context.hpp"

using namespace shadelab;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 128;

// A 4x4 grid of spheres under 48 lights: every light reaches one or two spheres, spots aimed at
// some and away from others, so culling leaves out most lights of every object.
nlohmann::json generated_view() {
  nlohmann::json view = {{"camera", {{"position", {0, 7, 5}}, {"target", {0, 0, 0}}}},
                         {"ambient", {0.02, 0.02, 0.02}}};
  for (int i = 0; i < 16; ++i) {
    const double x = (i % 4) * 1.5 - 2.25;
    const double z = (i / 4) * 1.5 - 2.25;
    view["objects"].push_back({{"position", {x, 0, z}}, {"scale", 0.6}, {"segments", 24}});
  }
  for (int i = 0; i < 48; ++i) {
    const double x = std::sin(i * 2.4) * 3.0;
    const double z = std::cos(i * 1.7) * 3.0;
    nlohmann::json light = {{"type", i % 2 == 0 ? "point" : "spot"},
                            {"position", {x, 0.8, z}},
                            {"range", 0.9 + 0.02 * (i % 10)},
                            {"color", {0.5 + 0.01 * i, 0.7, 1.0 - 0.01 * i}},
                            {"intensity", 2.0}};
    if (i % 2 == 1) light["direction"] = {std::cos(i * 0.9), -1.0, std::sin(i * 0.9)};
    view["lights"].push_back(light);
  }
  view["lights"].push_back({{"type", "directional"}, {"intensity", 0.1}});
  return view;
}

// One large plane under 4096 short-range lights: more than any uniform block holds; every pixel
// of the naive render loops over all of them.
nlohmann::json generated_4096_view() {
  nlohmann::json view = {{"camera", {{"position", {0, 6, 9}}, {"target", {0, 0, -1}}}},
                         {"ambient", {0.02, 0.02, 0.02}}};
  view["objects"].push_back({{"mesh", "plane"}, {"scale", 12}});
  for (int i = 0; i < 4096; ++i) {
    const double u = std::fmod(i * 0.618034, 1.0);
    const double v = std::fmod(i * 0.754878 + 0.1, 1.0);
    nlohmann::json light = {{"type", i % 3 == 0 ? "spot" : "point"},
                            {"position", {(u - 0.5) * 24, 0.2, (v - 0.5) * 24}},
                            {"range", 0.3 + 0.2 * std::fmod(i * 0.37, 1.0)},
                            {"color", {u, 0.6, v}},
                            {"intensity", 1.5}};
    if (i % 3 == 0) light["direction"] = {std::cos(i * 0.9) * 0.5, -1.0, std::sin(i * 0.9) * 0.5};
    view["lights"].push_back(light);
  }
  return view;
}

Image render_with(Pipeline& driver, nlohmann::json view, const std::string& method,
                  const fs::path& name) {
  view["options"]["method"] = method;
  view["options"]["output"] = "shaded";
  view["options"]["tile_size"] = 8;
  driver.setup(parse_view(shadelab::json_text(view, -1), name, driver.schema()));
  const RenderTarget target(kSize, kSize);
  driver.render(target);
  return target.read();
}

// Bit-for-bit: the float patterns must match (so -0 vs 0 or one NaN payload would count too).
long differing_pixels(const Image& a, const Image& b, float& max_difference) {
  long differ = 0;
  max_difference = 0.0F;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(glm::vec4)) != 0) ++differ;
    for (int c = 0; c < 4; ++c) {
      max_difference = std::max(max_difference, std::abs(a.pixels[i][c] - b.pixels[i][c]));
    }
  }
  return differ;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 3 || std::string(argv[1]) != "--out") {
      std::cerr << "usage: culling_check --out DIR VIEW.json...\n";
      return 2;
    }
    const fs::path out = argv[2];
    fs::create_directories(out);
    std::vector<std::pair<std::string, nlohmann::json>> views;
    views.emplace_back("generated_many_lights", generated_view());
    views.emplace_back("generated_4096_lights", generated_4096_view());
    for (int i = 3; i < argc; ++i) {
      std::ifstream file(argv[i]);
      views.emplace_back(fs::path(argv[i]).stem().string(), shadelab::parse_json(file));
    }
    const auto context = make_offscreen_context(Backend::automatic);
    bool ok = true;
    for (const auto& [name, view] : views) {
      Pipeline naive_driver("10_light_culling");
      const Image naive = render_with(naive_driver, view, "naive", name + ".json");
      write_pfm(naive, out / (name + "_naive.pfm"));
      for (const char* method : {"per_object", "tiled", "clustered"}) {
        Pipeline driver("10_light_culling");
        const Image culled = render_with(driver, view, method, name + ".json");
        write_pfm(culled, out / (name + "_" + method + ".pfm"));
        float max_difference = 0.0F;
        const long differ = differing_pixels(naive, culled, max_difference);
        std::cout << name << " " << method << ": " << differ << " pixels differ from naive, max "
                  << "difference " << max_difference << "\n";
        ok = ok && differ == 0;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "culling_check: " << error.what() << "\n";
    return 1;
  }
}
