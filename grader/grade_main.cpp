// shadelab_grade: grades exercises against the chapters' solutions (see `./shadelab grade --help`).
// One submission: reports in every format under --out, the chosen one on stdout. A batch (a folder
// of submissions, one per student): each graded by a child grader, in parallel, into a gradebook.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <thread>

#include "batch.hpp"
#include "cleanup.hpp"
#include "common/core/arguments.hpp"
#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/core/subprocess.hpp"
#include "grading.hpp"
#include "reference_cache.hpp"
#include "reports.hpp"
#include "sandbox.hpp"
#include "staging.hpp"

namespace fs = std::filesystem;

namespace {

// Accepts 01_flat_normals, 01, 1 or flat_normals, like ./shadelab does.
std::string resolve_chapter(const std::string& name, const std::vector<std::string>& known) {
  for (const std::string& chapter : known) {
    const std::string number = chapter.substr(0, 2);
    if (name == chapter || name == number || name == chapter.substr(3) ||
        (number[0] == '0' && name == number.substr(1))) {
      return chapter;
    }
  }
  throw shadelab::UsageError("no chapter with an exercise is called '" + name + "'");
}

void write_reports(const grader::Report& report, const fs::path& out, bool show_hidden,
                   const std::string& visibility) {
  // Written after every student process has ended, each in one step (write, then rename).
  for (const grader::Format format : grader::kAllFormats) {
    grader::write_atomically(out / grader::report_file_name(format),
                             grader::render_report(report, format, show_hidden, visibility));
  }
}

// A course export (grader/course_export.py writes course.json at its root) has no solutions:
// its references are the goldens, and `./shadelab grade` alone grades the released chapters.
void read_course(const grader::Paths& paths, grader::Request& request,
                 std::vector<std::string>& released) {
  const fs::path file = paths.source_dir / "course.json";
  if (!fs::exists(file)) return;
  nlohmann::json course;
  try {
    std::ifstream in(file);
    course = shadelab::parse_json(in);
    released = course.at("released").get<std::vector<std::string>>();
    request.students_chapters = course.at("stripped").get<std::vector<std::string>>();
  } catch (const std::exception& error) {
    throw shadelab::Error(file.string() + " is not a course description (" + error.what() +
                          "): export the course again with ./shadelab course export");
  }
  if (request.references.empty()) request.goldens = true;
  // The known mistakes quote solution code: an export has none to compare with.
  request.hints = false;
}

}  // namespace

