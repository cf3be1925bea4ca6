// Numerical stress cases for the chapters' shaders: generated views (seeded, so a failure
// repeats) rendered through the chapter executables to a float target, checked for NaN and Inf
// and against the double-precision reference. The worst error per case is printed; the table in
// tests/README.md records it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>

#include "common/core/error.hpp"
#include "reference/chapter_render.hpp"
#include "reference/error_metrics.hpp"

namespace fs = std::filesystem;
using namespace shadelab;

namespace {

struct Case {
  const char* name;
  fs::path exe;      // a chapter's program (chapter())
  std::string view;  // JSON
  double max_8bit;   // bound on the largest 8-bit difference over the compared pixels
  // Bound on the root-mean-square 8-bit difference, for the cases where some pixels are wrong by
  // nature (depth-buffer z-fighting), so that the largest difference says little.
  double rmse_8bit = 255;
};

// The program of chapter NAME, as the build puts it in its bin/ folder.
fs::path chapter(const char* name) {
  return fs::path(SHADELAB_BIN_DIR) / name;
}
const fs::path kPhong = chapter("06_phong");
const fs::path kLights = chapter("08_point_and_spot_lights");
const fs::path kCookTorrance = chapter("12_cook_torrance");

reference::ErrorMetrics run_case(const Case& c) {
  const fs::path dir = fs::path(SHADELAB_STRESS_OUT);
  fs::create_directories(dir);
  const fs::path view = dir / (std::string(c.name) + ".json");
  std::ofstream(view) << c.view;
  const int size = 64;
  const Image render =
      reference::render_with_chapter(c.exe, view, size, size, dir / (std::string(c.name) + ".pfm"));
  const reference::ChapterModel chapter = reference::ask_chapter(c.exe);
  const View parsed = load_view(view, chapter.schema);
  const auto ref = reference::render_reference(parsed, chapter, size, size);
  auto metrics = reference::compare_to_reference(render, ref);
  std::printf("stress %-28s %s\n", c.name, metrics.summary().c_str());
  return metrics;
}

void check(const Case& c) {
  const reference::ErrorMetrics m = run_case(c);
  CHECK_MESSAGE(m.non_finite == 0, c.name);
  CHECK_MESSAGE(m.max_8bit <= c.max_8bit, c.name);
  CHECK_MESSAGE(m.rmse_8bit <= c.rmse_8bit, c.name);
}

// Chapter 12's stress bound: measured 22 (roughness 0 seen from 0.01 above the floor, where the
// mirror's pinpoint highlights sit on interpolated normals), every other case 2 or less.
constexpr double kCookTorranceBound = 32;

std::string num(double x) {
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", x);
  return t;
}

// A sphere and a plane under one light of each type, everything scaled by `s` about `centre`.
// Without `positioned`, the directional light alone (for a chapter whose lights have no range).
std::string scene(double s, double cx, const std::string& object_scale, const std::string& extra,
                  double shininess = 32, double falloff = 8, bool positioned = true) {
  auto v = [&](double x, double y, double z) {
    char t[128];
    std::snprintf(t, sizeof t, "[%.17g, %.17g, %.17g]", cx + x * s, y * s, z * s);
    return std::string(t);
  };
  const std::string directional =
      "{\"type\": \"directional\", \"direction\": [0.3, -1, -0.4], \"intensity\": 0.5}";
  const std::string positioned_lights =
      ", {\"type\": \"point\", \"position\": " + v(1, 1.5, 1) +
      ", \"range\": " + num(std::min(1e7, 6 * s)) + "}, {\"type\": \"spot\", \"position\": " +
      v(-1, 2, 1) + ", \"direction\": [0.3, -1, -0.3], \"spot_falloff\": " +
      std::to_string(falloff) + ", \"quadratic\": " + num(std::min(1e6, 0.2 / (s * s))) + "}";
  return "{\"camera\": {\"position\": " + v(0, 1.5, 4) + ", \"target\": " + v(0, 0, 0) +
         ", \"near\": " + num(std::max(1e-6, 0.1 * s)) +
         ", \"far\": " + num(std::min(1e7, 100 * s)) +
         "}, \"ambient\": [0.05, 0.05, 0.05], \"objects\": [{\"mesh\": \"sphere\", \"position\": " +
         v(0, 0, 0) + ", \"scale\": " + object_scale +
         ", \"shininess\": " + std::to_string(shininess) +
         "}, {\"mesh\": \"plane\", \"position\": " + v(0, -1, 0) + ", \"scale\": " + num(2 * s) +
         "}], \"lights\": [" + directional + (positioned ? positioned_lights : "") + extra + "]}";
}

}  // namespace

