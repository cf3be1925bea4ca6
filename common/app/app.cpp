// A chapter executable: command line, context, view, then the one Pipeline offscreen or in a
// window.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "common/app/chapter_description.hpp"
#include "common/app/command_line.hpp"
#include "common/app/control_panel.hpp"
#include "common/app/lesson.hpp"
#include "common/app/lesson_registry.hpp"
#include "common/app/pipeline.hpp"
#include "common/app/solution_compare.hpp"
#include "common/app/window_scene.hpp"
#include "common/scene/scene.hpp"
#include "common/core/error.hpp"
#include "common/platform/context.hpp"
#include "common/platform/gl.hpp"
#include "common/platform/render_target.hpp"
#include "common/platform/window.hpp"

namespace shadelab {

namespace {

namespace fs = std::filesystem;

fs::path shader_override(const Settings& settings, const ChapterInfo& chapter) {
  if (!settings.exercise) return settings.shaders;
  const fs::path exercise = fs::path(chapter.directory) / "exercise";
  if (!fs::is_directory(exercise)) {
    throw Error(std::string(chapter.name) + " has no exercise folder (" + exercise.string() + ")");
  }
  return exercise;
}

std::string gl_description(const std::string& backend) {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));  // NOLINT
  return backend + ": " + (renderer != nullptr ? renderer : "unknown renderer");
}

void render_offscreen(Pipeline& pipeline, View view, const Settings& settings,
                      const fs::path& output) {
  const auto context = make_offscreen_context(settings.backend);
  pipeline.setup(std::move(view), shader_override(settings, pipeline.chapter()));
  const RenderTarget target(settings.width, settings.height);
  pipeline.render(target);
  write_image(target.read(), output);
}

// Called inside a catch block: says what went wrong as run_lesson always has (a usage error as
// "NN: ...", a run-time error as "NN: error: ..."), on stderr, and returns the exit code.
int report_failure(const ChapterInfo& chapter) {
  try {
    throw;
  } catch (const UsageError& error) {
    std::cerr << chapter.name << ": " << error.what() << "\n";
    return kExitUsage;
  } catch (const Error& error) {
    std::cerr << chapter.name << ": error: " << error.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& error) {
    std::cerr << chapter.name << ": internal error: " << error.what() << "\n";
    return kExitFailure;
  }
}

constexpr int kExitTimedOut = 124;  // timeout(1)'s code, which the grader reads as a time-out

// Ends the process when a view of a --render-views list runs past its time. A view that hangs
// (a shader that loops for ever, a driver that never returns) cannot give control back, so the
// limit has to be kept from another thread; the process ends with timeout(1)'s code, and a
// caller that wants the remaining views starts the program again after that one.
class Watchdog {
 public:
  // Its message goes to the program's own stderr as it is now, not to a view's log: the log
  // holds what the view said, as a run of its own would have.
  Watchdog() : stderr_(::fcntl(2, F_DUPFD_CLOEXEC, 0)), thread_([this] { watch(); }) {}
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  ~Watchdog() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (stderr_ >= 0) ::close(stderr_);
  }
  // From now on the view has `seconds`; `message` is what stderr gets when it overruns.
  void arm(double seconds, std::string message) {
    {
      const std::lock_guard lock(mutex_);
      armed_ = true;
      deadline_ = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(seconds));
      message_ = std::move(message);
    }
    wake_.notify_all();
  }
  void disarm() {
    const std::lock_guard lock(mutex_);
    armed_ = false;
  }

 private:
  void watch() {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      if (!armed_) {
        wake_.wait(lock);
      } else if (std::chrono::steady_clock::now() < deadline_) {
        wake_.wait_until(lock, deadline_);
      } else {
        // write(2), not std::cerr: the main thread may be inside a stream when this fires.
        [[maybe_unused]] const ssize_t written =
            ::write(stderr_ >= 0 ? stderr_ : 2, message_.data(), message_.size());
        std::_Exit(kExitTimedOut);
      }
    }
  }

  int stderr_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool armed_ = false;
  std::chrono::steady_clock::time_point deadline_;
  std::string message_;
  std::thread thread_;  // last: it starts once the members it reads exist
};

