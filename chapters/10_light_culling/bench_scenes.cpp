#include "10_light_culling/bench_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace SHADELAB_BENCH_NAMESPACE {
namespace {

// A deterministic scatter (golden-ratio steps) in [0, 1)^2.
std::pair<double, double> scatter(int i) {
  return {std::fmod(i * 0.618034, 1.0), std::fmod(i * 0.754878 + 0.1, 1.0)};
}

nlohmann::json light_at(int i, double x, double y, double z, double range) {
  const auto [u, v] = scatter(i);
  nlohmann::json light = {{"type", i % 2 == 0 ? "point" : "spot"},
                          {"position", {x, y, z}},
                          {"range", range},
                          {"quadratic", 6.0},
                          {"linear", 1.0},
                          {"color", {0.4 + 0.6 * u, 0.5, 0.4 + 0.6 * v}},
                          {"intensity", 0.8}};
  if (i % 2 == 1) light["direction"] = {std::cos(i * 2.1) * 0.6, -1.0, std::sin(i * 2.1) * 0.6};
  return light;
}

}  // namespace

const char* layout_name(Layout layout) {
  switch (layout) {
    case Layout::objects:
      return "a_objects";
    case Layout::plane:
      return "b_plane";
    case Layout::room:
      return "c_room";
  }
  return "";
}

nlohmann::json many_lights_view(Layout layout, int lights, const std::string& attenuation) {
  nlohmann::json view = {{"ambient", {0.02, 0.02, 0.03}},
                         {"options", {{"attenuation", attenuation}}}};
  // Ranges shrink as lights are added, so the light reaching a pixel stays about the same and
  // the cost of a method that follows the reaching lights stays flat: range ~ 1 / sqrt(count).
  const double shrink = std::sqrt(256.0 / std::max(lights, 1));
  if (layout == Layout::objects) {
    const int grid = 8;
    const double spacing = 1.5;
    const double half = (grid - 1) * spacing / 2;
    view["camera"] = {{"position", {0, half * 1.9 + 2, half * 0.9 + 1}}, {"target", {0, 0, 0}}};
    for (int i = 0; i < grid * grid; ++i) {
      const int column = i % grid;
      const int row = i / grid;
      view["objects"].push_back({{"position", {column * spacing - half, 0, row * spacing - half}},
                                 {"scale", 0.55},
                                 {"segments", 32},
                                 {"color", {0.6 + 0.3 * ((i * 7) % 5) / 4.0, 0.7, 0.8}},
                                 {"shininess", 24}});
    }
    for (int i = 0; i < lights; ++i) {
      const auto [u, v] = scatter(i);
      view["lights"].push_back(light_at(i, (u - 0.5) * 2 * (half + 0.5), 0.9,
                                        (v - 0.5) * 2 * (half + 0.5),
                                        (1.1 + 0.3 * std::fmod(i * 0.37, 1.0)) * shrink));
    }
  } else if (layout == Layout::plane) {
    view["camera"] = {{"position", {0, 7, 11}}, {"target", {0, 0, -1}}, {"fov_y", 50}, {"far", 60}};
    view["objects"].push_back({{"mesh", "plane"}, {"scale", 20}, {"shininess", 16}});
    for (int i = 0; i < lights; ++i) {
      const auto [u, v] = scatter(i);
      view["lights"].push_back(light_at(i, (u - 0.5) * 36, 0.3, (v - 0.5) * 36,
                                        (0.8 + 0.6 * std::fmod(i * 0.37, 1.0)) * shrink));
    }
  } else {
    view["camera"] = {{"position", {0, 3.0, 7.5}}, {"target", {0, 1.0, 0}}, {"fov_y", 55}};
    view["objects"] = {{{"mesh", "plane"}, {"scale", 4}},
                       {{"mesh", "plane"},
                        {"position", {0, 2, -4}},
                        {"rotation", {90, 0, 0}},
                        {"scale", {4, 1, 2}}},
                       {{"mesh", "plane"},
                        {"position", {-4, 2, 0}},
                        {"rotation", {0, 0, -90}},
                        {"scale", {2, 1, 4}}},
                       {{"mesh", "plane"},
                        {"position", {4, 2, 0}},
                        {"rotation", {0, 0, 90}},
                        {"scale", {2, 1, 4}}},
                       {{"mesh", "cube"}, {"position", {-1.6, 0.6, -1.2}}, {"scale", 0.6}},
                       {{"mesh", "sphere"}, {"position", {1.4, 0.7, -0.8}}, {"scale", 0.7}},
                       {{"mesh", "torus"}, {"position", {0.2, 0.3, 1.2}}, {"scale", 0.9}}};
    view["lights"].push_back(
        {{"type", "directional"}, {"direction", {-0.3, -1, -0.4}}, {"intensity", 0.1}});
    for (int i = 1; i < lights; ++i) {
      const auto [u, v] = scatter(i);
      view["lights"].push_back(light_at(i, (u - 0.5) * 7.4, 0.15 + 3.4 * std::fmod(i * 0.41, 1.0),
                                        (v - 0.5) * 7.4,
                                        (0.5 + 0.4 * std::fmod(i * 0.29, 1.0)) * shrink));
    }
  }
  return view;
}

}  // namespace SHADELAB_BENCH_NAMESPACE
