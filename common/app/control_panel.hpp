// The window's Dear ImGui sidebar: the frame time, the chapter's options (and a side-by-side
// comparison of one of them), the materials and lights of the view, shader errors, and a few
// actions. It can be collapsed to a narrow strip; the scene always renders beside it.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "common/app/lesson.hpp"

namespace shadelab {

struct PanelRequests {
  bool reset_camera = false;
  bool screenshot = false;
  bool save_view = false;  // what is on screen, as a view file (for new test cases)
};

// The sidebar's width in ImGui's units (pixels at 100% scale), open and collapsed. Wide enough
// for the longest label and a slider beside nothing: labels sit on their own line.
inline constexpr float kPanelWidth = 340.0F;
inline constexpr float kCollapsedPanelWidth = 28.0F;

struct PanelState {
  bool open = true;
};

// What the panel reports besides the scene.
struct PanelStatus {
  std::string chapter;       // the chapter's folder name, NN_name
  std::string backend;       // the renderer, for bug reports (at the bottom)
  std::string shader_error;  // the last failed reload's log, or empty
  double frame_ms = 0.0;     // the full-size render's median time (common/app/window_scene.hpp)
  int frames_timed = 0;
  double window_ms = 0.0;    // the whole frame's median time, scene or not: what the user feels
  int window_frames = 0;
  int preview_divisor = 1;   // the scene is drawn at 1/this each way while it moves
  bool preview_enabled = true;
  std::string frame_note;           // the lesson's (Lesson::frame_note)
  std::function<void()> extra = {};  // more controls (the exercise's comparison)
};

// The panel's frame-time line: "36.5 ms a frame (median of 5), 20 lights". The frame time is the
// full-size render alone (glFinish included), the cost of the image as --render draws it, not
// the frame-to-frame time, which the display's refresh rate would cap and which a still scene
// shown from its image does not pay. A run with --frames prints it too (app.cpp).
std::string frame_time_line(const PanelStatus& status, std::size_t lights);
// The line under it: "window 4.1 ms a frame; moving: 1/3 size (R)", the whole frame's median
// over the last 30 (the scene or its image, panel, blit, swap), and the size a moving scene is
// drawn at (R turns the reduction off and on).
std::string window_time_line(const PanelStatus& status);

// Draws the sidebar and returns what the user asked for. The scene belongs right of
// panel_pixels() framebuffer pixels.
PanelRequests draw_control_panel(Lesson& lesson, const ViewSchema& schema, Scene& scene,
                                 PanelState& state, const PanelStatus& status);
int panel_pixels(const PanelState& state);

}  // namespace shadelab
