// The window's Dear ImGui panel: the chapter's options (and a side-by-side comparison of one of
// them), the lights and materials of the view, shader errors, and a few actions.
#pragma once

#include <optional>
#include <string>

#include "common/app/lesson.hpp"

namespace shadelab {

struct PanelRequests {
  bool reset_camera = false;
  bool screenshot = false;
  bool save_view = false;  // what is on screen, as a view file (for new test cases)
};

PanelRequests draw_control_panel(Lesson& lesson, const ViewSchema& schema, Scene& scene,
                                 const std::string& shader_error, const std::string& status);

}  // namespace shadelab