TEST_SUITE("stress") {
  TEST_CASE("scales from 1e-6 to 1e6 (seeded random scale per decade)") {
    std::mt19937 random(20261212);
    for (int e = -6; e <= 6; e += 3) {
      const double s =
          std::min(2e6, std::pow(10.0, e) * std::uniform_real_distribution<double>(1, 3)(random));
      const std::string name = "scale_1e" + std::to_string(e);
      check({name.c_str(), kLights, scene(s, 0, num(s), ""), 8});
    }
  }
  TEST_CASE("non-uniform scale up to 1e6:1") {
    // Measured max 245, rmse 37.9: the 2e-6 thick sheet's front and back faces z-fight in a
    // 24-bit depth buffer, so pixels of the far face win and the largest difference is nearly
    // the largest possible; the rmse bound says how much of the sheet may do so.
    check({"nonuniform_1e6", kLights, scene(1, 0, "[1, 1e-6, 1]", ""), 250, 42});
    // Measured 0: a 1000:1 sheet is still thick enough for the depth buffer.
    check({"nonuniform_1e3", kLights, scene(1, 0, "[1, 0.001, 1]", ""), 8});
  }
  TEST_CASE("singular and nearly singular model matrices") {
    check({"singular", kLights, scene(1, 0, "[1, 0, 1]", ""), 8});
    // Measured max 245, rmse 32.1: the same depth-buffer z-fighting as nonuniform_1e6.
    check({"nearly_singular", kLights, scene(1, 0, "[1, 1e-7, 0.5]", ""), 250, 36});
  }
  TEST_CASE("far from the origin (1e5)") {
    // Measured 5: float positions at 1e5 carry 0.008 of rounding.
    check({"far_1e5", kLights, scene(1, 1e5, "1", ""), 8});
  }
  TEST_CASE("light exactly on a surface, range 0, huge range") {
    const std::string on = ", {\"type\": \"point\", \"position\": [0, -1, 0], \"range\": 1.5}";
    check({"light_on_surface", kLights, scene(1, 0, "1", on), 8});
    const std::string zero = ", {\"type\": \"point\", \"position\": [0, 2, 0], \"range\": 0}";
    check({"range_0", kLights, scene(1, 0, "1", zero), 8});
    const std::string huge = ", {\"type\": \"point\", \"position\": [0, 2, 0], \"range\": 1e7}";
    check({"range_1e7", kLights, scene(1, 0, "1", huge), 8});
  }
  TEST_CASE("shininess 0 and 1e4; spot falloff 0 and 1e4") {
    // Exponent 0 makes the highlight a step: the whole radiance wherever N.L passes the gate
    // (kGateCosine, 1e-4), none below. Along a terminator float and double fall on either side
    // of it at a pixel or two: measured max 103 (one light's 0.40 at two pixels), rmse 2.27.
    // The rest matches as in the cases beside it, which the rmse bound holds.
    check({"shininess_0", kLights, scene(1, 0, "1", "", 0), 110, 3});
    // Measured 5 (p99 1): the highlight of exponent 1e4 covers a few pixels, all others match.
    check({"shininess_1e4", kLights, scene(1, 0, "1", "", 1e4), 8});
    check({"falloff_0", kLights, scene(1, 0, "1", "", 32, 0), 8});
    check({"falloff_1e4", kLights, scene(1, 0, "1", "", 32, 1e4), 8});
  }
  TEST_CASE("L = -V, zero intensities and colours") {
    const std::string behind =
        ", {\"type\": \"directional\", \"direction\": [0, 0.35, 0.94], \"intensity\": 1}";
    check({"l_minus_v_phong", kPhong, scene(1, 0, "1", behind, 32, 8, false), 8});
    const std::string dark =
        ", {\"type\": \"spot\", \"position\": [0, 2, 0], \"intensity\": 0, "
        "\"color\": [0, 0, 0]}";
    check({"zero_light", kLights, scene(1, 0, "1", dark), 8});
  }
  TEST_CASE("Cook-Torrance: roughness 0 and 1, F0 = 1, light along the surface, grazing view") {
    // Chapter 12's guards: alpha's floor (roughness 0), N.L = 0 exactly (a sun along the floor),
    // N.V -> 0 (a camera almost in the floor's plane), F0 = 1 (a white metal), a light on the
    // floor; both BRDFs (roughness 1 is Blinn-Phong's exponent 0).
    const auto ct_scene = [](double roughness, double metallic, double camera_height,
                             const char* brdf) {
      return "{\"camera\": {\"position\": [0, " + num(camera_height) +
             ", 4], \"target\": [0, -0.9, 0]}, \"objects\": [{\"mesh\": \"sphere\", "
             "\"roughness\": " + num(roughness) + ", \"metallic\": " + num(metallic) +
             ", \"color\": [1, 1, 1]}, {\"mesh\": \"plane\", \"position\": [0, -1, 0], "
             "\"scale\": 3, \"roughness\": " + num(roughness) + ", \"metallic\": " +
             num(metallic) + ", \"color\": [1, 1, 1]}], \"lights\": [{\"type\": "
             "\"directional\", \"direction\": [1, 0, 0], \"intensity\": 3}, {\"type\": "
             "\"point\", \"position\": [0, -1, 1.5], \"range\": 2, \"intensity\": 3}, "
             "{\"type\": \"point\", \"position\": [1, 1.5, 1], \"intensity\": 5}], "
             "\"options\": {\"brdf\": \"" + std::string(brdf) + "\"}}";
    };
    for (const char* brdf : {"cook_torrance", "blinn_phong"}) {
      for (const double roughness : {0.0, 1.0}) {
        for (const double camera_height : {1.5, -0.99}) {
          const std::string name = std::string("ct_") + brdf + "_roughness_" + num(roughness) +
                                   (camera_height < 0 ? "_grazing" : "_above");
          check({name.c_str(), kCookTorrance, ct_scene(roughness, 1.0, camera_height, brdf),
                 kCookTorranceBound});
        }
      }
    }
  }
  TEST_CASE("non-finite and out-of-range input is refused with the key named") {
    const ViewSchema schema = reference::ask_chapter(kLights).schema;
    const auto refused = [&](const std::string& json, const std::string& key) {
      try {
        (void)parse_view(json, "stress.json", schema);
      } catch (const Error& error) {
        const std::string what = error.what();
        INFO(what);
        CHECK(what.find(key) != std::string::npos);
        return;
      }
      FAIL("accepted: " << json);
    };
    refused(R"({"camera": {"fov_y": 1e999}})", "stress.json");
    refused(R"({"objects": [{"scale": 1e999}]})", "stress.json");
    refused(R"({"objects": [{"shininess": -1}]})", "shininess");
    refused(R"({"objects": [{"position": [0, 1e8, 0]}]})", "position");
    refused(R"({"lights": [{"type": "point", "range": -1}]})", "range");
    refused(R"({"lights": [{"type": "spot", "spot_falloff": 1e6}]})", "spot_falloff");
    refused(R"({"lights": [{"type": "point", "intensity": 1e999}]})", "stress.json");
  }
}
