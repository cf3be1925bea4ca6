// golden_check: renders one view with a chapter executable (in a child process) and compares the
// result with its golden image. Used by CTest for every golden view, by the mutation tests (which
// edit one shader file first and expect the comparison to fail) and by `./shadelab bless`.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/core/arguments.hpp"
#include "common/core/error.hpp"
#include "common/core/image_compare.hpp"
#include "common/core/subprocess.hpp"

namespace fs = std::filesystem;
using namespace shadelab;

namespace {

struct Mutation {
  std::string file;     // a shader file in the chapter's folder, or "NN_name/file" of another
  std::string find;     // text that must occur exactly once in it
  std::string replace;  // what it becomes
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes the mutated copy of one shader into `folder`; the chapter loads it through --shaders.
// The chapter's other shader files are copied next to it first: a file included without a folder
// is searched next to the including file, so a mutated .glsl that the chapter's own shaders
// include is picked up too (not only a main .vert or .frag).
void apply_mutation(const Mutation& mutation, const fs::path& chapter_dir, const fs::path& folder) {
  fs::create_directories(folder);
  for (const fs::directory_entry& entry : fs::directory_iterator(chapter_dir)) {
    const fs::path ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".vert" || ext == ".frag" || ext == ".glsl")) {
      fs::copy_file(entry.path(), folder / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
    }
  }
  // A file with a folder ("07_attenuation/attenuation.glsl") is an earlier chapter's, which this
  // chapter includes by that name: the copy goes to the same name under `folder`, searched first.
  const fs::path file = mutation.file;
  const fs::path source =
      file.has_parent_path() ? chapter_dir.parent_path() / file : chapter_dir / file;
  std::string text = read_text(source);
  const auto at = text.find(mutation.find);
  if (at == std::string::npos || text.find(mutation.find, at + 1) != std::string::npos) {
    throw Error("mutation: '" + mutation.find + "' must occur exactly once in " + mutation.file +
                " (did the shader change? update the mutation)");
  }
  text.replace(at, mutation.find.size(), mutation.replace);
  fs::create_directories((folder / file).parent_path());
  std::ofstream(folder / file) << text;
}

}  // namespace

int main(int argc, char** argv) {
  shadelab::Arguments app("Render a view and compare it with its golden image", "golden_check");
  fs::path exe, chapter_dir, view, golden, out;
  Mutation mutation;
  bool expect_mismatch = false;
  bool bless = false;
  CompareThresholds thresholds;
  app.option("--exe", exe, "Chapter executable").required();
  app.option("--chapter-dir", chapter_dir, "Chapter source folder (for mutations)");
  app.option("--view", view, "View file").required();
  app.option("--golden", golden, "Golden PNG").required();
  app.option("--out", out, "Folder for actual and difference images").required();
  app.option("--mutate", mutation.file, "Shader file to mutate before rendering");
  app.option("--find", mutation.find, "Text to replace in the mutated file");
  app.option("--replace", mutation.replace, "Replacement text");
  app.flag("--expect-mismatch", expect_mismatch, "Pass only if the images differ");
  app.flag("--bless", bless, "Write the render as the new golden image");
  app.option("--tolerance", thresholds.tolerance, "Per-channel tolerance, 8-bit units");
  app.option("--max-off", thresholds.max_off_fraction, "Largest share of off pixels");
  if (const auto done = app.parse(argc, argv)) return *done;

  try {
    const std::string name = view.stem().string();
    fs::create_directories(out);
    const fs::path actual = out / (name + ".actual.png");
    std::vector<std::string> command = {exe.string(),    "--view", view.string(), "--render",
                                        actual.string(), "--size", "256x256"};
    if (!mutation.file.empty()) {
      const fs::path folder = out / (name + ".mutated");
      apply_mutation(mutation, chapter_dir, folder);
      command.insert(command.end(), {"--shaders", folder.string()});
    }
    const ProcessLimits limits;
    const ProcessResult run = run_process(command, limits);
    if (!run.succeeded()) {
      std::cerr << "FAIL " << name << ": the chapter " << run.describe(limits.seconds) << ":\n"
                << run.output;
      return kExitFailure;
    }
    if (bless) {
      const bool existed = fs::exists(golden);
      std::string change = "new";
      if (existed) {
        const CompareResult before = compare_images(read_png(actual), read_png(golden), {0, 0.0});
        change = before.max_difference == 0 ? "unchanged" : "changed: " + before.summary();
      }
      fs::create_directories(golden.parent_path());
      fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
      std::cout << golden.string() << ": " << change << "\n";
      return kExitSuccess;
    }
    if (!fs::exists(golden)) {
      std::cerr << "FAIL " << name << ": no golden image " << golden.string()
                << " (run ./shadelab bless to create it)\n";
      return kExitFailure;
    }
    const CompareResult result = compare_images(read_png(actual), read_png(golden), thresholds);
    const fs::path difference = out / (name + ".diff.png");
    if (result.same_size) write_png(result.difference, difference);
    const bool matched = result.passed(thresholds);
    const bool ok = matched != expect_mismatch;
    std::cout << (ok ? "PASS " : "FAIL ") << name
              << (expect_mismatch ? " (expects a mismatch)" : "") << ": " << result.summary()
              << " [tolerance " << thresholds.tolerance << ", max off "
              << thresholds.max_off_fraction * 100.0 << "%]\n";
    if (!ok) {
      std::cout << "  expected: " << golden.string() << "\n  actual:   " << actual.string()
                << "\n  diff:     " << difference.string() << "\n";
    }
    return ok ? kExitSuccess : kExitFailure;
  } catch (const Error& error) {
    std::cerr << "golden_check: " << error.what() << "\n";
    return kExitFailure;
  }
}
