#include "common/app/window_scene.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/platform/gl.hpp"

namespace shadelab {

bool WindowScene::update(const Pipeline& pipeline, const Camera& camera, glm::ivec2 size,
                         const std::string& key, bool force, bool held) {
  const auto now = std::chrono::steady_clock::now();
  if (!full_ || size != size_) {
    size_ = size;
    full_ = std::make_unique<RenderTarget>(size.x, size.y);
    preview_.reset();
    force = true;
  }
  const bool changed = force || key != drawn_key_;
  if (changed) {
    drawn_key_ = key;
    changed_at_ = now;
    full_times_.clear();  // the figure is of what is on screen, not of what was
  }
  const std::chrono::duration<double> since_change = now - changed_at_;
  moving_ = held || since_change.count() < kSettleSeconds;

  if (changed && moving_) {
    drawn_final_ = false;
    const int divisor = preview_divisor();
    if (divisor > 1) {
      const glm::ivec2 reduced = (size + divisor - 1) / divisor;
      if (!preview_ || preview_->width() != reduced.x || preview_->height() != reduced.y) {
        preview_ = std::make_unique<RenderTarget>(reduced.x, reduced.y);
      }
      draw(pipeline, camera, *preview_);
      shown_ = preview_.get();
      return true;
    }
  }
  const bool final_due = !moving_ && !drawn_final_;
  const bool timing_due =
      !moving_ && drawn_final_ && static_cast<int>(full_times_.size()) < kTimedRenders;
  if (!changed && !final_due && !timing_due) return false;
  // A full-size render: the one after a change, the final one once the user lets go, or one of
  // the few more that make the panel's figure a median.
  full_times_.push_back(draw(pipeline, camera, *full_));
  std::vector<double> sorted(full_times_.begin(), full_times_.end());
  std::sort(sorted.begin(), sorted.end());
  last_full_ms_ = sorted[sorted.size() / 2];
  shown_ = full_.get();
  drawn_final_ = !moving_;
  return true;
}

bool WindowScene::make_full(const Pipeline& pipeline, const Camera& camera) {
  if (shows_full()) return false;
  draw(pipeline, camera, *full_);
  shown_ = full_.get();
  return true;
}

double WindowScene::full_ms() const {
  return last_full_ms_;
}

int WindowScene::preview_divisor() const {
  if (!preview_enabled_ || last_full_ms_ <= kPreviewBudgetMs) return 1;
  // Fragment work, which llvmpipe's frame is almost all of, falls with the pixel count: 1/k^2.
  const auto divisor = static_cast<int>(std::ceil(std::sqrt(last_full_ms_ / kPreviewBudgetMs)));
  return std::clamp(divisor, 1, kMaxPreviewDivisor);
}

double WindowScene::draw(const Pipeline& pipeline, const Camera& camera,
                         const RenderTarget& target) {
  const auto started = std::chrono::steady_clock::now();
  pipeline.render(target, camera);
  glFinish();  // the render's own time, not the time to queue it
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - started;
  return took.count();
}

}  // namespace shadelab
