#include "common/app/solution_compare.hpp"

#include <glm/common.hpp>
#include <imgui.h>

#include <fstream>
#include <unistd.h>

#include "common/core/error.hpp"
#include "common/platform/gl.hpp"
#include "common/core/subprocess.hpp"

namespace shadelab {

namespace fs = std::filesystem;

SolutionCompare::SolutionCompare(fs::path solution_executable)
    : executable_(std::move(solution_executable)),
      folder_(fs::temp_directory_path() / ("shadelab-solution-" + std::to_string(getpid()))) {
  fs::create_directories(folder_);
  glGenTextures(1, &texture_);
  glGenFramebuffers(1, &framebuffer_);
}

SolutionCompare::~SolutionCompare() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &texture_);
  std::error_code ignored;
  fs::remove_all(folder_, ignored);
}

void SolutionCompare::panel() {
  if (!ImGui::CollapsingHeader("Exercise", ImGuiTreeNodeFlags_DefaultOpen)) return;
  int mode = static_cast<int>(mode_);
  ImGui::RadioButton("yours", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("solution", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("difference x4", &mode, 2);
  mode_ = static_cast<Mode>(mode);
  if (!error_.empty()) ImGui::TextColored(ImVec4(1.0F, 0.4F, 0.4F, 1.0F), "%s", error_.c_str());
}

const char* SolutionCompare::mode_name() const {
  switch (mode_) {
    case Mode::student: return "yours";
    case Mode::solution: return "solution";
    case Mode::difference: return "difference";
  }
  return "";
}

void SolutionCompare::render_solution(const std::string& view_json, int width, int height) {
  const fs::path view = folder_ / "view.json";
  const fs::path image = folder_ / "solution.pfm";
  std::ofstream(view) << view_json;
  const ProcessResult run = run_process(
      {executable_.string(), "--view", view.string(), "--render", image.string(), "--size",
       std::to_string(width) + "x" + std::to_string(height)},
      ProcessLimits{});
  if (!run.succeeded()) {
    error_ = "the solution could not render: " + run.output.substr(0, run.output.find('\n'));
    solution_ = Image(width, height);
    return;
  }
  error_.clear();
  solution_ = read_pfm(image);
}

void SolutionCompare::apply(const Scene& scene, const Camera& camera, const RenderTarget& target,
                            bool settled) {
  if (mode_ == Mode::student) return;
  View shown = scene.view;
  shown.camera = camera;
  const std::string key = view_to_json(shown) + std::to_string(target.width()) + "x" +
                          std::to_string(target.height());
  if (key != rendered_key_ && settled) {
    render_solution(view_to_json(shown), target.width(), target.height());
    rendered_key_ = key;
  }
  if (solution_.width != target.width() || solution_.height != target.height()) return;
  if (mode_ == Mode::solution) {
    show(solution_, target);
    return;
  }
  Image difference = target.read();
  for (std::size_t i = 0; i < difference.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(glm::vec3(difference.pixels[i]) - glm::vec3(solution_.pixels[i]));
    difference.pixels[i] = glm::vec4(glm::min(d * 4.0F, glm::vec3(1.0F)), 1.0F);
  }
  show(difference, target);
}

void SolutionCompare::show(const Image& image, const RenderTarget& target) {
  // Images start at the top row, OpenGL at the bottom: upload the rows in reverse.
  Image flipped(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) flipped.at(x, y) = image.at(x, image.height - 1 - y);
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT,
               flipped.pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer());
  glBlitFramebuffer(0, 0, image.width, image.height, 0, 0, target.width(), target.height(),
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace shadelab