int main(int argc, char** argv) {
  const grader::Paths paths{SHADELAB_SOURCE_DIR, SHADELAB_BINARY_DIR};
  shadelab::Arguments app("Grade shadelab exercises against the chapters' solutions",
                          "shadelab grade");
  std::vector<std::string> chapter_names;
  grader::Request request;
  std::string format = "text";
  fs::path batch;
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  request.out = paths.binary_dir / "grade";
  app.option("chapters", chapter_names, "Chapters to grade (default: all with an exercise)");
  app.option("--submission", request.submission,
             "Folder laid out as NN_name/FILE (default: the exercise/ folders here)");
  app.option("--views", request.hidden_views, "Extra (hidden) views, as NN_name/*.json");
  app.flag("--show-hidden", request.show_hidden, "Report hidden views' images and metrics");
  app.option("--format", format,
             "Report on stdout: text, json, gradescope, prairielearn, junit, html")
      .show_default();
  app.option("--out", request.out, "Folder for reports and images").show_default();
  app.option("--batch", batch, "Folder of submissions, one folder per student");
  app.option("-j,--jobs", jobs, "Submissions graded at once (batch)").show_default();
  app.option("--timeout", request.seconds_per_render, "Seconds allowed per render").show_default();
  app.option("--compile-timeout", request.seconds_per_compile,
             "Seconds allowed per chapter's C++ build")
      .show_default();
  bool no_sandbox = false;
  app.flag("--no-sandbox", no_sandbox,
           "Run the submission's code without a sandbox (only to grade your own work where "
           "bubblewrap cannot run)");
  bool no_hints = false;
  app.flag("--no-hints", no_hints,
           "Do not compare failing views with the chapters' known mistakes (faster the "
           "first time: the mistakes' images are cached in the build folder)");
  std::string visibility = "after_published";
  app.option("--hidden-visibility", visibility,
             "Gradescope visibility of hidden views: after_published, hidden, after_due_date")
      .one_of({"after_published", "hidden", "after_due_date", "visible"})
      .show_default();
  app.option("--backend", request.backend,
             "The chapters' GL context: osmesa (default) or egl (a GPU, where there is one)");
  bool list_visible = false;
  app.flag("--list-visible", list_visible,
           "Print every path a student process can see in each kind of sandbox, then stop")
      .hide();
  app.option("--references", request.references,
             "Reference images already rendered (used by --batch for its students)")
      .hide();
  fs::path reference_cache;
  app.option("--reference-cache", reference_cache,
             "Folder that keeps the solutions' images between runs (default: "
             "$SHADELAB_REFERENCE_CACHE, else $XDG_CACHE_HOME or ~/.cache, /shadelab/references)");
  bool no_reference_cache = false;
  app.flag("--no-reference-cache", no_reference_cache,
           "Render the solutions' images again in this run, keeping none");
  bool bake_references = false;
  app.flag("--bake-references", bake_references,
           "Only fill the reference cache for the chapters and views named, then stop (a "
           "Gradescope image's setup)");
  app.footer("Exit codes: 0 everything passes, 1 something fails, 2 usage or internal error.");
  if (const auto done = app.parse(argc, argv)) return *done;
  try {
    // Before any thread starts: a signal removes the temporary folders and exits 128 + N.
    grader::end_cleanly_on_signals();
    const grader::Format chosen = grader::parse_format(format);
    // Child processes and the exercise build run elsewhere: every path must be absolute.
    request.out = fs::absolute(request.out);
    request.sandbox = !no_sandbox;
    request.hints = !no_hints;
    if (!request.submission.empty()) request.submission = fs::absolute(request.submission);
    if (!request.hidden_views.empty()) request.hidden_views = fs::absolute(request.hidden_views);
    if (!request.references.empty()) request.references = fs::absolute(request.references);
    if (!batch.empty()) batch = fs::absolute(batch);
    if (!no_reference_cache && !reference_cache.empty()) {
      request.reference_cache = fs::absolute(reference_cache);
    } else if (!no_reference_cache) {
      // A cache not asked for on the command line that cannot be used (a read-only home, a
      // folder of another user's) costs time, never the grade.
      try {
        request.reference_cache = grader::default_reference_cache();
        if (!request.reference_cache.empty()) grader::ReferenceCache{request.reference_cache};
      } catch (const std::exception& error) {
        std::cerr << "shadelab grade: warning: " << error.what() << "; grading without it\n";
        request.reference_cache.clear();
      }
    }
    const std::vector<std::string> known = grader::chapters_with_exercises(paths);
    std::vector<std::string> released;
    read_course(paths, request, released);
    if (chapter_names.empty()) chapter_names = released;
    for (const std::string& name : chapter_names) {
      const std::string chapter = resolve_chapter(name, known);
      // Named twice is graded (and counted) once.
      if (std::find(request.chapters.begin(), request.chapters.end(), chapter) ==
          request.chapters.end()) {
        request.chapters.push_back(chapter);
      }
    }
    if (!request.hidden_views.empty()) {
      grader::check_hidden_views(request.hidden_views, known);
    }
    if (request.sandbox && !grader::sandbox_problem().empty()) {
      throw shadelab::Error(grader::sandbox_problem());
    }
    if (list_visible) {
      std::cout << grader::list_visible(paths, request);
      return shadelab::kExitSuccess;
    }
    if (bake_references) {
      if (request.reference_cache.empty() || request.goldens) {
        throw shadelab::UsageError(
            "--bake-references fills the reference cache, and there is none here (" +
            std::string(request.goldens ? "a course export grades against its goldens"
                                        : "--no-reference-cache, or no $HOME") +
            "): name one with --reference-cache DIR");
      }
      const grader::TemporaryFolder temporary("shadelab-bake", fs::perms::owner_all);
      // No chapter named: every chapter with an exercise, as a grading run takes them.
      const grader::ReferenceCounts made = grader::prepare_references(
          paths,
          grader::views_to_grade(paths, request.chapters.empty() ? known : request.chapters,
                                 request.hidden_views),
          temporary.path() / "references", request.reference_cache, request.seconds_per_render,
          request.backend);
      std::cout << "references: " << made.rendered << " rendered, " << made.from_cache
                << " already in the cache " << request.reference_cache.string() << "\n";
      return shadelab::kExitSuccess;
    }
    if (!batch.empty()) {
      if (request.goldens) {
        throw shadelab::UsageError(
            "--batch in a course export: grade a class in the instructor's repository, which "
            "has the solutions to render every view (hidden ones too)");
      }
      if (!request.submission.empty()) {
        throw shadelab::UsageError("--batch and --submission both name what to grade: give one");
      }
      grader::BatchRequest classroom;
      classroom.batch = batch;
      classroom.out = request.out;
      classroom.chapters = request.chapters;
      classroom.hidden_views = request.hidden_views;
      classroom.seconds_per_render = request.seconds_per_render;
      classroom.jobs = jobs;
      classroom.backend = request.backend;
      classroom.reference_cache = request.reference_cache;
      classroom.passthrough = request.chapters;
      classroom.passthrough.insert(
          classroom.passthrough.end(),
          {"--format", "json", "--timeout", std::to_string(request.seconds_per_render),
           "--compile-timeout", std::to_string(request.seconds_per_compile),
           "--hidden-visibility", visibility});
      if (!request.hidden_views.empty()) {
        classroom.passthrough.insert(classroom.passthrough.end(),
                                     {"--views", request.hidden_views.string()});
      }
      if (request.show_hidden) classroom.passthrough.push_back("--show-hidden");
      if (no_sandbox) classroom.passthrough.push_back("--no-sandbox");
      if (no_hints) classroom.passthrough.push_back("--no-hints");
      if (!request.backend.empty()) {
        classroom.passthrough.insert(classroom.passthrough.end(), {"--backend", request.backend});
      }
      return grader::grade_batch(paths, fs::canonical("/proc/self/exe"), classroom);
    }
    if (!request.submission.empty() && !fs::is_directory(request.submission)) {
      throw shadelab::UsageError("--submission " + request.submission.string() +
                                 " is not a folder");
    }
    fs::create_directories(request.out);
    // Until this run's reports are written, the folder says that grading is under way, and
    // says so for good if it fails.
    grader::write_no_grade(request.out, "grading started and has not finished");
    const grader::Report report = grader::grade(paths, request);
    write_reports(report, request.out, request.show_hidden, visibility);
    std::cout << grader::render_report(report, chosen, request.show_hidden, visibility);
    return report.all_passed() ? shadelab::kExitSuccess : shadelab::kExitFailure;
  } catch (const shadelab::UsageError& error) {
    std::cerr << "shadelab grade: " << error.what() << "\n";
    return shadelab::kExitUsage;
  } catch (const std::exception& error) {
    // A child ended by the signal that ends the grader is no error of the run's: say nothing.
    grader::stop_here_if_stopping();
    std::cerr << "shadelab grade: internal error: " << error.what() << "\n";
    if (batch.empty() && fs::is_directory(request.out)) {
      grader::write_no_grade(request.out, std::string("grading failed: ") + error.what());
    }
    return shadelab::kExitUsage;
  }
}
