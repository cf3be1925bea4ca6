// The command line every chapter executable shares (see `NN_name --help`).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/platform/context.hpp"

namespace shadelab {

constexpr int kMaxImageSide = 8192;  // a 8192x8192 float image is already 1 GiB

struct Settings {
  std::filesystem::path view;    // --view; empty: the chapter's views/default.json
  std::filesystem::path render;  // --render OUT.png|OUT.pfm: one offscreen frame, then exit
  int width = 512;               // --size WxH: the image; in a window, the window
  int height = 512;
  bool size_given = false;       // without --size a window opens at 1280x720 (or the screen)
  std::filesystem::path shaders;     // --shaders DIR: the chapter's shader files from DIR
  bool exercise = false;             // --exercise: the shaders of the chapter's exercise/ folder
  int frames = 0;                    // --frames N: close the window after N frames
  std::filesystem::path screenshot;  // --screenshot OUT.png: saved when the window closes
  Backend backend = Backend::automatic;
  bool describe = false;  // --describe: print the chapter's description as JSON and exit
  std::filesystem::path mesh;  // --mesh FILE.obj: the view's objects replaced by this model
  std::filesystem::path render_views;  // --render-views LIST.json: many views, one context
};

// One entry of a --render-views list: a view, where its image goes and, for a program that
// drives the chapter (the grader), where its messages and its outcome go and how long it may take.
struct ViewJob {
  std::filesystem::path view;
  std::filesystem::path output;  // .png or .pfm; default: the view's name, .png, here
  std::filesystem::path log;     // the view's stdout and stderr; empty: the program's own
  std::filesystem::path status;  // "EXIT_CODE MILLISECONDS" when the view is done; empty: none
  double seconds = 0.0;          // the view's time limit; 0: none
};

// Reads a --render-views list: a JSON array whose entries are a view file's name or an object
// {"view", "output", "log", "status", "seconds"}. Throws UsageError naming the file and the entry.
std::vector<ViewJob> read_view_list(const std::filesystem::path& file);

// Parses argv. Returns std::nullopt after printing --help; throws UsageError for bad arguments.
std::optional<Settings> parse_command_line(int argc, char** argv, const std::string& name,
                                           const std::string& description);

// Parses "WxH" (each side 1..kMaxImageSide); throws UsageError naming `flag` otherwise.
void parse_size(const std::string& text, const std::string& flag, int& width, int& height);

}  // namespace shadelab
