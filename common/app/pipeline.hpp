// The one path from a view to pixels, for every program that draws a chapter: the chapter
// executable offscreen and in its window, the benchmark and the tests. It declares the lesson's
// options, loads the scene, builds the programs with the chapter's shader folders and draws a
// frame: clear, then the lesson's draw, once per half for a side-by-side view.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "common/app/lesson.hpp"
#include "common/platform/render_target.hpp"
#include "common/scene/camera.hpp"

namespace shadelab {

class Pipeline {
 public:
  // The registered chapter's lesson; throws Error when it was not linked in.
  explicit Pipeline(const std::string& chapter);
  // A lesson written outside the chapters (the benchmark's own variants), with the shader folders
  // of `chapter`; `renew` makes another of it for a later setup() (see there), when there is one.
  Pipeline(std::unique_ptr<Lesson> lesson, const ChapterInfo& chapter,
           std::function<std::unique_ptr<Lesson>()> renew = {});

  // What the lesson declared: its options and its objects' and lights' parameters.
  [[nodiscard]] const ViewSchema& schema() const { return schema_; }
  [[nodiscard]] const ChapterInfo& chapter() const { return chapter_; }
  // Loads the scene (meshes, model matrices) and calls the lesson's setup() with a current
  // context. `shader_dir`, when not empty, replaces the chapter's shader files (an exercise's).
  // The shader library, and so every program it compiled, is kept from the last setup() with
  // the same `shader_dir` (a model dropped onto the window), or from pass_shaders_to(). A lesson
  // expects one setup() (one may append the meshes it builds): set up again, the pipeline
  // starts from a new lesson, the registry's or renew's; a lesson without either is set up once.
  void setup(View view, const std::filesystem::path& shader_dir = {});
  // Hands the shader library and every program it compiled to `next`, a pipeline of the same
  // chapter in the same context, for its setup() with the same folder: the views of one
  // --render-views run each get a new lesson (a lesson expects one setup()) and compile each
  // program once.
  void pass_shaders_to(Pipeline& next);
  // One frame from the view's camera, or from `camera` (the window's orbit).
  void render(const RenderTarget& target) const;
  void render(const RenderTarget& target, const Camera& camera) const;
  // What the lesson said about the last frame rendered (Lesson::frame_note).
  [[nodiscard]] const std::string& frame_note() const { return frame_note_; }

  [[nodiscard]] Lesson& lesson() { return *lesson_; }
  [[nodiscard]] Scene& scene() { return scene_; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] ShaderLibrary& shaders() { return *shaders_; }

 private:
  ChapterInfo chapter_;
  std::unique_ptr<Lesson> lesson_;
  std::function<std::unique_ptr<Lesson>()> renew_;  // another lesson_, for a later setup()
  bool set_up_ = false;
  ViewSchema schema_;
  Scene scene_;
  mutable std::string frame_note_;  // set by render(), which is otherwise const
  std::unique_ptr<ShaderLibrary> shaders_;
  std::filesystem::path shader_dir_;  // the folder shaders_ was made with
};

}  // namespace shadelab
