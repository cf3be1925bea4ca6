// One benchmark point: a technique variant's frame time and its error against the reference.
#pragma once

#include <string>

#include "bench/frame_timer.hpp"

namespace bench {

struct Result {
  std::string suite;    // which comparison: "tessellation", "many_lights", ...
  std::string variant;  // "per_vertex 32 seg 256px"
  std::string chapter;
  int segments = 0;  // the sphere's tessellation, 0 where not a sphere sweep
  int lights = 0;    // the scene's light count, 0 where not a many-lights row
  double lights_per_pixel = -1;  // lights evaluated per covered pixel, -1 where not counted
  // CPU ms to build the method's light lists: what a moving camera or light adds to a frame
  // (a still frame reuses them). -1 where a method builds none.
  double list_ms = -1;
  int width = 0;
  int height = 0;
  FrameTimes time;
  // Against reference/ (8-bit units); -1 where no image is compared (CPU timings).
  double max_8bit = -1;
  double p99_8bit = -1;
  double rmse_8bit = -1;
  double load = -1;  // the 1-minute load average while it ran (getloadavg)
  std::string note;
};

}  // namespace bench
