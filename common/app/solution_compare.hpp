// The window's exercise mode: show the student's render, the solution's, or their difference.
// The solution is another program (the chapter built from the solution files), so its image is
// rendered by running that program on the view as it is on screen (camera, lights, options),
// whenever that view changes and the mouse is at rest.
#pragma once

#include <filesystem>
#include <string>

#include "common/scene/camera.hpp"
#include "common/core/image.hpp"
#include "common/platform/render_target.hpp"
#include "common/scene/scene.hpp"

namespace shadelab {

class SolutionCompare {
 public:
  enum class Mode { student, solution, difference };

  explicit SolutionCompare(std::filesystem::path solution_executable);
  SolutionCompare(const SolutionCompare&) = delete;
  SolutionCompare& operator=(const SolutionCompare&) = delete;
  ~SolutionCompare();

  // The radio buttons, in the control panel.
  void panel();
  // After the student's frame is in `target`: replaces it with the solution or the difference
  // when those are shown. `settled` is false while the user drags (no new solution render).
  void apply(const Scene& scene, const Camera& camera, const RenderTarget& target, bool settled);
  // What is shown, as a word: the window draws its scene again when this changes.
  [[nodiscard]] const char* mode_name() const;

 private:
  void render_solution(const std::string& view_json, int width, int height);
  void show(const Image& image, const RenderTarget& target);

  std::filesystem::path executable_;
  std::filesystem::path folder_;
  Mode mode_ = Mode::student;
  std::string rendered_key_;  // the view and size the solution image belongs to
  Image solution_;
  std::string error_;
  unsigned texture_ = 0;
  unsigned framebuffer_ = 0;
};

}  // namespace shadelab
