// What a chapter provides: its options, its GPU setup and its draw call. Everything else (command
// line, context, view file, render loop, window, controls, image output) is the framework's, so a
// chapter's main.cpp holds only its lesson. SHADELAB_LESSON(Type) registers it (see the end).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <memory>

#include "common/options.hpp"
#include "common/scene.hpp"
#include "common/shader_library.hpp"

namespace shadelab {

// What one draw needs. For a side-by-side view the chapter draws twice, once per half, with the
// compared option set differently each time.
struct Frame {
  const Scene& scene;
  const Options& options;
  glm::mat4 view;
  glm::mat4 projection;
  glm::vec3 camera_position;
  glm::ivec2 size;  // of the whole image, in pixels
};

class Lesson {
 public:
  Lesson() = default;
  Lesson(const Lesson&) = delete;
  Lesson& operator=(const Lesson&) = delete;
  virtual ~Lesson() = default;

  // The options this chapter teaches with (called before the view file is read).
  virtual void declare(OptionSet& /*options*/) {}
  // Builds programs and uploads meshes; called once, with a current GL context.
  virtual void setup(ShaderLibrary& shaders, const Scene& scene) = 0;
  // Draws every object into the bound framebuffer (already cleared, depth test on).
  virtual void draw(const Frame& frame) = 0;
  // Extra window controls beyond the framework's generic panel (Dear ImGui calls).
  virtual void panel(Scene& /*scene*/) {}
};

// Who the chapter is; filled in from the definitions shadelab_add_chapter() gives each target.
struct ChapterInfo {
  const char* name;         // "01_flat_normals"
  const char* description;  // one line, as `./shadelab list` shows it
  const char* directory;    // the chapter's source folder (shaders, views, exercise/)
  const char* chapters_directory;
};

// Runs a chapter: parses the command line and renders offscreen or opens the window.
// Returns the process exit code (see common/error.hpp).
int run_lesson(Lesson& lesson, const ChapterInfo& chapter, int argc, char** argv);

}  // namespace shadelab

// SHADELAB_LESSON(Type) registers the chapter's lesson (common/lesson_driver.hpp). A chapter
// executable's main() (common/lesson_main.cpp) runs the one lesson linked into it; programs that
// drive several chapters in-process (the benchmark, tests) link their NN_name_lesson objects.
#include "common/lesson_driver.hpp"
#define SHADELAB_LESSON(Type)                                                      \
  namespace {                                                                      \
  [[maybe_unused]] const bool kLessonRegistered = shadelab::register_lesson(       \
      {SHADELAB_CHAPTER_NAME, SHADELAB_CHAPTER_DESCRIPTION, SHADELAB_CHAPTER_DIR,  \
       SHADELAB_CHAPTERS_DIR},                                                     \
      [] { return std::unique_ptr<shadelab::Lesson>(std::make_unique<Type>()); }); \
  }
