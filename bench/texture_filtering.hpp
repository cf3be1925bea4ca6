// Chapter 11's texture filters, time against error: a fine checker on a floor that recedes to
// the horizon (heavy minification), drawn with nearest, bilinear and trilinear (mipmapped)
// sampling. The error is not against reference/, which takes one sample per pixel and aliases
// just as a one-tap filter does, but against the chapter's own render supersampled 8 x 8 and
// box-filtered down: the average of the texture over each pixel's footprint, which is what a
// filter should approximate.
#pragma once

#include <filesystem>
#include <string>

#include "bench/result.hpp"

namespace bench {

// One row per filter ("nearest", "linear", "trilinear") at size x size pixels; the views are
// written under `out`/views/ for re-rendering with the chapter.
Result texture_filter_result(const std::string& filter, int size, const FrameBudget& budget,
                             const std::filesystem::path& out);

}  // namespace bench
