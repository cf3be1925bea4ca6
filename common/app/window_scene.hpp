// The scene as the window shows it, drawn no more often than it changes. A still scene is drawn
// at full size a few times (kTimedRenders, so that the panel's figure is a median of warm
// renders) and then shown again from its image, frame after frame. While the user moves it (a
// mouse button held, or a change in the last kSettleSeconds), a scene slower than
// kPreviewBudgetMs is drawn at 1/k of the size each way and scaled up, k chosen from the last
// full-size renders; the full-size image follows as soon as the user lets go. R turns the
// reduced size off. The full-size image is the one --render draws: same pipeline, same size.
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "common/app/pipeline.hpp"
#include "common/platform/render_target.hpp"
#include "common/scene/camera.hpp"

namespace shadelab {

// A full-size render that takes longer than this gets a reduced size while the user moves the
// scene: about 10 ms leaves the panel, the blit and the swap room in a 16.7 ms (60 Hz) frame.
inline constexpr double kPreviewBudgetMs = 10.0;
inline constexpr int kMaxPreviewDivisor = 4;
// Five: under a load that moves a render's time 3x, three renders (the first paying the
// shader's compile) gave a median up to twice the one of 30 renders in a row.
inline constexpr int kTimedRenders = 5;
inline constexpr double kSettleSeconds = 0.15;

class WindowScene {
 public:
  // Draws the scene when what it shows changed since the last draw: `key` names all of that
  // (view, camera, size, what the exercise comparison shows); `force` draws it anyway (shaders
  // reloaded, a model loaded); `held` is true while a mouse button is down. Returns true when it
  // drew, so that a comparison can be laid over the new image.
  bool update(const Pipeline& pipeline, const Camera& camera, glm::ivec2 size,
              const std::string& key, bool force, bool held);
  // Draws the full-size image now unless it is the one shown (a screenshot of a preview).
  bool make_full(const Pipeline& pipeline, const Camera& camera);

  // The image to blit: full size, or the preview, which is smaller than size().
  [[nodiscard]] const RenderTarget& shown() const { return *shown_; }
  [[nodiscard]] bool shows_full() const { return shown_ == full_.get(); }
  [[nodiscard]] glm::ivec2 size() const { return size_; }

  // The median time of the last full-size renders (glFinish included), and how many.
  [[nodiscard]] double full_ms() const;
  [[nodiscard]] int full_renders() const { return static_cast<int>(full_times_.size()); }
  // The divisor a preview is drawn at now (1: the scene is fast enough at full size).
  [[nodiscard]] int preview_divisor() const;
  // True while the user moves the scene (the last update's verdict): no final image yet.
  [[nodiscard]] bool moving() const { return moving_; }
  [[nodiscard]] bool preview_enabled() const { return preview_enabled_; }
  void toggle_preview() { preview_enabled_ = !preview_enabled_; }

 private:
  double draw(const Pipeline& pipeline, const Camera& camera, const RenderTarget& target);

  glm::ivec2 size_{0};
  std::unique_ptr<RenderTarget> full_;
  std::unique_ptr<RenderTarget> preview_;
  const RenderTarget* shown_ = nullptr;
  std::string drawn_key_;
  bool drawn_final_ = false;  // drawn at full size with the user at rest, the samples counted
  std::chrono::steady_clock::time_point changed_at_{};
  std::deque<double> full_times_;  // ms, the full-size renders of what is drawn now
  double last_full_ms_ = 0.0;      // their median when last known, for the preview's divisor
  bool moving_ = false;
  bool preview_enabled_ = true;
};

}  // namespace shadelab
