#include "01_flat_normals/normal_view.hpp"

namespace lesson {

void declare_normal_view(shadelab::OptionSet& options) {
  options.add_choice("output", {"shaded", "normals"},
                     "shaded: a fixed light; normals: the normal as a colour (debug view)");
}

void apply_normal_view(const shadelab::ShaderProgram& program, const shadelab::Options& options) {
  program.set("u_show_normals", options.is("output", "normals") ? 1 : 0);
}

}  // namespace lesson
