// Frame times: warm-up frames first (shader compilation, first-touch allocations), then frames
// timed one by one with glFinish() inside the timed region, so a frame's time includes all of
// its GPU (here: llvmpipe's rasterizer threads) work, not just the submission. Each frame is
// timed twice: wall time, and the CPU time of the whole process (every thread, llvmpipe's
// included), which a loaded machine disturbs far less (platform notes: rows moved 3.4x in wall
// time between runs while CPU time stayed within 4%).
#pragma once

#include <functional>
#include <vector>

namespace bench {

struct FrameBudget {
  int warm_up = 3;
  int min_frames = 5;
  int max_frames = 200;
  double max_seconds = 2.0;  // stop after this much timed rendering once min_frames are done
};

struct FrameTimes {
  int frames = 0;
  double median_ms = 0;
  double p10_ms = 0;
  double p90_ms = 0;
  double cpu_median_ms = -1;  // process CPU time per frame; -1 where not measured
};

// Calls `frame` (which issues one frame's GL work) until the budget is spent.
FrameTimes time_frames(const std::function<void()>& frame, const FrameBudget& budget);

// Several variants of one scene, interleaved: each round renders one frame of every variant
// that still needs frames, so a change in the machine's load falls on all of them alike. A
// variant is done after `min_frames`, or once it has spent `max_seconds` (a slow one: at least
// one frame); max_frames is not used.
std::vector<FrameTimes> time_interleaved(const std::vector<std::function<void()>>& frames,
                                         const FrameBudget& budget);

// The same for CPU-only work: the time of one call, median over repetitions.
FrameTimes time_calls(const std::function<void()>& call, const FrameBudget& budget);

// The 1-minute load average (getloadavg), -1 where unavailable.
double load_average();

}  // namespace bench
