// Chapter 01: flat normals. Each face gets one normal, the cross product of two of its edges,
// copied to its own three vertices. Every pixel of a face then shades the same: hard edges.
#include <vector>

#include "01_flat_normals/face_normals.hpp"
#include "common/gpu_mesh.hpp"
#include "common/lesson.hpp"

namespace {

class FlatNormals final : public shadelab::Lesson {
 public:
  void declare(shadelab::OptionSet& options) override {
    options.add_choice("output", {"shaded", "normals"},
                       "shaded: a fixed light; normals: the normal as a colour (debug view)");
  }

  void setup(shadelab::ShaderLibrary& shaders, const shadelab::Scene& scene) override {
    program_ = &shaders.program({"flat.vert", "flat.frag", {}});
    for (const shadelab::SceneObject& object : scene.objects) {
      meshes_.emplace_back(lesson::flat_shaded(object.geometry));
    }
  }

  void draw(const shadelab::Frame& frame) override {
    program_->use();
    program_->set("u_view_projection", frame.projection * frame.view);
    program_->set("u_show_normals", frame.options.is("output", "normals") ? 1 : 0);
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
      program_->set("u_model", frame.scene.objects[i].model);
      program_->set("u_surface_color", frame.scene.objects[i].spec.color);
      meshes_[i].draw();
    }
  }

 private:
  const shadelab::ShaderProgram* program_ = nullptr;
  std::vector<shadelab::GpuMesh> meshes_;
};

}  // namespace

SHADELAB_LESSON(FlatNormals)
