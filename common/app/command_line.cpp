#include "common/app/command_line.hpp"

#include <fstream>

#include "common/core/arguments.hpp"
#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/core/pattern.hpp"

namespace shadelab {

void parse_size(const std::string& text, const std::string& flag, int& width, int& height) {
  static const Pattern pattern(R"((\d{1,9})x(\d{1,9}))");
  const std::string limit = std::to_string(kMaxImageSide);
  const auto match = pattern.match(text);
  if (!match) throw UsageError(flag + " must look like 256x256, got '" + text + "'");
  const long w = std::stol((*match)[1]);
  const long h = std::stol((*match)[2]);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
    throw UsageError(flag + " must be 1 to " + limit + " pixels a side, got '" + text + "'");
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

std::optional<Settings> parse_command_line(int argc, char** argv, const std::string& name,
                                           const std::string& description) {
  Settings settings;
  Arguments app(description, name);
  app.footer(
      "Without --render the chapter opens a window (mouse: orbit, wheel: zoom, S: screenshot, "
      "F: frame all, drop an .obj file: load it, Esc: quit); where there is no display it renders offscreen to ./" +
      name +
      ".png.\n"
      "--render-views LIST.json renders many views in one run, with one context and each shader "
      "program compiled once: LIST is a JSON array of view files, [\"views/a.json\", ...] (each "
      "image to ./NAME.png), or of objects {\"view\": \"views/a.json\", \"output\": \"a.pfm\", "
      "\"log\": \"a.log\", \"status\": \"a.status\", \"seconds\": 20}: the view's messages go "
      "to its log, \"EXIT_CODE MILLISECONDS\" to its status file when it is done, and a view "
      "still running after its seconds stops the program with exit code 124. A view that fails "
      "fails alone (exit code 1 at the end); --size, --shaders, --exercise and --backend apply to "
      "every view.\n"
      "Exit codes: 0 success, 1 run-time failure, 2 usage error, 124 a view over its time.");
  std::string size = "512x512";
  std::string backend = "auto";
  app.option("--view", settings.view, "View file (JSON) to render; default: views/default.json");
  app.option("--mesh", settings.mesh,
             "Replace the view's objects by this OBJ model (one object per material of its "
             ".mtl), the camera fitted to it");
  app.option("--render", settings.render,
             "Render one frame offscreen to OUT.png (8-bit) or OUT.pfm (float) and exit");
  app.option("--render-views", settings.render_views,
             "Render every view that LIST.json names offscreen, in one run (see below), and exit");
  const Arguments::Option size_option =
      app.option("--size", size, "Image size, WxH (a window's: 1280x720 or the screen's)")
          .show_default();
  app.option("--shaders", settings.shaders,
             "Load the chapter's shader files from DIR (missing ones from the chapter)");
  app.flag("--exercise", settings.exercise, "Use the shaders of the chapter's exercise/");
  app.option("--frames", settings.frames, "Close the window after N frames").range(1, 1000000);
  app.option("--screenshot", settings.screenshot, "Save the window to OUT.png when it closes");
  app.option("--backend", backend, "Context: auto, window, osmesa or egl").show_default();
  app.flag("--describe", settings.describe,
           "Print the chapter's name, folder and options as JSON and exit");
  if (!app.parse_or_throw(argc, argv)) return std::nullopt;  // --help
  parse_size(size, "--size", settings.width, settings.height);
  settings.size_given = size_option.given();
  settings.backend = parse_backend(backend);
  if (settings.exercise && !settings.shaders.empty()) {
    throw UsageError("--exercise and --shaders both choose the shader folder: give one");
  }
  if (!settings.render.empty() && (settings.frames > 0 || !settings.screenshot.empty())) {
    throw UsageError("--render draws offscreen; --frames and --screenshot are for the window");
  }
  if (!settings.render.empty() && settings.backend == Backend::window) {
    throw UsageError("--render draws offscreen; use --backend osmesa or egl with it");
  }
  if (!settings.render_views.empty() &&
      (!settings.render.empty() || !settings.view.empty() || !settings.mesh.empty() ||
       settings.frames > 0 || !settings.screenshot.empty() || settings.describe)) {
    throw UsageError(
        "--render-views names every view and its image: give it without --view, --render, "
        "--mesh, --frames, --screenshot and --describe");
  }
  if (!settings.render_views.empty() && settings.backend == Backend::window) {
    throw UsageError("--render-views draws offscreen; use --backend osmesa or egl with it");
  }
  if (!settings.screenshot.empty() && settings.screenshot.extension() != ".png") {
    throw UsageError("--screenshot must name a .png file");
  }
  return settings;
}

std::vector<ViewJob> read_view_list(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read the view list " + file.string() + ": check the path");
  nlohmann::json json;
  try {
    json = parse_json(in);
  } catch (const std::exception& error) {  // parse_json's Error or nlohmann's parse_error
    throw UsageError("the view list " + file.string() + " is not JSON: " + error.what());
  }
  if (!json.is_array() || json.empty()) {
    throw UsageError("the view list " + file.string() +
                     " must be a JSON array of views, e.g. [\"views/default.json\"]");
  }
  std::vector<ViewJob> jobs;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const nlohmann::json& entry = json[i];
    const std::string where = file.string() + ", entry " + std::to_string(i + 1);
    ViewJob job;
    const auto path = [&](const char* key) -> std::filesystem::path {
      if (!entry.contains(key)) return {};
      if (!entry[key].is_string() || entry[key].get<std::string>().empty()) {
        throw UsageError(where + ": \"" + key + "\" must be a file name");
      }
      return entry[key].get<std::string>();
    };
    if (entry.is_string()) {
      job.view = entry.get<std::string>();
    } else if (entry.is_object()) {
      for (const auto& [key, value] : entry.items()) {
        if (key != "view" && key != "output" && key != "log" && key != "status" &&
            key != "seconds") {
          throw UsageError(where + ": unknown key \"" + key +
                           "\" (an entry takes view, output, log, status and seconds)");
        }
      }
      job.view = path("view");
      job.output = path("output");
      job.log = path("log");
      job.status = path("status");
      if (entry.contains("seconds")) {
        if (!entry["seconds"].is_number() || entry["seconds"].get<double>() <= 0.0) {
          throw UsageError(where + ": \"seconds\" must be a number above 0");
        }
        job.seconds = entry["seconds"].get<double>();
      }
    } else {
      throw UsageError(where + ": an entry is a view file's name or an object with \"view\"");
    }
    if (job.view.empty()) throw UsageError(where + ": it names no \"view\"");
    if (job.output.empty()) job.output = job.view.stem().string() + ".png";
    if (job.output.extension() != ".png" && job.output.extension() != ".pfm") {
      throw UsageError(where + ": \"output\" must end in .png or .pfm, got '" +
                       job.output.string() + "'");
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace shadelab