// Points stdout and stderr (the file descriptors, so the GL driver's messages follow) at a view's
// log, and back at what they were when it goes out of scope.
class Redirect {
 public:
  explicit Redirect(const fs::path& log) {
    if (log.empty()) return;
    std::cout.flush();
    const int file = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (file < 0) throw Error("cannot write the log " + log.string() + ": check the folder");
    saved_out_ = ::fcntl(1, F_DUPFD_CLOEXEC, 0);
    saved_err_ = ::fcntl(2, F_DUPFD_CLOEXEC, 0);
    ::dup2(file, 1);
    ::dup2(file, 2);
    ::close(file);
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;
  ~Redirect() {
    if (saved_out_ < 0) return;
    std::cout.flush();
    ::dup2(saved_out_, 1);
    ::dup2(saved_err_, 2);
    ::close(saved_out_);
    ::close(saved_err_);
  }

 private:
  int saved_out_ = -1;
  int saved_err_ = -1;
};

// --render-views: every view of the list in one context. Each view gets a pipeline and a lesson
// of its own, as a run of its own would (a lesson's setup() is written to run once: one may
// append its meshes to what it holds), and the shader library passes from one to the next, so a program that several
// views use is compiled once. Each view fails alone, with the message and exit code a run of its
// own would have given (--view V --render OUT), in its log and status file. Returns 0 when every
// view rendered.
int render_view_list(std::unique_ptr<Pipeline> first, const Settings& settings) {
  const ChapterInfo chapter = first->chapter();
  const std::vector<ViewJob> jobs = read_view_list(settings.render_views);
  const fs::path shaders = shader_override(settings, chapter);
  const bool limited = std::any_of(jobs.begin(), jobs.end(),
                                   [](const ViewJob& job) { return job.seconds > 0.0; });
  std::optional<Watchdog> watchdog;
  if (limited) watchdog.emplace();
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<Pipeline> last;  // the view before, whose shader library the next one takes
  int failed = 0;
  for (const ViewJob& job : jobs) {
    // The first view's time includes making the context, as a run of its own would.
    const auto started = std::chrono::steady_clock::now();
    if (watchdog) {
      if (job.seconds > 0.0) {
        char limit[32];
        std::snprintf(limit, sizeof limit, "%.3g", job.seconds);
        watchdog->arm(job.seconds, std::string(chapter.name) + ": the view " + job.view.string() +
                                       " took longer than its " + limit +
                                       " s; stopped (exit code 124)\n");
      } else {
        watchdog->disarm();
      }
    }
    int code = kExitSuccess;
    {
      const Redirect redirect(job.log);
      try {
        if (!context) context = make_offscreen_context(settings.backend);
        std::unique_ptr<Pipeline> pipeline =
            first ? std::move(first)
                  : std::make_unique<Pipeline>(make_registered_lesson(chapter.name), chapter);
        if (last) last->pass_shaders_to(*pipeline);
        last = std::move(pipeline);
        last->setup(load_view(job.view, last->schema()), shaders);
        const RenderTarget target(settings.width, settings.height);
        last->render(target);
        write_image(target.read(), job.output);
      } catch (const std::exception&) {
        code = report_failure(chapter);
      }
    }
    if (watchdog) watchdog->disarm();
    const auto milliseconds = std::chrono::duration_cast<std::chrono::milliseconds>(
                                  std::chrono::steady_clock::now() - started)
                                  .count();
    if (!job.status.empty()) {
      std::ofstream(job.status) << code << " " << milliseconds << "\n";
    }
    std::cout << job.view.string() << ": "
              << (code == kExitSuccess ? "rendered " + job.output.string()
                                       : "failed (exit code " + std::to_string(code) + ")")
              << " in " << milliseconds << " ms\n";
    if (code != kExitSuccess) ++failed;
  }
  if (failed > 0) {
    std::cerr << chapter.name << ": " << failed << " of " << jobs.size()
              << " views failed; their messages are above or in their logs\n";
  }
  return failed > 0 ? kExitFailure : kExitSuccess;
}

std::string option_text(const OptionValue& value) {
  if (const auto* text = std::get_if<std::string>(&value)) return *text;
  if (const auto* map = std::get_if<MapFile>(&value)) return map->path.filename().string();
  if (const auto* flag = std::get_if<bool>(&value)) return *flag ? "on" : "off";
  if (const auto* number = std::get_if<double>(&value)) return std::to_string(*number);
  return "colour";
}

// Labels over the halves of a side-by-side view ("specular: phong" | "specular: blinn_phong"),
// for a scene drawn `width` framebuffer pixels wide from column `left`; the renderer has drawn
// the seam between them.
void label_split(const Split& split, int left, int width) {
  const ImGuiIO& io = ImGui::GetIO();
  const float scale = io.DisplayFramebufferScale.x > 0.0F ? io.DisplayFramebufferScale.x : 1.0F;
  const float x0 = static_cast<float>(left) / scale;
  const float half = static_cast<float>(width) / scale / 2.0F;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const auto label = [&](const OptionValue& value, float centre) {
    const std::string text = split.option + ": " + option_text(value);
    const ImVec2 extent = ImGui::CalcTextSize(text.c_str());
    const ImVec2 at(centre - extent.x / 2.0F, 8.0F);
    draw->AddRectFilled(ImVec2(at.x - 6.0F, at.y - 3.0F),
                        ImVec2(at.x + extent.x + 6.0F, at.y + extent.y + 3.0F),
                        IM_COL32(0, 0, 0, 170), 4.0F);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
  };
  label(split.left, x0 + half / 2.0F);
  label(split.right, x0 + half * 1.5F);
}

void run_window(Pipeline& pipeline, View view, const Settings& settings) {
  const ChapterInfo& chapter = pipeline.chapter();
  // Without --size: 1280x720, or the screen's work area where that is smaller (Window's 0x0).
  Window window(settings.size_given ? settings.width : 0,
                settings.size_given ? settings.height : 0,
                std::string("shadelab: ") + chapter.name);
  pipeline.setup(std::move(view), shader_override(settings, chapter));
  Scene& scene = pipeline.scene();
  // A pointer: a model dropped onto the window sets the pipeline up again, with new shaders.
  ShaderLibrary* shaders = &pipeline.shaders();
  // An exercise can be compared with the solution: the chapter's own executable, next to this one.
  std::unique_ptr<SolutionCompare> compare;
  if (settings.exercise) {
    compare = std::make_unique<SolutionCompare>(
        fs::canonical("/proc/self/exe").parent_path() / chapter.name);
  }
  WindowScene shown_scene;
  Camera camera = scene.view.camera;
  const std::string backend = gl_description("window");
  int screenshots = 0;
  int views = 0;
  auto save = [&](const Image& image, const fs::path& path) {
    write_png(image, path);
    std::cout << "saved " << fs::absolute(path).string() << "\n";
  };
  PanelState panel;
  std::deque<double> frame_times;  // the last whole frames, ms: what the user sees of the window
  auto frame_started = std::chrono::steady_clock::now();
  bool redraw = true;  // a new pipeline (a model dropped) or new shaders
  for (int frame = 1; !window.should_close(); ++frame) {
    window.begin_frame();
    if (shaders->reload_changed()) {
      std::cout << "shaders reloaded\n";
      redraw = true;
    }
    const glm::ivec2 whole = window.framebuffer_size();
    // The scene gets the window right of the sidebar (the panel state of the last frame).
    const int left = std::min(panel_pixels(panel), std::max(whole.x - 1, 0));
    const glm::ivec2 size(whole.x - left, whole.y);
    if (size.x <= 0 || size.y <= 0) {  // minimised
      window.end_frame();
      frame_started = std::chrono::steady_clock::now();
      continue;
    }
    const glm::vec2 drag = window.drag();
    orbit(camera, -drag.x * 0.01F, -drag.y * 0.01F);
    if (const float wheel = window.wheel(); wheel != 0.0F) zoom(camera, wheel > 0 ? 0.9F : 1.1F);
    if (window.key_pressed(GLFW_KEY_R)) shown_scene.toggle_preview();

    // The scene is drawn again only when what it shows changed (shown_scene's key: the view
    // with the camera, the size, the comparison's mode), smaller while the user moves it.
    View drawn = scene.view;
    drawn.camera = camera;
    const std::string key = view_to_json(drawn) + std::to_string(size.x) + "x" +
                            std::to_string(size.y) + (compare ? compare->mode_name() : "");
    const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left) ||
                      ImGui::IsMouseDown(ImGuiMouseButton_Right);
    if (shown_scene.update(pipeline, camera, size, key, std::exchange(redraw, false), held) &&
        compare) {
      compare->apply(scene, camera, shown_scene.shown(),
                     shown_scene.shows_full() && !shown_scene.moving());
    }
    // Show the float image beside the panel; the blit clamps to the window's 8-bit buffer and
    // scales a preview up.
    const RenderTarget& image = shown_scene.shown();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, image.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlitFramebuffer(0, 0, image.width(), image.height(), left, 0, whole.x, whole.y,
                      GL_COLOR_BUFFER_BIT, shown_scene.shows_full() ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, whole.x, whole.y);

    if (scene.view.split) label_split(*scene.view.split, left, size.x);

    std::vector<double> sorted(frame_times.begin(), frame_times.end());
    std::sort(sorted.begin(), sorted.end());
    PanelStatus status;
    status.chapter = chapter.name;
    status.backend = backend;
    status.shader_error = shaders->error();
    status.frame_ms = shown_scene.full_ms();
    status.frames_timed = shown_scene.full_renders();
    status.window_ms = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    status.window_frames = static_cast<int>(sorted.size());
    status.preview_divisor = shown_scene.preview_divisor();
    status.preview_enabled = shown_scene.preview_enabled();
    status.frame_note = pipeline.frame_note();
    if (compare) status.extra = [&] { compare->panel(); };
    const PanelRequests requests =
        draw_control_panel(pipeline.lesson(), pipeline.schema(), scene, panel, status);
    if (requests.reset_camera) camera = scene.view.camera;
    if (requests.save_view) {
      View shown = scene.view;
      shown.camera = camera;
      const std::string path = std::string(chapter.name) + "-view-" + std::to_string(++views) +
                               ".json";
      std::ofstream(path) << view_to_json(shown);
      std::cout << "saved " << fs::absolute(path).string() << "\n";
    }
    if (requests.screenshot || window.key_pressed(GLFW_KEY_S)) {
      // Always the full-size image, also of a scene caught while it moves.
      if (shown_scene.make_full(pipeline, camera) && compare) {
        compare->apply(scene, camera, shown_scene.shown(), true);
      }
      save(shown_scene.shown().read(),
           std::string(chapter.name) + "-" + std::to_string(++screenshots) + ".png");
    }
    if (window.key_pressed(GLFW_KEY_ESCAPE)) window.close();
    if (window.key_pressed(GLFW_KEY_F)) {  // frame all: what "camera": {"fit": true} does
      if (const std::optional<Bounds> bounds = scene_bounds(scene)) fit_camera(camera, *bounds);
    }
    for (const std::string& dropped : window.dropped_files()) {
      // A model dropped onto the window replaces the objects; a file that cannot be loaded
      // says why and leaves the scene as it was.
      View before = scene.view;
      try {
        pipeline.setup(with_model(scene.view, dropped, pipeline.schema()),
                       shader_override(settings, chapter));
        std::cout << "loaded " << dropped << " (" << scene.view.objects.size() << " objects)\n";
      } catch (const Error& error) {
        std::cerr << chapter.name << ": " << error.what() << "\n";
        pipeline.setup(std::move(before), shader_override(settings, chapter));
      }
      shaders = &pipeline.shaders();
      camera = scene.view.camera;
      redraw = true;
    }

    const bool last = settings.frames > 0 && frame >= settings.frames;
    if (last && !settings.screenshot.empty()) {
      Image shot;
      window.end_frame(&shot);
      save(shot, settings.screenshot);
    } else {
      window.end_frame();
    }
    const auto frame_ended = std::chrono::steady_clock::now();
    frame_times.push_back(
        std::chrono::duration<double, std::milli>(frame_ended - frame_started).count());
    if (frame_times.size() > 30) frame_times.pop_front();
    frame_started = frame_ended;
    if (last) {
      // The panel's figures, for whoever timed a run with --frames (they are in the screenshot
      // too, as of the frame before).
      std::cout << frame_time_line(status, scene.view.lights.size())
                << (status.frame_note.empty() ? "" : "; " + status.frame_note) << "; "
                << window_time_line(status) << "\n";
      window.close();
    }
  }
}

