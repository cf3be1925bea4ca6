// Frame times: warm-up frames first (shader compilation, first-touch allocations), then frames
// timed one by one with glFinish() inside the timed region, so a frame's time includes all of
// its GPU (here: llvmpipe's rasterizer threads) work, not just the submission.
#pragma once

#include <functional>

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
};

// Calls `frame` (which issues one frame's GL work) until the budget is spent.
FrameTimes time_frames(const std::function<void()>& frame, const FrameBudget& budget);

// The same for CPU-only work: the time of one call, median over repetitions.
FrameTimes time_calls(const std::function<void()>& call, const FrameBudget& budget);

}  // namespace bench
