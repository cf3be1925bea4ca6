// The benchmark's outputs: a CSV with one row per variant (and the machine on every row, so a
// row read alone still says where it came from), and an SVG plot of time against error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/result.hpp"

namespace bench {

struct Machine {
  std::string renderer;
  std::string cpu;
};

void write_csv(const std::vector<Result>& results, const Machine& machine,
               const std::filesystem::path& path);

// Median frame time (log x) against the RMSE to the reference (log y, 8-bit units; exact
// results are drawn on the bottom line), one point per variant, one colour per suite.
void write_svg(const std::vector<Result>& results, const Machine& machine,
               const std::filesystem::path& path);

}  // namespace bench
