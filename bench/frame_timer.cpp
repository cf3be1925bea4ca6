#include "bench/frame_timer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "common/platform/gl.hpp"

namespace bench {
namespace {

using Clock = std::chrono::steady_clock;

double percentile(const std::vector<double>& sorted, double share) {
  const double at = share * static_cast<double>(sorted.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(at));
  const std::size_t high = std::min(low + 1, sorted.size() - 1);
  return sorted[low] + (sorted[high] - sorted[low]) * (at - static_cast<double>(low));
}

double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

// Collects one variant's frames.
struct Samples {
  std::vector<double> wall;
  std::vector<double> cpu;
  double spent = 0.0;

  void time(const std::function<void()>& run) {
    const double cpu_start = process_cpu_ms();
    const Clock::time_point start = Clock::now();
    run();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    cpu.push_back(process_cpu_ms() - cpu_start);
    wall.push_back(seconds * 1e3);
    spent += seconds;
  }
  [[nodiscard]] bool done(const FrameBudget& budget) const {
    // "At least min_frames, or max_seconds for a slow variant" (at least one frame).
    const auto n = static_cast<int>(wall.size());
    return n >= budget.min_frames || (n >= 1 && spent >= budget.max_seconds);
  }
  FrameTimes result() {
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {static_cast<int>(wall.size()), percentile(wall, 0.5), percentile(wall, 0.1),
            percentile(wall, 0.9), percentile(cpu, 0.5)};
  }
};

FrameTimes measure(const std::function<void()>& run, const FrameBudget& budget) {
  for (int i = 0; i < budget.warm_up; ++i) run();
  Samples samples;
  while (static_cast<int>(samples.wall.size()) < budget.max_frames &&
         (static_cast<int>(samples.wall.size()) < budget.min_frames ||
          samples.spent < budget.max_seconds)) {
    samples.time(run);
  }
  return samples.result();
}

}  // namespace

FrameTimes time_frames(const std::function<void()>& frame, const FrameBudget& budget) {
  glFinish();  // nothing queued before the first frame counts
  return measure(
      [&] {
        frame();
        glFinish();
      },
      budget);
}

std::vector<FrameTimes> time_interleaved(const std::vector<std::function<void()>>& frames,
                                         const FrameBudget& budget) {
  const auto finished = [](const std::function<void()>& frame) {
    return [&frame] {
      frame();
      glFinish();
    };
  };
  for (const auto& frame : frames) {
    glFinish();
    // A slow variant warms up with one frame only: it would spend the whole budget otherwise.
    for (int i = 0; i < budget.warm_up; ++i) {
      const Clock::time_point start = Clock::now();
      finished(frame)();
      if (std::chrono::duration<double>(Clock::now() - start).count() > 0.25) break;
    }
  }
  std::vector<Samples> samples(frames.size());
  for (bool more = true; more;) {
    more = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (samples[i].done(budget)) continue;
      samples[i].time(finished(frames[i]));
      more = true;
    }
  }
  std::vector<FrameTimes> results;
  for (Samples& s : samples) results.push_back(s.result());
  return results;
}

FrameTimes time_calls(const std::function<void()>& call, const FrameBudget& budget) {
  FrameTimes times = measure(call, budget);
  times.cpu_median_ms = -1;  // single-threaded: the same as wall time
  return times;
}

double load_average() {
  double load[1] = {-1.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

}  // namespace bench
