#include "common/app/pipeline.hpp"

#include <iostream>
#include <utility>

#include "common/app/lesson_registry.hpp"
#include "common/gpu/parameter_uniforms.hpp"
#include "common/platform/gl.hpp"

namespace shadelab {
namespace {

// Clears `target` and lets the lesson draw the scene from `camera`; for a side-by-side view, once
// per half (scissored), with the compared option set to each of its two values, then the seam.
// Returns the lesson's note on the frame (the right half's, for a split view).
std::string draw_frame(Lesson& lesson, const Scene& scene, const Camera& camera,
                       const RenderTarget& target) {
  const View& view = scene.view;
  target.bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(view.background.r, view.background.g, view.background.b, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  const glm::ivec2 size(target.width(), target.height());
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  const glm::mat4 view_matrix = camera.view();
  const glm::mat4 projection = camera.projection(aspect);
  std::string note;
  auto draw = [&](const Options& options) {
    const Frame frame{scene, options, view_matrix, projection, camera.position, size};
    lesson.draw(frame);
    note = lesson.frame_note(frame);
  };
  if (!view.split) {
    draw(view.options);
    return note;
  }
  Options left = view.options;
  Options right = view.options;
  left[view.split->option] = view.split->left;
  right[view.split->option] = view.split->right;
  const int half = size.x / 2;
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, half, size.y);
  draw(left);
  glScissor(half, 0, size.x - half, size.y);
  draw(right);
  // The seam (on_split_seam's two columns), over both halves' edge pixels.
  glScissor(half - 1, 0, 2, size.y);
  glClearColor(kSplitSeamGrey, kSplitSeamGrey, kSplitSeamGrey, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  return note;
}

}  // namespace

Pipeline::Pipeline(const std::string& chapter)
    : Pipeline(make_registered_lesson(chapter), registered_chapter(chapter),
               [chapter] { return make_registered_lesson(chapter); }) {}

Pipeline::Pipeline(std::unique_ptr<Lesson> lesson, const ChapterInfo& chapter,
                   std::function<std::unique_ptr<Lesson>()> renew)
    : chapter_(chapter), lesson_(std::move(lesson)), renew_(std::move(renew)) {
  lesson_->declare(schema_.options);
  lesson_->declare_object(schema_.object);
  lesson_->declare_light(schema_.light);
}

void Pipeline::setup(View view, const std::filesystem::path& shader_dir) {
  scene_ = load_scene(std::move(view));
  for (const std::string& warning : scene_.view.warnings) {
    std::cerr << chapter_.name << ": warning: " << warning << "\n";
  }
  if (!shaders_ || shader_dir != shader_dir_) {
    shaders_ = std::make_unique<ShaderLibrary>(chapter_.directory, chapter_.chapters_directory,
                                               shader_dir);
    shader_dir_ = shader_dir;
    // The fields the chapter's light parameters add to a GLSL light struct: a struct that takes
    // them names LIGHT_PARAMETERS among its members.
    shaders_->define("LIGHT_PARAMETERS " + glsl_fields(schema_.light));
  }
  if (set_up_ && renew_) {
    lesson_ = renew_();
    ViewSchema same;  // declared as the first lesson did: schema_ stays what the view was read by
    lesson_->declare(same.options);
    lesson_->declare_object(same.object);
    lesson_->declare_light(same.light);
  }
  lesson_->setup(*shaders_, scene_);
  set_up_ = true;
}

void Pipeline::pass_shaders_to(Pipeline& next) {
  next.shaders_ = std::move(shaders_);
  next.shader_dir_ = shader_dir_;
}

void Pipeline::render(const RenderTarget& target) const {
  render(target, scene_.view.camera);
}

void Pipeline::render(const RenderTarget& target, const Camera& camera) const {
  frame_note_ = draw_frame(*lesson_, scene_, camera, target);
}

}  // namespace shadelab
