// reference_check: renders a view with a chapter executable and with the CPU reference renderer
// (reference/) and prints how far apart they are; with bounds, fails beyond them.
//   reference_check --exe build/bin/05_lambert --view V.json [--size 256x256]
//                   [--reference ref.pfm] [--error err.png] [--max-8bit B] [--p99-8bit P]

#include <iostream>

#include "common/core/arguments.hpp"
#include "common/core/error.hpp"
#include "reference/chapter_render.hpp"
#include "reference/error_metrics.hpp"

using namespace shadelab;

int main(int argc, char** argv) {
  shadelab::Arguments app(
      "Compares a chapter's render of a view with the double-precision reference",
      "reference_check");
  std::string exe;
  std::string view_path;
  std::string size = "256x256";
  std::string reference_out;
  std::string error_out;
  std::string render_out = "reference_check_render.pfm";
  double max_8bit = -1.0;
  double p99_8bit = -1.0;
  bool approximate = false;
  app.option("--exe", exe, "the chapter executable").required();
  app.option("--view", view_path, "the view file").required();
  app.option("--size", size, "WxH");
  app.option("--render", render_out, "where the chapter's float render goes (.pfm)");
  app.option("--reference", reference_out, "write the reference image (.pfm or .png)");
  app.option("--error", error_out,
             "write the error image (.png): |difference| x 16, "
             "magenta where not compared");
  app.option("--max-8bit", max_8bit, "fail when the largest 8-bit difference exceeds this");
  app.option("--p99-8bit", p99_8bit, "fail when the 99th percentile exceeds this");
  app.flag("--include-approximate", approximate,
           "also compare pixels rendered with an approximate option (flat, per-vertex, ...)");
  if (const auto done = app.parse(argc, argv)) return *done;
  try {
    int width = 0;
    int height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 3 || height < 3) {
      throw UsageError("--size: expected WxH, got " + size);
    }
    const reference::ChapterModel chapter = reference::ask_chapter(exe);
    const View view = load_view(view_path, chapter.schema);
    const Image render = reference::render_with_chapter(exe, view_path, width, height, render_out);
    const reference::ReferenceImage ref = reference::render_reference(view, chapter, width, height);
    const reference::ErrorMetrics metrics =
        reference::compare_to_reference(render, ref, {approximate});
    if (!reference_out.empty()) write_image(ref.to_image(), reference_out);
    if (!error_out.empty()) write_image(metrics.error, error_out);
    std::cout << chapter.name << " " << view_path << ": " << metrics.summary() << "\n";
    bool ok = metrics.non_finite == 0 && metrics.compared > 0;
    if (metrics.compared == 0) std::cout << "  nothing to compare (no interior pixel)\n";
    if (max_8bit >= 0 && metrics.max_8bit > max_8bit) {
      std::cout << "  FAIL: max 8-bit " << metrics.max_8bit << " > bound " << max_8bit << "\n";
      ok = false;
    }
    if (p99_8bit >= 0 && metrics.p99_8bit > p99_8bit) {
      std::cout << "  FAIL: p99 8-bit " << metrics.p99_8bit << " > bound " << p99_8bit << "\n";
      ok = false;
    }
    return ok ? 0 : 1;
  } catch (const UsageError& error) {
    std::cerr << "reference_check: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "reference_check: " << error.what() << "\n";
    return 1;
  }
}