int run(std::unique_ptr<Lesson> lesson, const ChapterInfo& chapter, int argc, char** argv) {
  const std::optional<Settings> parsed =
      parse_command_line(argc, argv, chapter.name, chapter.description);
  if (!parsed) return kExitSuccess;
  const Settings& settings = *parsed;

  if (!settings.render_views.empty()) {
    return render_view_list(std::make_unique<Pipeline>(std::move(lesson), chapter), settings);
  }
  // A chapter program's lesson is its registered one: a model dropped onto the window gets
  // another (Pipeline::setup).
  Pipeline pipeline(std::move(lesson), chapter,
                    [name = chapter.name] { return make_registered_lesson(name); });
  if (settings.describe) {
    std::cout << describe_chapter({chapter.name, chapter.directory, pipeline.schema()}) << "\n";
    return kExitSuccess;
  }
  const fs::path view_file = settings.view.empty()
                                 ? fs::path(chapter.directory) / "views" / "default.json"
                                 : settings.view;
  View view = load_view(view_file, pipeline.schema());
  if (!settings.mesh.empty()) view = with_model(std::move(view), settings.mesh, pipeline.schema());
  shader_override(settings, chapter);  // a missing exercise folder fails before any context

  if (!settings.render.empty()) {
    render_offscreen(pipeline, std::move(view), settings, settings.render);
    return kExitSuccess;
  }
  const bool wants_window =
      settings.backend == Backend::window || settings.frames > 0 || !settings.screenshot.empty();
  if (!wants_window && (settings.backend != Backend::automatic || !display_available())) {
    // No display (a server, CI, a container): still show the student something.
    const fs::path output = std::string(chapter.name) + ".png";
    render_offscreen(pipeline, std::move(view), settings, output);
    std::cout << "No display found, so " << chapter.name << " rendered offscreen to "
              << fs::absolute(output).string() << "\n";
    return kExitSuccess;
  }
  run_window(pipeline, std::move(view), settings);
  return kExitSuccess;
}

}  // namespace

int run_lesson(std::unique_ptr<Lesson> lesson, const ChapterInfo& chapter, int argc, char** argv) {
  try {
    return run(std::move(lesson), chapter, argc, argv);
  } catch (const std::exception&) {
    return report_failure(chapter);
  }
}

}  // namespace shadelab
