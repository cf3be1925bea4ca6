// Grading one submission: each case is one view, rendered by the solution (the reference, before
// any student code runs) and by the submission (in a child process with time and memory limits),
// then compared with the golden-test metric. A chapter scores the share of its views that pass.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/core/image_compare.hpp"

namespace grader {

struct Paths {
  std::filesystem::path source_dir;  // the repository
  std::filesystem::path binary_dir;  // its build (solution executables, exported libraries)
};

struct Request {
  std::vector<std::string> chapters;   // NN_name; empty: every chapter with an exercise
  std::filesystem::path submission;    // laid out as NN_name/FILE; empty: the working copy
  std::filesystem::path hidden_views;  // NN_name/*.json views students never saw
  bool show_hidden = false;            // report hidden views' images and metrics too
  std::filesystem::path out;           // reports and images
  double seconds_per_render = 20.0;
  double seconds_per_compile = 300.0;  // one chapter's C++: configure, compile and link
  // Every student process in a bubblewrap sandbox (see sandbox.hpp). Off only for a student
  // grading their own work on a machine without user namespaces.
  bool sandbox = true;
  // References rendered earlier (a batch renders them once for the class), as
  // NN_name/VIEW.pfm; empty: rendered here, before any student code runs.
  std::filesystem::path references;
  // Where references are kept between runs (reference_cache.hpp); empty: rendered every run.
  std::filesystem::path reference_cache;
  std::string backend;  // the chapters' --backend (osmesa, egl): empty, their default
  bool hints = true;    // compare failing views with the chapter's known mistakes
  // The goldens beside the views (VIEW.png) are the references: a course export has no
  // solutions to render (grader/course_export.py).
  bool goldens = false;
  // In a course export, the chapters whose exercise is the student's own work there: a chapter
  // that fails says so when it builds on one of them that fails too.
  std::vector<std::string> students_chapters;
};

struct CaseResult {
  std::string description;  // the view's own words, shown with the result
  std::string chapter;
  std::string view;  // file stem
  bool hidden = false;
  bool passed = false;
  std::string message;  // one line: the metric, or why the case failed
  std::string details;  // a compiler's or the program's output, when there is one
  std::filesystem::path expected, actual, difference;  // PNGs; empty when not shown
  std::string explanation;  // what is wrong, in words (see feedback.hpp)
  std::string hint;         // the known mistake the image looks like (see mistakes.hpp), or ""
  std::string difference_note;  // what the colours of `difference` mean
  std::filesystem::path boosted_expected, boosted_actual;  // a dark view, exposure raised
  float exposure = 1.0F;
  double seconds = 0.0;
};

struct ChapterResult {
  std::string chapter;
  std::vector<CaseResult> cases;
  std::string note;  // what else the student should know (an earlier exercise to fix first)
  [[nodiscard]] int passed() const;
  [[nodiscard]] double score() const;  // 0..1, the share of cases passed
};

// Where a run's references came from: how a second run shows that it rendered none.
struct ReferenceCounts {
  int rendered = 0;    // by the solutions, in this run
  int from_cache = 0;  // found in the reference cache
  int given = 0;       // from --references (a batch's child) or the goldens (a course export)
};

struct Report {
  std::vector<ChapterResult> chapters;
  double seconds = 0.0;
  ReferenceCounts references;
  [[nodiscard]] double points() const;  // one point per chapter, partial credit
  [[nodiscard]] bool all_passed() const;
};

// The chapters that have an exercise/ folder, in order.
std::vector<std::string> chapters_with_exercises(const Paths& paths);

// A view to grade: a chapter's own, or an instructor's hidden one.
struct View {
  std::string chapter;
  std::filesystem::path file;
  bool hidden = false;
};

// The views of `chapters`: each chapter's views/*.json, then the hidden ones under
// `hidden_views`/NN_name/. Throws UsageError when `hidden_views` is not laid out that way.
std::vector<View> views_to_grade(const Paths& paths, const std::vector<std::string>& chapters,
                                 const std::filesystem::path& hidden_views);

// The earlier chapters `chapter` builds on (USES in its CMakeLists.txt, and theirs), in order.
std::vector<std::string> chapters_built_on(const Paths& paths, const std::string& chapter);

// Reads a reference image: NAME.pfm as the grader renders them, or an 8-bit NAME.png (a
// golden); throws shadelab::Error naming both when neither is there.
shadelab::Image read_reference(const std::filesystem::path& without_extension);

// How long the solution took to render the reference `without_extension`.pfm (the
// .seconds file render_references writes beside it); 0 when not known (a golden).
double read_reference_seconds(const std::filesystem::path& without_extension);

// Renders every view with its chapter's solution into `folder`/NN_name/VIEW.pfm, and the time it
// took into VIEW.seconds; a render that runs out of time is tried once more with a longer limit.
// Throws shadelab::Error (naming the view and the solution's output, or, for a second time-out,
// the machine's load) when one cannot be rendered.
void render_references(const Paths& paths, const std::vector<View>& views,
                       const std::filesystem::path& folder, double seconds_per_render,
                       const std::string& backend = {});

// Fills `folder` (created private) as render_references() does, taking each view's reference
// from `cache` (a folder, see reference_cache.hpp; empty: none) where it is there and storing
// the ones it renders there; says how many came from where.
ReferenceCounts prepare_references(const Paths& paths, const std::vector<View>& views,
                                   const std::filesystem::path& folder,
                                   const std::filesystem::path& cache, double seconds_per_render,
                                   const std::string& backend = {});

// Grades; throws shadelab::Error for internal failures (a missing solution build, say). A
// submission's own failures (missing files, compile errors, crashes, time-outs, NaN) are failed
// cases with a message, never exceptions.
Report grade(const Paths& paths, const Request& request);

// What a student process can see: every path inside each kind of sandbox that grading
// `request`'s chapters uses (a C++ build, a render, a check), one "KIND CHAPTER PATH" a line, the
// system's folders (/usr, /proc, /dev, /sys) left out. The submission is staged and built first.
std::string list_visible(const Paths& paths, const Request& request);

}  // namespace grader
