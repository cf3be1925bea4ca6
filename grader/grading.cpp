#include "grading.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

#include "cleanup.hpp"
#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/core/pattern.hpp"
#include "common/core/subprocess.hpp"
#include "common/gpu/shader_source.hpp"
#include "common/scene/primitives.hpp"
#include "common/scene/view.hpp"
#include "digest.hpp"
#include "feedback.hpp"
#include "formulas.hpp"
#include "mistakes.hpp"
#include "reference_cache.hpp"
#include "sandbox.hpp"
#include "staging.hpp"

namespace grader {
namespace {

namespace fs = std::filesystem;
using shadelab::Image;
using shadelab::ProcessLimits;
using shadelab::ProcessResult;

constexpr const char* kSize = "256x256";
constexpr std::pair<int, int> kSizeAsked = {256, 256};
// A student's render may take this many times the solution's time for the same view (or
// --timeout, whichever is longer): students' C++ is compiled -O0, and a slow machine slows both.
constexpr double kSlowerThanSolution = 10.0;
// The second try of a solution's render that ran out of time gets this long (or four times
// --timeout): far beyond any view's time on a machine that is merely busy.
constexpr double kLongestReferenceSeconds = 120.0;
// A chapter's formula cases, all in one process (a shader compiled per case): this long at least.
constexpr double kFormulaSeconds = 60.0;
// Where a render finds its inputs inside the sandbox: names that say nothing of where the
// view came from (a hidden view's folder and file name stay outside).
const fs::path kInside = "/sandbox";
const fs::path kInsideProgram = kInside / "program";
const fs::path kInsideSubmission = kInside / "submission";
// Where a chapter's renders leave each view's image, output and status, and how much they may.
const fs::path kInsideResults = "/tmp/results";
constexpr long long kResultsBytes = 160LL << 20;
// What a C++ build may send back: its program and its probes.
constexpr std::size_t kBuiltProgramsBytes = 48U << 20;
// Where a C++ build works: in the sandbox's private, size-limited /tmp.
const fs::path kInsideBuild = "/tmp/build";

// Students' shaders are compiled with a clamp() that lets NaN and Inf through (finite values are
// clamped as ever, so a correct shader renders exactly the same). A guard left out upstream (a
// range of 0, a zero normal) makes a NaN that clamp() would hide on llvmpipe and show on another
// GPU; this way it reaches the float image, and the view fails. The chapters' tests check the
// solutions with the same define (tests/CMakeLists.txt, nan-through-clamp).
constexpr const char* kNanThroughClamp =
    "clamp(x, low, high) (any(isnan(vec3(x))) || any(isinf(vec3(x))) ? (x) : "
    "min(max((x), (low)), (high)))";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool has_cpp(const std::vector<std::string>& files) {
  return std::any_of(files.begin(), files.end(),
                     [](const std::string& f) { return fs::path(f).extension() == ".cpp"; });
}

ProcessLimits render_limits(double seconds) {
  ProcessLimits limits;
  limits.seconds = seconds;
  limits.memory_bytes = 3LL << 30;
  // The largest honest output is a float image: 256 x 256 x 12 bytes, under a megabyte.
  limits.file_bytes = 64LL << 20;
  return limits;
}

std::vector<std::string> render_arguments(const fs::path& exe, const fs::path& view,
                                          const fs::path& output, const std::string& backend) {
  std::vector<std::string> argv = {exe.string(),    "--view", view.string(), "--render",
                                   output.string(), "--size", kSize};
  if (!backend.empty()) argv.insert(argv.end(), {"--backend", backend});
  return argv;
}

std::string read_description(const fs::path& view) {
  try {
    std::ifstream in(view);
    const nlohmann::json json = shadelab::parse_json(in);
    if (json.contains("description") && json["description"].is_string()) {
      return json["description"].get<std::string>();
    }
  } catch (const std::exception&) {
  }
  return {};
}

// Names the student's files in a process's output as the student does.
std::string rename_paths(std::string text, const std::vector<std::pair<fs::path, fs::path>>& map) {
  for (const auto& [from, to] : map) {
    const std::string a = from.string();
    const std::string b = to.string();
    for (std::size_t at = 0; (at = text.find(a, at)) != std::string::npos; at += b.size()) {
      text.replace(at, a.size(), b);
    }
  }
  return text;
}

// A process's output as a report shows it: its first 6000 characters.
std::string shorten(const std::string& text) {
  const std::size_t limit = 6000;
  return text.size() > limit ? text.substr(0, limit) + "\n[...]" : text;
}

// The first error in a build's output that a student can act on: the compiler's
// "file:line:col: error: ...", the linker's (GNU ld's "undefined reference to ..." and "multiple
// definition of ...", lld's "undefined symbol: ..." and "duplicate symbol: ...": a function
// renamed, left out or defined twice), or the assembler's "Error: ...".
// Empty when there is none.
std::string first_error(const std::string& output) {
  static const shadelab::Pattern compiler(R"(^(.*?:\d+:\d+: (fatal )?error: .*)$)");
  static const shadelab::Pattern linker(R"(((undefined reference to|multiple definition of|)"
                                        R"(undefined symbol:|duplicate symbol:) .*)$)");
  static const shadelab::Pattern assembler(R"(^.*?:\d+: Error: (.*)$)");
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (const auto match = compiler.match(line)) return (*match)[1];
    if (const auto match = linker.search(line)) return (*match)[1];
    if (const auto match = assembler.match(line)) return "the assembler: " + (*match)[1];
  }
  return {};
}

fs::path make_folder(const fs::path& path) {
  fs::create_directories(path);
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  return path;
}

// The image file that a map of `view` names (its JSON value `value`, at `where`), checked as a
// file that the grader may copy into a student's sandbox. A view's textures travel with it as
// its meshes do, so a view may name only a file of its own folder or below: no absolute path,
// no "..", no link on the way (each could reach the chapter's files or the instructor's), and
// never a golden (X.png beside X.json, the very answer a student's render is compared with).
fs::path view_texture(const fs::path& view, const std::string& where, const std::string& name) {
  const auto refuse = [&](const std::string& why) -> fs::path {
    throw shadelab::UsageError(view.string() + ": " + where + " names '" + name +
                               "' as a texture, " +
                               why + "; a view's textures must be image files in the " +
                               "view's folder or below it, named relative to it");
  };
  const fs::path relative(name);
  if (relative.is_absolute()) return refuse("an absolute path");
  for (const fs::path& part : relative) {
    if (part == "..") return refuse("which leaves the view's folder");
  }
  fs::path file = view.parent_path();
  for (const fs::path& part : relative) {
    file /= part;
    if (fs::is_symlink(file)) return refuse("through a link (" + file.string() + ")");
  }
  std::error_code status;
  if (!fs::is_regular_file(file, status)) return refuse("which is not a file there");
  if (fs::exists(fs::path(file).replace_extension(".json"))) {
    return refuse("which is the golden image of a view");
  }
  return fs::weakly_canonical(file);
}

// A copy of `view` whose OBJ meshes are named by `mesh_name(i, file)` (the path a render will
// find mesh i, the real `file`, at) and whose maps' image files by `texture_name(i, file)`, and
// the real files, in order. The view's own folder, and so a hidden view's, never reaches the
// render. A map's file is what the view parser takes for one: a string with an image file's
// extension, or an object with a "file" (common/scene/view.hpp). Each mesh's .mtl files and
// their textures are checked and named beside it (stage_model_materials, staging.hpp).
struct RelocatedView {
  std::string text;
  std::vector<fs::path> meshes;
  std::vector<fs::path> textures;
  std::vector<StagedModel> models;  // one per mesh
};
using FileName = std::function<fs::path(std::size_t, const fs::path&)>;
RelocatedView relocate_view(const fs::path& view, const FileName& mesh_name,
                            const FileName& texture_name) {
  std::ifstream in(view);
  nlohmann::ordered_json json;
  try {
    json = shadelab::parse_ordered_json(in);
  } catch (const std::exception& error) {
    throw shadelab::Error(view.string() + ": not a JSON view file: " + error.what());
  }
  RelocatedView relocated;
  if (json.contains("objects") && json["objects"].is_array()) {
    std::size_t index = 0;
    for (auto& object : json["objects"]) {
      const std::string where = "objects[" + std::to_string(index++) + "]";
      if (!object.is_object()) continue;
      for (auto& [key, value] : object.items()) {
        if (key == "mesh") continue;
        nlohmann::ordered_json* file = &value;
        if (value.is_object() && value.contains("file")) file = &value["file"];
        if (!file->is_string() || !shadelab::is_image_file_name(file->get<std::string>())) {
          continue;
        }
        relocated.textures.push_back(
            view_texture(view, where + "." + key, file->get<std::string>()));
        *file = texture_name(relocated.textures.size() - 1, relocated.textures.back()).string();
      }
      if (!object.contains("mesh") || !object["mesh"].is_string()) continue;
      const std::string mesh = object["mesh"].get<std::string>();
      if (shadelab::is_primitive(mesh)) continue;
      const fs::path file =
          fs::path(mesh).is_absolute() ? fs::path(mesh) : view.parent_path() / mesh;
      relocated.meshes.push_back(fs::weakly_canonical(file));
      const fs::path staged = mesh_name(relocated.meshes.size() - 1, relocated.meshes.back());
      object["mesh"] = staged.string();
      // Its .mtl and textures travel beside it, named after it (3_0.obj: 3_0_m0.mtl, ...).
      relocated.models.push_back(stage_model_materials(
          relocated.meshes.back(), staged.stem().string(), view.string() + ": " + where + ".mesh"));
    }
  }
  relocated.text = shadelab::json_text(json) + "\n";
  return relocated;
}

// `text` as one word for /bin/sh, in single quotes.
std::string shell_word(const std::string& text) {
  std::string word = "'";
  for (const char ch : text) word += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return word + "'";
}

// The regular files directly in `folder`, in order, and the links among them that lead to a
// regular file inside `folder` (a course export links a chapter's exercise files to the
// student's copies in its exercise/ folder); no other link, no sub-folder.
std::vector<fs::path> files_in(const fs::path& folder) {
  std::vector<fs::path> files;
  const fs::path root = fs::weakly_canonical(folder);
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;  // through a link: where it leads
    if (entry.is_symlink()) {
      const fs::path target = fs::weakly_canonical(entry.path());
      const auto [end, ignored] =
          std::mismatch(root.begin(), root.end(), target.begin(), target.end());
      if (end != root.end()) continue;
    }
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The regular files of a ustar archive that a sandbox sent back, by name ("./x" read as "x"):
// a sandbox's only way to hand back more than one file. It is read as untrusted: only
// regular files and folders, names that stay inside (no "..", no absolute path) and sizes
// that fit what was sent; anything else is an Error.
std::map<std::string, std::string> read_archive(const std::string& archive) {
  constexpr std::size_t kBlock = 512;
  const auto field = [&](std::size_t at, std::size_t offset, std::size_t size) {
    const std::string text = archive.substr(at + offset, size);
    return text.substr(0, text.find('\0'));
  };
  std::map<std::string, std::string> files;
  for (std::size_t at = 0; at + kBlock <= archive.size();) {
    const std::string name = field(at, 345, 155).empty()
                                 ? field(at, 0, 100)
                                 : field(at, 345, 155) + "/" + field(at, 0, 100);
    if (name.empty()) break;  // the end: a block of zeros
    const std::string size_text = field(at, 124, 12);
    const char type = archive[at + 156];
    std::size_t size = 0;
    if (size_text.find_first_not_of("01234567 ") != std::string::npos ||
        (size = std::stoull("0" + size_text.substr(0, size_text.find(' ')), nullptr, 8)) >
            archive.size() - at - kBlock) {
      throw shadelab::Error("a sandbox sent back a malformed archive (at " + name + ")");
    }
    const fs::path path = fs::path(name).lexically_normal();
    if (path.is_absolute() || path.begin()->string() == "..") {
      throw shadelab::Error("a sandbox sent back a file outside its archive: " + name);
    }
    if (type == '0' || type == '\0') {
      files[path.string()] = archive.substr(at + kBlock, size);
    } else if (type != '5') {
      throw shadelab::Error("a sandbox sent back " + name + ", which is not a regular file");
    }
    at += kBlock + (size + kBlock - 1) / kBlock * kBlock;
  }
  return files;
}

// Writes the programs a sandboxed build sent back (bin/PREFIX..., probes/PREFIX...: nothing
// else) into `into`, each made executable.
void unpack_programs(const std::string& archive, const fs::path& into, const std::string& prefix) {
  for (const auto& [name, bytes] : read_archive(archive)) {
    const fs::path path = name;
    const std::string folder = path.begin()->string();
    if ((folder != "bin" && folder != "probes") || std::distance(path.begin(), path.end()) != 2 ||
        path.filename().string().rfind(prefix, 0) != 0) {
      throw shadelab::Error("the build sent back an unexpected file " + name);
    }
    fs::create_directories(into / folder);
    const fs::path file = into / path;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw shadelab::Error("cannot write " + file.string());
    out.close();
    fs::permissions(file, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
  }
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw shadelab::Error("cannot write " + path.string());
}

class Grader {
 public:
  Grader(const Paths& paths, const Request& request)
      : paths_(paths), request_(request), chapters_dir_(paths.source_dir / "chapters") {}

  // Every path a student process can see, by kind of sandbox, as "KIND CHAPTER PATH" lines:
  // `find` run inside the very sandboxes grading uses (each chapter's build, its renders, its
  // checks), the system's own folders (/usr, /proc, /dev, /sys) left out. The test
  // grader-security/visible_paths compares it with an allow-list of its own.
  std::string visible() {
    std::string listing;
    const std::vector<std::string> find = {
        "/usr/bin/find", "/",    "(",  "-path", "/proc", "-o", "-path",  "/dev", "-o",
        "-path",         "/usr", "-o", "-path", "/sys",  ")",  "-prune", "-o",   "-print"};
    const auto list = [&](const std::string& kind, const std::string& chapter,
                          const Sandbox& sandbox) {
      ProcessLimits limits = render_limits(request_.seconds_per_render);
      const ProcessResult run = sandbox.run(find, limits);
      if (!run.succeeded()) {
        throw shadelab::Error("find in the " + kind + " sandbox of " + chapter + " " +
                              run.describe(limits.seconds) + ": " + run.output);
      }
      std::istringstream lines(run.output);
      for (std::string line; std::getline(lines, line);) {
        listing += kind + " " + chapter + " " + line + "\n";
      }
    };
    std::vector<std::string> chapters = request_.chapters;
    if (chapters.empty()) chapters = chapters_with_exercises(paths_);
    for (const std::string& chapter : chapters) {
      if (const std::string problem = stage(chapter); !problem.empty()) {
        throw shadelab::UsageError(chapter + ": " + problem);
      }
      if (has_cpp(exercise_files(paths_, chapter))) {
        list("build", chapter, build_sandbox(chapter, work_.path() / "submission"));
        if (const std::string problem = build(chapter); !problem.empty()) {
          throw shadelab::UsageError(chapter + ": " + problem);
        }
      }
      std::vector<Case> views;
      for (const View& view : views_to_grade(paths_, {chapter}, {})) {
        views.push_back({view, {}, {}, 0.0});
      }
      std::vector<const Case*> all;
      for (const Case& c : views) all.push_back(&c);
      list("render", chapter, render_sandbox(chapter, all));
      for (const Check& check : checks_of(chapter)) list("check", chapter, check_sandbox(check));
      if (const FormulaSet set = formula_cases(paths_, chapter); graded_here(set)) {
        if (set.probe.empty()) {
          list("formula", chapter, formula_sandbox(chapter, formula_input(set)));
        } else {
          list("probe", chapter, probe_sandbox(set, formula_input(set)));
        }
      }
    }
    return listing;
  }

  Report run() {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> chapters = request_.chapters;
    if (chapters.empty()) chapters = chapters_with_exercises(paths_);
    // Named twice is graded once.
    std::vector<std::string> unique;
    for (const std::string& chapter : chapters) {
      if (std::find(unique.begin(), unique.end(), chapter) == unique.end()) {
        unique.push_back(chapter);
      }
    }
    chapters = unique;
    if (request_.sandbox) {
      if (const std::string problem = sandbox_problem(); !problem.empty()) {
        throw shadelab::Error(problem);
      }
    }
    const std::vector<View> views = views_to_grade(paths_, chapters, request_.hidden_views);
    // 1. References first, before any student code has run (or a batch's, rendered once), read
    //    into this process's memory; the files stay where no student program can see them.
    fs::path references = request_.references;
    const bool render_here = references.empty() && !request_.goldens;
    ReferenceCounts reference_counts;
    reference_counts.given = static_cast<int>(views.size());
    if (render_here) {
      references = work_.path() / "reference";
      reference_counts = prepare_references(paths_, views, references, request_.reference_cache,
                                            request_.seconds_per_render, request_.backend);
    }
    std::vector<Case> cases;
    for (const View& view : views) {
      const std::string stem = view.file.stem().string();
      const fs::path file = request_.goldens && references.empty()
                                ? view.file.parent_path() / stem
                                : references / view.chapter / stem;
      cases.push_back(
          {view, read_reference(file), read_description(view.file), read_reference_seconds(file)});
    }
    if (render_here) fs::remove_all(references);
    // 2. A private copy of each chapter's files (the student's folder is never built or written
    //    in), checked, then its C++ compiled on its own, so one broken chapter costs one chapter.
    //    Whatever goes wrong while one chapter, one view or one check is graded fails that one,
    //    with the grader's message, and never the run.
    std::map<std::string, std::string> problems;
    for (const std::string& chapter : chapters) {
      problems[chapter] = guarded([&] {
        std::string problem = stage(chapter);
        if (problem.empty() && has_cpp(exercise_files(paths_, chapter))) problem = build(chapter);
        return problem;
      });
    }
    // 3. The submission's renders: each chapter's in a sandbox of its own, a process per view.
    Report report;
    for (const std::string& chapter : chapters) {
      ChapterResult result{chapter, {}, {}};
      // The views a student sees, then the hidden ones, each group in a sandbox of its own: a
      // program rendering one view can read every view file of its sandbox and write to the
      // others' results, so nothing of a hidden view may share one with a view whose output a
      // student reads. And no hidden view's outcome changes a unit a student sees.
      std::vector<const Case*> mine;
      std::vector<const Case*> shown;
      std::vector<const Case*> hidden;
      for (const Case& c : cases) {
        if (c.view.chapter != chapter) continue;
        mine.push_back(&c);
        (c.view.hidden ? hidden : shown).push_back(&c);
      }
      std::map<const Case*, Render> renders;
      std::string hung;  // a view a student sees that timed out: a program that hung once will
                         // hang again, so nothing more of the chapter is run
      const auto render_group = [&](const std::vector<const Case*>& group) {
        std::vector<Render> done = render_chapter(chapter, group);
        for (std::size_t i = 0; i < group.size(); ++i) renders[group[i]] = std::move(done[i]);
        return std::string();
      };
      if (problems[chapter].empty() && !shown.empty()) {
        problems[chapter] = guarded([&] { return render_group(shown); });
        for (const Case* c : shown) {
          if (hung.empty() && renders.count(c) != 0 && renders[c].run.timed_out) {
            hung = c->view.file.stem().string();
          }
        }
      }
      std::string hidden_problem = problems[chapter];
      if (!hung.empty()) hidden_problem = "not run: the view " + hung + " timed out";
      if (hidden_problem.empty() && !hidden.empty()) {
        hidden_problem = guarded([&] { return render_group(hidden); });
      }
      for (const Case* c : mine) {
        const std::string& problem = c->view.hidden ? hidden_problem : problems[chapter];
        if (!problem.empty()) {
          result.cases.push_back(failed(*c, problem, details_[chapter]));
          continue;
        }
        const std::string failure = guarded([&] {
          result.cases.push_back(evaluate(*c, renders[c]));
          return std::string();
        });
        if (!failure.empty()) result.cases.push_back(failed(*c, failure, {}));
      }
      if (problems[chapter].empty() && !hung.empty()) {
        problems[chapter] = "not run: the view " + hung + " timed out";
      }
      for (const Check& check : checks_of(chapter)) {
        if (!problems[chapter].empty()) {
          result.cases.push_back(failed_check(check, problems[chapter], details_[chapter]));
          continue;
        }
        const std::string problem = guarded([&] {
          result.cases.push_back(run_check(check));
          return std::string();
        });
        if (!problem.empty()) result.cases.push_back(failed_check(check, problem, {}));
      }
      const std::string formula_problem = guarded([&] {
        for (CaseResult& formula : grade_formulas(chapter, problems[chapter])) {
          result.cases.push_back(std::move(formula));
        }
        return std::string();
      });
      if (!formula_problem.empty()) {
        CaseResult broken;
        broken.chapter = chapter;
        broken.view = "formulas";
        broken.description = "The chapter's formula cases";
        broken.message = formula_problem;
        result.cases.push_back(std::move(broken));
      }
      report.chapters.push_back(std::move(result));
      // The chapter's programs built from the student's files are done with.
      std::error_code ignored;
      fs::remove_all(work_.path() / "build" / chapter, ignored);
    }
    if (!request_.students_chapters.empty()) add_dependency_notes(report);
    report.seconds = seconds_since(start);
    report.references = reference_counts;
    return report;
  }

 private:
  struct Case {
    View view;
    Image reference;
    std::string description;
    double reference_seconds = 0.0;  // how long the solution took to render it; 0: not known
  };

  // Runs one unit of grading (a chapter's staging and build, a view, a check); returns what it
  // returns, or, when it throws, the grader's own message for that unit: the student's files
  // can make anything happen (an archive that cannot be unpacked, a name the file system
  // refuses), and one unit's failure must never cost the class its run.
  static std::string guarded(const std::function<std::string()>& unit) {
    try {
      return unit();
    } catch (const std::exception& error) {
      return std::string("not graded: the grader could not grade this (") + error.what() +
             "); tell your instructor if it persists";
    }
  }

  // In a course export, a failing chapter may fail because an earlier exercise it builds on,
  // the student's own work there, is wrong: say so, naming that chapter and how it fares.
  void add_dependency_notes(Report& report) const {
    const std::vector<std::string>& own = request_.students_chapters;
    for (ChapterResult& result : report.chapters) {
      if (result.passed() == static_cast<int>(result.cases.size())) continue;
      std::vector<std::string> failing;
      std::vector<std::string> ungraded;
      for (const std::string& earlier : chapters_built_on(paths_, result.chapter)) {
        if (std::find(own.begin(), own.end(), earlier) == own.end()) continue;
        const auto graded =
            std::find_if(report.chapters.begin(), report.chapters.end(),
                         [&](const ChapterResult& other) { return other.chapter == earlier; });
        if (graded == report.chapters.end()) {
          ungraded.push_back(earlier);
        } else if (graded->passed() < static_cast<int>(graded->cases.size())) {
          failing.push_back(earlier + " (" + std::to_string(graded->passed()) + " of " +
                            std::to_string(graded->cases.size()) + " pass)");
        }
      }
      auto joined = [](const std::vector<std::string>& names) {
        std::string text;
        for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
        return text;
      };
      if (!failing.empty()) {
        result.note = "this chapter builds on your exercise of " + joined(failing) +
                      ", which fails its own views: fix that first; until then this chapter's "
                      "images are wrong even where your code for it is right";
      } else if (!ungraded.empty()) {
        result.note = "this chapter builds on your exercise of " + joined(ungraded) +
                      ", not graded in this run: grade it too (./shadelab grade " +
                      joined(ungraded) + "); a mistake there shows here";
      }
    }
  }

  // A chapter's own checks of a student's files besides the views (NN_name/grader_checks.json):
  // a program of the main build, run in the sandbox, passing when it exits 0.
  struct Check {
    std::string chapter, name, description;
    fs::path program;
    std::vector<std::string> arguments;  // {submission}, {common_shaders}, {number} replaced
    // The solution's build of `program`, when `program` is built from the student's files: its
    // output decides, not the student's program's exit code (see same_values()).
    fs::path compare_with;
  };

  [[nodiscard]] std::vector<Check> checks_of(const std::string& chapter) const {
    const fs::path file = chapters_dir_ / chapter / "grader_checks.json";
    std::vector<Check> checks;
    if (!fs::exists(file)) return checks;
    try {
      std::ifstream in(file);
      const nlohmann::json json = shadelab::parse_json(in);
      for (const auto& item : json.at("checks")) {
        // A program of the main build, or ({exercise_build}/...) of this submission's own
        // C++ build: a probe built from the student's files.
        const std::string program = item.at("program").get<std::string>();
        const std::string own = "{exercise_build}/";
        Check check{chapter,
                    item.at("name"),
                    item.at("description"),
                    program.rfind(own, 0) == 0
                        ? work_.path() / "build" / chapter / program.substr(own.size())
                        : paths_.binary_dir / program,
                    {},
                    {}};
        for (const auto& argument : item.at("arguments")) {
          std::string text = argument.get<std::string>();
          for (const auto& [key, value] :
               {std::pair<std::string, std::string>{"{submission}", kInsideSubmission.string()},
                {"{common_shaders}", (paths_.source_dir / "common/shaders").string()},
                {"{number}", std::to_string(number_)}}) {
            if (const auto at = text.find(key); at != std::string::npos) {
              text.replace(at, key.size(), value);
            }
          }
          check.arguments.push_back(text);
        }
        if (item.contains("compare_with")) {
          check.compare_with = paths_.binary_dir / item["compare_with"].get<std::string>();
        }
        checks.push_back(std::move(check));
      }
    } catch (const std::exception& error) {
      throw shadelab::Error(file.string() + ": " + error.what());
    }
    return checks;
  }

  static CaseResult check_result(const Check& check) {
    CaseResult result;
    result.chapter = check.chapter;
    result.view = check.name;
    result.description = check.description;
    return result;
  }

  static CaseResult failed_check(const Check& check, const std::string& message,
                                 const std::string& details) {
    CaseResult result = check_result(check);
    result.message = message;
    result.details = details;
    return result;
  }

  // A check reads the student's files and the framework's shaders (its arguments name them),
  // nothing of the chapters: less than a render needs, so it is shown less.
  [[nodiscard]] Sandbox check_sandbox(const Check& check) const {
    Sandbox sandbox;
    sandbox.read_only(paths_.source_dir / "common/shaders")
        .read_only(staged(check.chapter), kInsideSubmission)
        .read_only(check.program, kInsideProgram)
        .gpu();
    return sandbox;
  }

  CaseResult run_check(const Check& check) {
    const auto start = std::chrono::steady_clock::now();
    const Sandbox sandbox = check_sandbox(check);
    std::vector<std::string> argv = {kInsideProgram.string()};
    argv.insert(argv.end(), check.arguments.begin(), check.arguments.end());
    ProcessLimits limits = render_limits(request_.seconds_per_render);
    ProcessResult run;
    if (request_.sandbox) {
      run = sandbox.run(argv, limits);
    } else {
      argv.front() = check.program.string();
      for (std::string& argument : argv) {
        if (argument.rfind(kInsideSubmission.string(), 0) == 0) {
          argument.replace(0, kInsideSubmission.string().size(), staged(check.chapter).string());
        }
      }
      run = shadelab::run_process(argv, limits);
    }
    CaseResult result = check_result(check);
    result.passed = run.succeeded();
    result.details = shorten(rename_paths(run.output, paths_for(check.chapter)));
    std::string differs;
    // In a course copy (goldens) the "solution" is the student's own work: comparing with it
    // proves nothing, and the probe's own verdict (it checks every field against the values it
    // packed) is what a self-check can have.
    if (result.passed && !check.compare_with.empty() && !request_.goldens) {
      // The student's program said it passed; the solution's, run here with the same number,
      // says what it should have read back.
      std::vector<std::string> solution_argv = {check.compare_with.string()};
      solution_argv.insert(solution_argv.end(), check.arguments.begin(), check.arguments.end());
      const ProcessResult expected = shadelab::run_process(solution_argv, limits);
      if (!expected.succeeded()) {
        throw shadelab::Error("the solution's " + check.compare_with.filename().string() + " " +
                              expected.describe(limits.seconds) + ": " + expected.output);
      }
      differs = different_values(run.output, expected.output);
      result.passed = differs.empty();
    }
    result.seconds = seconds_since(start);
    if (result.passed) {
      result.message = "passed";
    } else if (!differs.empty()) {
      result.message = differs;
    } else if (run.timed_out || run.signal != 0) {
      result.message = "the check " + run.describe(request_.seconds_per_render);
    } else {
      // The program's own first complaint (it prints its table first, then the differences).
      std::istringstream lines(result.details);
      std::string first;
      for (std::string line; std::getline(lines, line);) {
        if (line.find(": ") != std::string::npos && line.find(" is ") != std::string::npos) {
          first = line;
          break;
        }
      }
      result.message = first.empty() ? "the check failed" : first;
    }
    return result;
  }

  // "" when every "read FIELD OFFSET VALUE" line of `actual` agrees with `expected`'s (same
  // lines, values within 1e-6 relative), else what differs first. No such line at all in
  // `expected` is an Error: the comparison would prove nothing.
  static std::string different_values(const std::string& actual, const std::string& expected) {
    const auto values = [](const std::string& output) {
      std::vector<std::pair<std::string, double>> found;
      std::istringstream lines(output);
      for (std::string line; std::getline(lines, line);) {
        if (line.rfind("read ", 0) != 0) continue;
        const std::size_t last = line.rfind(' ');
        found.emplace_back(line.substr(5, last - 5), std::strtod(line.c_str() + last + 1, nullptr));
      }
      return found;
    };
    const auto mine = values(actual);
    const auto theirs = values(expected);
    if (theirs.empty()) throw shadelab::Error("the solution's check printed no values to compare");
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      const auto& [slot, value] = theirs[i];
      if (i >= mine.size() || mine[i].first != slot) {
        return "the check did not read back " + slot + " (its output is not the check's own)";
      }
      if (!(std::fabs(mine[i].second - value) <= 1e-6 * std::max(1.0, std::fabs(value)))) {
        return "packed at " + slot + ": " + std::to_string(mine[i].second) + ", expected " +
               std::to_string(value);
      }
    }
    return mine.size() == theirs.size() ? "" : "the check read back more values than it should";
  }

  [[nodiscard]] fs::path solution(const std::string& chapter) const {
    return paths_.binary_dir / "bin" / chapter;
  }

  [[nodiscard]] fs::path submitted_from(const std::string& chapter) const {
    return request_.submission.empty() ? chapters_dir_ / chapter / "exercise"
                                       : request_.submission / chapter;
  }

  [[nodiscard]] fs::path staged(const std::string& chapter) const {
    return work_.path() / "submission" / chapter;
  }

  // Copies the chapter's files from the submission; returns "" or why the chapter fails.
  std::string stage(const std::string& chapter) {
    const fs::path to = make_folder(staged(chapter));
    const std::string problem =
        stage_exercise(chapter, exercise_files(paths_, chapter), submitted_from(chapter), to);
    if (!problem.empty()) return problem;
    keep_for_sandbox(to);
    executables_[chapter] = solution(chapter);
    return {};
  }

  // The allow-list of what a student process is shown of the tutorial (book/grading.md, "What a
  // sandbox sees"), file by file: only what the kind of process needs, so a golden, a view, a
  // chapter's declarations (chapter.json, grader_checks.json) or a C++ solution can never be
  // reached however a student's code looks for it, and a file added to a chapter later stays out
  // until someone decides that a kind of process needs it. The student's files stand in for this
  // chapter's exercise files, whichever path names them.
  //
  // A chapter's renders: the shader sources of this chapter and the earlier ones (a chapter
  // builds on those before it, never on a later one), the framework's shaders, and the
  // project's textures (chapter 11 on), which are data.
  void show_shaders(Sandbox& sandbox, const std::string& chapter) const {
    sandbox.read_only(paths_.source_dir / "common/shaders");
    for (const std::string& other : chapters_up_to(paths_, chapter)) {
      show_files(sandbox, chapter, other,
                 [](const fs::path& file) { return shadelab::is_shader_source(file); });
    }
    for (const fs::path& texture : files_in(paths_.source_dir / "assets/textures")) {
      if (texture.extension() == ".png") sandbox.read_only(texture);
    }
  }

  // A C++ build: the build scripts and the framework's sources, and of this chapter and the
  // earlier ones what a compile reads: headers, and the probes this chapter declares (PROBES in
  // its CMakeLists.txt), compiled with the student's files. What the student does not write
  // comes compiled from the main build (exported_build_files).
  void show_build_inputs(Sandbox& sandbox, const std::string& chapter) const {
    sandbox.read_only(paths_.source_dir / "cmake")
        .read_only(paths_.source_dir / "common")
        .read_only(paths_.source_dir / "grader/exercise_build");
    const std::vector<std::string> probes = declared_probes(chapter);
    for (const std::string& other : chapters_up_to(paths_, chapter)) {
      show_files(sandbox, chapter, other, [&](const fs::path& file) {
        const fs::path extension = file.extension();
        // A chapter's model for the reference renderer (reference_model.*) is no part of its
        // lesson: no exercise compiles against it.
        if (file.stem() == "reference_model") return false;
        return extension == ".hpp" || extension == ".h" ||
               (other == chapter &&
                std::find(probes.begin(), probes.end(), file.filename().string()) != probes.end());
      });
    }
  }

  // Shows the files of chapter `other`'s folder (not its sub-folders) that `wanted` accepts;
  // when `other` is the graded `chapter`, its exercise files are the student's, whatever their
  // extension.
  void show_files(Sandbox& sandbox, const std::string& chapter, const std::string& other,
                  const std::function<bool(const fs::path&)>& wanted) const {
    const std::vector<std::string> exercise =
        other == chapter ? exercise_files(paths_, chapter) : std::vector<std::string>();
    for (const fs::path& file : files_in(chapters_dir_ / other)) {
      const bool theirs =
          std::find(exercise.begin(), exercise.end(), file.filename().string()) != exercise.end();
      if (theirs) {
        sandbox.read_only(staged(chapter) / file.filename(), file);
      } else if (wanted(file)) {
        sandbox.read_only(file);
      }
    }
  }

  // The probes a chapter builds from the student's files: `PROBES file...` in its CMakeLists.txt.
  [[nodiscard]] std::vector<std::string> declared_probes(const std::string& chapter) const {
    static const shadelab::Pattern probes(R"(^\s*PROBES\s+([^)]*))");
    std::vector<std::string> found;
    std::ifstream in(chapters_dir_ / chapter / "CMakeLists.txt");
    for (std::string line; std::getline(in, line);) {
      if (const auto match = probes.search(line)) {
        std::istringstream names((*match)[1]);
        for (std::string name; names >> name;) found.push_back(name);
      }
    }
    return found;
  }

  // Compiles the chapter's C++ in a sandbox that sees the framework's sources and the libraries
  // it links, and none of the main build's programs or the graded chapters' solutions.
  std::string build(const std::string& chapter) {
    const fs::path build_dir = make_folder(work_.path() / "build" / chapter);
    const ProcessResult compiled =
        compile(chapter, work_.path() / "submission", build_dir, request_.sandbox);
    const fs::path exe = build_dir / "bin" / (chapter + "_exercise");
    if (compiled.succeeded() && fs::is_regular_file(exe)) {
      executables_[chapter] = exe;
      return {};
    }
    // The lines about the student's files: by their staged path, or by the tutorial's path,
    // which inside the sandbox is the student's file too (a file that includes itself that way
    // fails in there, not in the staged copy).
    std::vector<std::string> theirs = {staged(chapter).string()};
    for (const std::string& file : exercise_files(paths_, chapter)) {
      theirs.push_back((chapters_dir_ / chapter / file).string());
    }
    std::string mine;
    std::istringstream lines(compiled.output);
    for (std::string line; std::getline(lines, line);) {
      const auto names = [&](const std::string& path) { return line.find(path) != line.npos; };
      if (std::any_of(theirs.begin(), theirs.end(), names)) mine += line + "\n";
    }
    std::string shown = rename_paths(mine.empty() ? compiled.output : mine, paths_for(chapter));
    std::string error = first_error(shown);
    if (error.empty()) {
      // Not in the lines about the student's files: the linker reports a missing function
      // against the objects that call it, the assembler against a temporary file.
      shown = rename_paths(compiled.output, paths_for(chapter));
      error = first_error(shown);
    }
    details_[chapter] = shorten(shown);
    if (compiled.side_output_cut) {
      return "does not compile: the programs built are larger than " +
             std::to_string(kBuiltProgramsBytes >> 20) +
             " MiB (a large array in your file, perhaps?)";
    }
    if (compiled.timed_out) {
      return "does not compile: the build " + compiled.describe(request_.seconds_per_compile);
    }
    // The sandboxed build's /tmp is bounded: a program that fills it (the chapter's program and
    // its probes link the same objects) is as much too large as one the archive's bound cuts.
    if (compiled.output.find("No space left on device") != std::string::npos) {
      return "does not compile: the programs built are larger than the build's space (a large "
             "array in your file, perhaps?)";
    }
    return "does not compile: " + (error.empty() ? std::string("the build failed") : error);
  }

  [[nodiscard]] Sandbox build_sandbox(const std::string& chapter,
                                      const fs::path& submission) const {
    Sandbox sandbox;
    show_build_inputs(sandbox, chapter);
    sandbox.read_only(submission / chapter).working_directory("/tmp");
    // From the main build: the exported targets and the libraries the exercise links.
    std::vector<std::string> earlier = chapters_up_to(paths_, chapter);
    earlier.pop_back();
    for (const fs::path& file : exported_build_files(paths_.binary_dir, earlier, chapter)) {
      sandbox.read_only(file);
    }
    return sandbox;
  }

  // Configures and builds CHAPTER_exercise (and the chapter's probes) from
  // `submission`/CHAPTER/. In the sandbox the build lives in its private, bounded /tmp and the
  // programs come back through a pipe, as an archive unpacked into `build_dir`: nothing a build
  // writes reaches the grader's disk but the programs it was asked for. Without a sandbox (the
  // hints' builds of the solution's known mistakes, a --no-sandbox run) it builds in `build_dir`.
  ProcessResult compile(const std::string& chapter, const fs::path& submission,
                        const fs::path& build_dir, bool sandboxed) const {
    const fs::path source = paths_.source_dir;
    const fs::path binary = paths_.binary_dir;
    const Sandbox sandbox = build_sandbox(chapter, submission);
    ProcessLimits limits;
    limits.seconds = request_.seconds_per_compile;
    limits.memory_bytes = 4LL << 30;
    limits.file_bytes = 512LL << 20;
    limits.side_output = sandboxed;
    // An honest chapter's programs are about 7 MiB each: a bound on what reaches the host's
    // disk from a build (a student's file can make its program as large as it likes).
    limits.side_output_bytes = kBuiltProgramsBytes;
    // Students' C++ is compiled without optimisation: it compiles fastest, and the time a
    // render takes is spent in the GL driver anyway.
    std::string script =
        "cmake -S \"$1\" -B \"$2\" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 "
        "-DSHADELAB_SOURCE_DIR=\"$3\" -DSHADELAB_BINARY_DIR=\"$4\" "
        "-DSHADELAB_EXERCISE_ROOT=\"$5\" -DSHADELAB_EXERCISE_ONLY=\"$6\" >/dev/null && "
        "cmake --build \"$2\"";
    if (sandboxed) {
      script +=
          " && cd \"$2\" && tar --format=ustar -cf - bin $(test -d probes && echo probes) >&3";
    }
    const std::vector<std::string> argv = {"/bin/sh",
                                           "-c",
                                           script,
                                           "sh",
                                           (source / "grader/exercise_build").string(),
                                           (sandboxed ? kInsideBuild : build_dir).string(),
                                           source.string(),
                                           binary.string(),
                                           submission.string(),
                                           chapter};
    if (!sandboxed) return shadelab::run_process(argv, limits);
    ProcessResult result = sandbox.run(argv, limits);
    if (result.side_output_cut) {
      result.exit_code = 1;  // build() says why
    } else if (result.succeeded()) {
      unpack_programs(result.side_output, build_dir, chapter + "_exercise");
      keep_for_sandbox(build_dir);
    }
    return result;
  }

  std::string hint(const Case& c, const Image& actual, const shadelab::CompareResult& solution) {
    const shadelab::CompareThresholds thresholds;
    std::string best;
    double best_off = 2.0;
    double runner_up_off = 2.0;  // the closest far-closer mistake with other words than `best`
    for (const KnownMistake& mistake : known_mistakes(paths_, c.view.chapter)) {
      const std::optional<Image> image = mistake_image(c, mistake);
      if (!image) continue;
      const shadelab::CompareResult match = compare_images(actual, *image, thresholds);
      const bool far_closer =
          match.same_size && match.rmse < 0.5 * solution.rmse &&
          match.off_fraction <= std::max(thresholds.max_off_fraction, 0.2 * solution.off_fraction);
      if (!far_closer || mistake.what == best) continue;
      if (match.off_fraction < best_off) {
        runner_up_off = best_off;
        best = mistake.what;
        best_off = match.off_fraction;
      } else {
        runner_up_off = std::min(runner_up_off, match.off_fraction);
      }
    }
    // A hint only when one mistake clearly matches (issue 22): where two mistakes look alike in
    // this view (abs() for saturate and a reversed light are the same image wherever only the
    // back is lit), naming the closer one would send half the students the wrong way, so the
    // view names neither and leaves it to a view or formula case that tells them apart. "Clearly"
    // is the runner-up at least twice as far off as the best, and off by more than the metric's
    // own tolerance.
    const bool clear = runner_up_off > std::max(thresholds.max_off_fraction, 2.0 * best_off);
    return clear ? best : std::string();
  }

  // The view rendered with `mistake` made in the solution, from the cache (per grader build,
  // solution, mistake and view: a class pays once), rendered on first use. The mistake is our
  // own edit of our own solution: trusted, so rendered without a sandbox.
  std::optional<Image> mistake_image(const Case& c, const KnownMistake& mistake) {
    const std::string& chapter = c.view.chapter;
    const std::string program_key = mistake_key(chapter, mistake);
    Digest image_key;
    image_key.add(program_key);
    image_key.add_file(c.view.file);
    image_key.add(request_.backend);
    const fs::path cache = paths_.binary_dir / "grade-cache" / chapter;
    const fs::path cached = cache / (image_key.hex() + ".pfm");
    if (fs::exists(cached)) return shadelab::read_pfm(cached);
    if (fs::exists(cache / (image_key.hex() + ".none"))) return std::nullopt;
    fs::create_directories(cache);
    fs::path exe = solution(chapter);
    std::optional<Image> image;
    if (const std::optional<fs::path> found = mistake_sources(chapter, mistake, program_key)) {
      const fs::path& sources = *found;
      bool built = true;
      if (fs::path(mistake.file).extension() == ".cpp") {
        const fs::path build_dir = cache / ("build-" + program_key);
        exe = build_dir / "bin" / (chapter + "_exercise");
        built = fs::exists(exe) || compile(chapter, sources, build_dir, false).succeeded();
      }
      const fs::path output =
          cache / (image_key.hex() + ".tmp-" + std::to_string(getpid()) + ".pfm");
      std::vector<std::string> argv = render_arguments(exe, c.view.file, output, request_.backend);
      argv.insert(argv.end(), {"--shaders", (sources / chapter).string()});
      ProcessLimits limits = render_limits(request_.seconds_per_render);
      limits.working_directory = cache.string();
      if (built && shadelab::run_process(argv, limits).succeeded()) {
        image = shadelab::read_pfm(output);
        fs::rename(output, cached);
      }
    }
    if (!image) write_file(cache / (image_key.hex() + ".none"), "");
    return image;
  }

  // What a known mistake's cached results depend on: the grader's build and the mistake itself.
  std::string mistake_key(const std::string& chapter, const KnownMistake& mistake) {
    Digest key;
    key.add(build_digest());
    key.add(chapter + "\n" + mistake.file + "\n" + mistake.find + "\n" + mistake.replace);
    return key.hex();
  }

  // The chapter's exercise files of the solution with `mistake` made, under the hints' cache as
  // SOURCES/NN_name/FILE; nullopt when the solution no longer holds the mistake's text.
  std::optional<fs::path> mistake_sources(const std::string& chapter,
                                          const KnownMistake& mistake, const std::string& key) {
    std::string text;
    {
      std::ifstream in(paths_.source_dir / "chapters" / chapter / mistake.file);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::size_t at = text.find(mistake.find);
    if (at == std::string::npos) return std::nullopt;
    const fs::path sources = paths_.binary_dir / "grade-cache" / chapter / ("src-" + key);
    fs::create_directories(sources / chapter);
    for (const std::string& file : exercise_files(paths_, chapter)) {
      fs::copy_file(paths_.source_dir / "chapters" / chapter / file, sources / chapter / file,
                    fs::copy_options::overwrite_existing);
    }
    write_file(sources / chapter / mistake.file,
               text.replace(at, mistake.find.size(), mistake.replace));
    return sources;
  }

  // What the cached mistake images depend on besides the mistake and the view: the grader, the
  // solution programs, and the files they read at run time (every chapter's shaders and views,
  // the framework's shaders, the textures), so that an edited shader is never shown stale.
  const std::string& build_digest() {
    if (build_digest_.empty()) {
      Digest digest;
      digest.add_file("/proc/self/exe");
      for (const auto& entry : fs::directory_iterator(paths_.binary_dir / "bin")) {
        digest.add(entry.path().filename().string());
        digest.add_file(entry.path());
      }
      for (const char* folder : {"chapters", "common/shaders", "assets"}) {
        digest.add_tree(paths_.source_dir / folder);
      }
      build_digest_ = digest.hex();
    }
    return build_digest_;
  }

  // How the student's files are named in messages: as the student knows them.
  [[nodiscard]] std::vector<std::pair<fs::path, fs::path>> paths_for(
      const std::string& chapter) const {
    std::vector<std::pair<fs::path, fs::path>> map = {{staged(chapter), submitted_from(chapter)},
                                                      {kInsideSubmission, submitted_from(chapter)}};
    // In the sandbox the tutorial's path of an exercise file is the student's file.
    for (const std::string& file : exercise_files(paths_, chapter)) {
      map.emplace_back(chapters_dir_ / chapter / file, submitted_from(chapter) / file);
    }
    return map;
  }

  static CaseResult new_case(const Case& c) {
    CaseResult result;
    result.chapter = c.view.chapter;
    result.view = c.view.file.stem().string();
    result.hidden = c.view.hidden;
    result.description = c.description;
    return result;
  }

  static CaseResult failed(const Case& c, const std::string& message, const std::string& details) {
    CaseResult result = new_case(c);
    result.message = message;
    result.details = details;
    return result;
  }

  // The sandbox a chapter's renders run in: the shaders, the student's files, the program, and
  // for view i of `cases` a copy of its file as /sandbox/views/i.json, its meshes renamed
  // /sandbox/meshes/i_k.obj (nothing says which view it is, or where a hidden one came from).
  // --- formula cases ---------------------------------------------------------------------------
  // Each formula case of the chapter (formulas.hpp) that tests the student's code, graded like a
  // view: its expression evaluated on the student's functions in a sandbox that sees what a
  // render sees, and compared here with the hand-worked answer. A case that fails and gives
  // what exactly one known mistake gives is named after it.

  [[nodiscard]] fs::path formula_program() const {
    return paths_.binary_dir / "tests" / "formula_check";
  }

  static std::string formula_name(const FormulaCase& c) {
    const std::string number = std::to_string(c.index + 1);
    return "formula_" + std::string(number.size() < 2 ? 1 : 0, '0') + number;
  }

  // The evaluator's input, in a folder of its own that the sandbox's user may read.
  fs::path formula_input(const FormulaSet& set) {
    const fs::path folder = make_folder(work_.path() / "formulas" / set.chapter);
    write_file(folder / "cases.json", set.evaluator_input.dump(1));
    keep_for_sandbox(folder);
    return folder / "cases.json";
  }

  // What a render sees (the shaders, the student's files in place of the chapter's), the
  // evaluator and its input; the chapter's program only for its declarations (--describe).
  Sandbox formula_sandbox(const std::string& chapter, const fs::path& input) const {
    Sandbox sandbox;
    show_shaders(sandbox, chapter);
    sandbox.read_only(executables_.at(chapter), kInsideProgram)
        .read_only(formula_program(), kInside / "formulas")
        .read_only(input, kInside / "cases.json")
        .shader_cache_in_scratch()
        .gpu();
    return sandbox;
  }

  // A C++ exercise's cases are evaluated by the student's own program, its formula probe, which
  // could print any values before its main runs, and the answers as written are public
  // (chapter.json is in every student's copy: an attack that printed 03's five took its score
  // from 0.25 to 0.67). So each is also run at inputs varied with this run's number, and only
  // the solution's probe, run here, says what it should give there (grade_probe_values).
  static bool graded_here(const FormulaSet& set) { return !set.cases.empty(); }

  [[nodiscard]] fs::path student_probe(const FormulaSet& set) const {
    return work_.path() / "build" / set.chapter / "probes" /
           (set.chapter + "_exercise_" + set.probe);
  }

  [[nodiscard]] fs::path solution_probe(const FormulaSet& set) const {
    return paths_.binary_dir / "probes" / (set.chapter + "_" + set.probe);
  }

  // What a C++ chapter's probe sees: itself and its cases, nothing of the chapters.
  [[nodiscard]] Sandbox probe_sandbox(const FormulaSet& set, const fs::path& input) const {
    Sandbox sandbox;
    sandbox.read_only(student_probe(set), kInsideProgram).read_only(input, kInside / "cases.json");
    return sandbox;
  }

  [[nodiscard]] std::vector<std::string> probe_arguments(const fs::path& probe,
                                                         const fs::path& input) const {
    return {probe.string(), "--cases", input.string(), "--number", std::to_string(number_)};
  }

  // The solution's values at this run's varied inputs: our own program, run without a sandbox.
  // A case it cannot evaluate there is our mistake, not the student's.
  FormulaValues solution_formula_values(const FormulaSet& set, const fs::path& input,
                                        const ProcessLimits& limits) const {
    const fs::path probe = solution_probe(set);
    const ProcessResult run = shadelab::run_process(probe_arguments(probe, input), limits);
    if (!run.succeeded()) {
      throw shadelab::Error("the solution's " + probe.filename().string() + " " +
                            run.describe(limits.seconds) + ": " + run.output);
    }
    FormulaValues values = parse_formula_values(run.output);
    for (const FormulaCase& c : set.cases) {
      const auto found = values.find(c.index);
      if (found == values.end() || !found->second.varied) {
        throw shadelab::Error("the solution's " + probe.filename().string() + " gave no value for " +
                              c.value + " at this run's inputs" +
                              (found == values.end() ? "" : ": " + found->second.varied_error));
      }
    }
    return values;
  }

  [[nodiscard]] std::vector<std::string> formula_arguments(const fs::path& program,
                                                           const fs::path& exe,
                                                           const fs::path& input,
                                                           const fs::path& out) const {
    return {program.string(), "--exe",    exe.string(), "--chapters-dir", chapters_dir_.string(),
            "--out",          out.string(), "--cases", input.string(),    "--values",
            "--define",       kNanThroughClamp};
  }

  std::vector<CaseResult> grade_formulas(const std::string& chapter, const std::string& problem) {
    const FormulaSet set = formula_cases(paths_, chapter);
    std::vector<CaseResult> results;
    if (!graded_here(set)) return results;
    std::vector<const FormulaCase*> graded;
    for (const FormulaCase& c : set.cases) {
      if (!c.given) graded.push_back(&c);
    }
    if (graded.empty()) return results;
    const auto result_of = [&](const FormulaCase& c) {
      CaseResult result;
      result.chapter = chapter;
      result.view = formula_name(c);
      result.description = "Formula " + c.value;
      return result;
    };
    if (!problem.empty()) {
      for (const FormulaCase* c : graded) {
        CaseResult result = result_of(*c);
        result.message = problem;
        result.details = details_[chapter];
        results.push_back(std::move(result));
      }
      return results;
    }
    const auto start = std::chrono::steady_clock::now();
    const fs::path input = formula_input(set);
    // One process compiles a shader per case: not a view's time, and --timeout is a view's.
    const ProcessLimits limits =
        render_limits(std::max(request_.seconds_per_render, kFormulaSeconds));
    ProcessResult run;
    FormulaValues solution_values;
    if (!set.probe.empty()) {
      run = request_.sandbox
                ? probe_sandbox(set, input)
                      .run(probe_arguments(kInsideProgram, kInside / "cases.json"), limits)
                : shadelab::run_process(probe_arguments(student_probe(set), input), limits);
      // In a course copy (goldens) the solution's probe is built from the student's own files:
      // it proves nothing, and the cases as written are what a self-check can have.
      if (!request_.goldens) solution_values = solution_formula_values(set, input, limits);
    } else if (request_.sandbox) {
      run = formula_sandbox(chapter, input)
                .run(formula_arguments(kInside / "formulas", kInsideProgram,
                                       kInside / "cases.json", "/tmp/formulas"),
                     limits);
    } else {
      std::vector<std::string> argv = formula_arguments(
          formula_program(), executables_.at(chapter), input, input.parent_path() / "shaders");
      argv.insert(argv.end(), {"--shaders", staged(chapter).string()});
      run = shadelab::run_process(argv, limits);
    }
    const FormulaValues values = parse_formula_values(run.output);
    const double seconds = seconds_since(start);
    std::vector<bool> same_answer;  // per result: the run's inputs have the answer as written
    for (const FormulaCase* c : graded) {
      CaseResult result = result_of(*c);
      result.seconds = seconds / static_cast<double>(graded.size());
      const auto found = values.find(c->index);
      FormulaValue got;
      if (found != values.end()) {
        got = found->second;
      } else {
        got.error = "the evaluation " + (run.succeeded() ? std::string("skipped it")
                                                         : run.describe(limits.seconds));
      }
      result.passed = formula_passes(*c, got);
      const FormulaValue* expected_varied = nullptr;
      if (!solution_values.empty()) expected_varied = &solution_values.at(c->index);
      FormulaValue solution_there;
      if (expected_varied != nullptr) solution_there.value = expected_varied->varied;
      same_answer.push_back(expected_varied != nullptr && formula_passes(*c, solution_there));
      if (result.passed && expected_varied != nullptr &&
          !same_varied_value(*c, got, *expected_varied)) {
        result.passed = false;
        result.message = shorten(varied_message(*c, got, *expected_varied));
        result.explanation = "Worked out by hand: " + c->what +
                             ". Every run also tries inputs of its own near those as written, "
                             "where your function must give what the solution gives: a function "
                             "right only at the inputs as written is not right yet.";
      } else if (result.passed) {
        result.message = "passed: " + formula_message(*c, got);
      } else {
        // No text of the evaluator's error is shown: it compiles the chapter's shaders with the
        // student's, and its messages may quote an earlier chapter's solution, which a render's
        // (--shaders) never do. The views' messages say what does not compile.
        if (!got.value && set.probe.empty()) {
          got.error = run.succeeded()
                          ? "the shaders do not compile with these functions: the views say why"
                          : "the evaluation " + run.describe(limits.seconds);
        } else if (!got.value && !run.succeeded()) {
          got.error = "the probe built from your files " + run.describe(limits.seconds);
        }
        result.message = shorten(formula_message(*c, got));
        result.explanation = "Worked out by hand: " + c->what + ".";
        if (request_.hints && got.value) result.hint = formula_hint(set, *c, values);
      }
      results.push_back(std::move(result));
    }
    hold_back_unproven(results, same_answer);
    return results;
  }

  // A case whose answer at this run's inputs is its answer as written (a triangle on a line has
  // no normal wherever it lies) could be printed by a probe that computes nothing: its pass
  // counts only when every case whose answer did change passes too.
  static void hold_back_unproven(std::vector<CaseResult>& results,
                                 const std::vector<bool>& same_answer) {
    std::string failing;
    bool any_changed = false;
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (same_answer[i]) continue;
      any_changed = true;
      if (!results[i].passed) failing += (failing.empty() ? "" : ", ") + results[i].view;
    }
    if (failing.empty() && any_changed) return;
    for (std::size_t i = 0; i < results.size(); ++i) {
      if (!same_answer[i] || !results[i].passed) continue;
      results[i].passed = false;
      results[i].message =
          "held back: " + results[i].message.substr(results[i].message.find(' ') + 1) +
          ", but its answer is the same at this run's inputs, so that proves nothing alone; it "
          "counts once the cases whose answers change pass" +
          (failing.empty() ? "" : " (" + failing + " fail)");
    }
  }

  // The one known mistake that gives what the student's functions give on every case of the
  // chapter (and fails `c`), or "". One case alone often fits several mistakes; all the cases
  // together tell them apart, or say nothing.
  std::string formula_hint(const FormulaSet& set, const FormulaCase& c,
                           const FormulaValues& student) {
    std::vector<std::string> matching;
    for (const KnownMistake& mistake : known_mistakes(paths_, set.chapter)) {
      // A probe's cases run the chapter's C++, the evaluator's its GLSL.
      if ((fs::path(mistake.file).extension() == ".cpp") == set.probe.empty()) continue;
      const FormulaValues values = mistake_formula_values(set, mistake);
      const auto theirs = values.find(c.index);
      if (theirs == values.end() || formula_passes(c, theirs->second)) continue;
      const bool everywhere = std::all_of(set.cases.begin(), set.cases.end(), [&](const auto& k) {
        const auto a = student.find(k.index);
        const auto b = values.find(k.index);
        return a != student.end() && b != values.end() &&
               same_formula_value(k, a->second, b->second);
      });
      if (everywhere &&
          std::find(matching.begin(), matching.end(), mistake.what) == matching.end()) {
        matching.push_back(mistake.what);
      }
    }
    return matching.size() == 1 ? matching.front() : std::string();
  }

  // The chapter's formula values with `mistake` made in the solution: our own edit of our own
  // files, evaluated without a sandbox, cached like the mistakes' images.
  FormulaValues mistake_formula_values(const FormulaSet& set, const KnownMistake& mistake) {
    const std::string key = mistake_key(set.chapter, mistake);
    Digest values_key;
    values_key.add(key);
    values_key.add(set.evaluator_input.dump());
    values_key.add(request_.backend);
    const fs::path cache = paths_.binary_dir / "grade-cache" / set.chapter;
    const fs::path cached = cache / ("formulas-" + values_key.hex() + ".txt");
    if (fs::exists(cached)) {
      std::ifstream in(cached);
      return parse_formula_values(
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
    }
    const std::optional<fs::path> sources = mistake_sources(set.chapter, mistake, key);
    if (!sources) return {};
    const fs::path input = cache / ("formulas-" + values_key.hex() + ".input.json");
    write_file(input, set.evaluator_input.dump(1));
    std::vector<std::string> argv;
    if (!set.probe.empty()) {
      // The mistake's build, shared with its images (mistake_image), and its probe as written.
      const fs::path build_dir = cache / ("build-" + key);
      const fs::path probe =
          build_dir / "probes" / (set.chapter + "_exercise_" + set.probe);
      if (!fs::exists(probe) && !compile(set.chapter, *sources, build_dir, false).succeeded()) {
        return {};
      }
      argv = {probe.string(), "--cases", input.string()};
    } else {
      argv = formula_arguments(formula_program(), solution(set.chapter), input,
                               cache / ("formulas-" + values_key.hex() + ".shaders"));
      argv.insert(argv.end(), {"--shaders", (*sources / set.chapter).string()});
    }
    // The evaluator compiles a shader per case, as for the student's (grade_formulas): a view's
    // time is too short under load, and a timed-out mistake would name no hint.
    const ProcessResult run = shadelab::run_process(
        argv, render_limits(std::max(request_.seconds_per_render, kFormulaSeconds)));
    if (!run.succeeded()) return {};
    const fs::path temporary = cached.string() + ".tmp-" + std::to_string(getpid());
    write_file(temporary, run.output);
    fs::rename(temporary, cached);
    return parse_formula_values(run.output);
  }

  Sandbox render_sandbox(const std::string& chapter, const std::vector<const Case*>& cases) {
    const fs::path input = make_folder(work_.path() / "input" / chapter);
    Sandbox sandbox;
    show_shaders(sandbox, chapter);
    sandbox.read_only(staged(chapter), kInsideSubmission)
        .read_only(executables_[chapter], kInsideProgram)
        .environment("SHADELAB_SHADER_DEFINES", kNanThroughClamp)
        .shader_cache_in_scratch()
        // The views' results on a tmpfs of their own: a program that fills /tmp still gets
        // its image, output and status back.
        .scratch_folder(kInsideResults, kResultsBytes)
        .gpu();
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string number = std::to_string(i);
      // A texture keeps its extension, which the view parser reads as "an image file".
      const auto [text, meshes, textures, models] = relocate_view(
          cases[i]->view.file,
          [&](std::size_t k, const fs::path&) {
            return kInside / "meshes" / (number + "_" + std::to_string(k) + ".obj");
          },
          [&](std::size_t k, const fs::path& file) {
            return kInside / "textures" /
                   (number + "_" + std::to_string(k) + file.extension().string());
          });
      write_file(input / (number + ".json"), text);
      for (std::size_t k = 0; k < textures.size(); ++k) {
        const std::string texture =
            number + "_" + std::to_string(k) + textures[k].extension().string();
        fs::copy_file(textures[k], input / texture, fs::copy_options::overwrite_existing);
        sandbox.read_only(input / texture, kInside / "textures" / texture);
      }
      sandbox.read_only(input / (number + ".json"), kInside / "views" / (number + ".json"));
      // Copies, not the files themselves: /proc/self/mountinfo names a mount's source, and a
      // hidden view's mesh lives in the instructor's folder, whose names say what it tests.
      for (std::size_t k = 0; k < meshes.size(); ++k) {
        const std::string mesh = number + "_" + std::to_string(k) + ".obj";
        const auto beside = [&](const std::string& name) {
          sandbox.read_only(input / name, kInside / "meshes" / name);
        };
        // A model with materials as staged: its mtllib lines name the libraries beside it,
        // whose texture lines name the textures beside them.
        if (models[k].obj.empty()) {
          fs::copy_file(meshes[k], input / mesh, fs::copy_options::overwrite_existing);
        } else {
          write_file(input / mesh, models[k].obj);
        }
        beside(mesh);
        for (const auto& [name, library] : models[k].libraries) {
          write_file(input / name, library);
          beside(name);
        }
        for (const auto& [file, name] : models[k].textures) {
          fs::copy_file(file, input / name, fs::copy_options::overwrite_existing);
          beside(name);
        }
      }
    }
    keep_for_sandbox(input);
    return sandbox;
  }

  // How long a student's render of `c` may take: --timeout, or more where the solution itself
  // took long (a loaded machine, a slow view), so that a limit measures the student's program
  // against the solution's, not against a guess.
  [[nodiscard]] double render_seconds(const Case& c) const {
    return std::max(request_.seconds_per_render, kSlowerThanSolution * c.reference_seconds);
  }

  // Renders a chapter's views with the chapter's program (the solution's, running the
  // student's shaders, or the exercise's, built from the student's C++), all in one process and
  // one sandbox: --render-views makes one context and compiles each shader program once for
  // every view, where a process per view paid a context and a link (from the driver's cache) each
  // time. Each view still fails alone: the program writes each view's output to its own log and
  // its exit code and time to its own status file, and keeps each view's time limit with a
  // watchdog thread (a hung shader never gives control back) that ends the process with 124. A
  // shell inside runs the program, and when it ends before the last view (a crash in the driver,
  // an output flood, a time-out) gives the first view without a status the program's exit code
  // and the time it took, then starts the program again after that view; after a time-out it
  // stops (a program that hung once will hang again). The shell's own timeout, the remaining
  // views' limits together, stops a program whose watchdog the student's C++ turned off. The
  // shell sends back each view's image, output and exit status as one archive through a pipe.
  // The student's code runs beside that shell and could tamper with what it sends, but only with
  // this chapter's results, which are the student's own anyway. Returns one result per case, its
  // image in side_output.
  struct Render {
    ProcessResult run;
    double seconds = 0.0;
  };
  std::vector<Render> render_chapter(const std::string& chapter,
                                     const std::vector<const Case*>& cases) {
    std::vector<Render> results;
    if (!request_.sandbox) {
      for (const Case* c : cases) {
        const auto start = std::chrono::steady_clock::now();
        ProcessResult run = render_alone(*c);
        results.push_back({std::move(run), seconds_since(start)});
      }
      return results;
    }
    const Sandbox sandbox = render_sandbox(chapter, cases);
    const std::string backend =
        request_.backend.empty() ? "" : " --backend " + shell_word(request_.backend);
    const std::string count = std::to_string(cases.size());
    // The lists are written before anything of the student's runs: list i holds views i to the
    // last, for a start after view i - 1 ended the program.
    std::string script = "cd " + kInsideResults.string() + " || exit 1\n";
    std::string limits_by_start = "case $i in\n";
    double seconds = 30.0;  // the shell, the archive
    double remaining = 0.0;
    for (std::size_t i = cases.size(); i-- > 0;) {
      remaining += render_seconds(*cases[i]) + 2.0;
      limits_by_start += std::to_string(i) + ") t=" + std::to_string(remaining) + " ;;\n";
    }
    limits_by_start += "esac\n";
    seconds += remaining;
    for (std::size_t start = 0; start < cases.size(); ++start) {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = start; i < cases.size(); ++i) {
        const std::string n = std::to_string(i);
        list.push_back({{"view", (kInside / "views" / (n + ".json")).string()},
                        {"output", (kInsideResults / (n + ".pfm")).string()},
                        {"log", (kInsideResults / (n + ".log")).string()},
                        {"status", (kInsideResults / (n + ".status")).string()},
                        {"seconds", render_seconds(*cases[i])}});
      }
      script += "cat >list-" + std::to_string(start) + ".json <<'END_OF_LIST'\n" + list.dump() +
                "\nEND_OF_LIST\n";
    }
    script += "i=0\n"
              "while [ $i -lt " + count + " ]; do\n" + limits_by_start +
              "  s=$(date +%s%N)\n"
              "  timeout -k 2 $t " + kInsideProgram.string() + " --render-views list-$i.json" +
              " --size " + kSize + " --shaders " + kInsideSubmission.string() + backend +
              " >run.log 2>&1 3>&-; c=$?\n"
              "  e=$(( ($(date +%s%N) - s) / 1000000 ))\n"
              // The views this start finished; what is left of its time is the next one's.
              "  j=$i\n"
              "  while [ $j -lt " + count + " ] && [ -f $j.status ]; do\n"
              "    read x m <$j.status; case $m in ''|*[!0-9]*) m=0 ;; esac\n"
              "    e=$((e - m)); j=$((j + 1))\n"
              "  done\n"
              "  [ $j -ge " + count + " ] && break\n"
              // Ended before the view's log was opened: what it said is the view's.
              "  [ -e $j.log ] || cp run.log $j.log\n"
              "  [ $e -ge 0 ] || e=0\n"
              "  echo \"$c $e\" >$j.status\n"
              "  [ $c -eq 124 ] && break\n"
              "  i=$((j + 1))\n"
              "done\n";
    ProcessLimits limits = render_limits(seconds);
    limits.side_output = true;
    limits.side_output_bytes = 256U << 20;
    // The archive is made when the views' shell ends, however it ends.
    const std::vector<std::string> wrapped = {"/bin/sh", "-c",
                                              "/bin/sh -c \"$1\" sh; cd " +
                                                  kInsideResults.string() +
                                                  " && tar --format=ustar -cf - . >&3",
                                              "sh", script};
    const ProcessResult run = sandbox.run(wrapped, limits);
    std::map<std::string, std::string> files;
    std::string problem;
    try {
      if (run.side_output_cut) throw shadelab::Error("they wrote more than 256 MiB");
      files = read_archive(run.side_output);
    } catch (const shadelab::Error& error) {
      problem = error.what();
    }
    std::string stopped;  // the view that timed out, when one did
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string n = std::to_string(i);
      ProcessResult result;
      std::istringstream status(files.count(n + ".status") != 0 ? files[n + ".status"] : "");
      int code = -1;
      long long milliseconds = 0;
      if (!(status >> code >> milliseconds)) {
        result.output = stopped.empty() ? "the chapter's renders ended before this view (" +
                                              (problem.empty() ? run.describe(seconds) : problem) +
                                              ")\n" + run.output
                                        : "not run: the view " + stopped + " timed out";
        results.push_back({result, 0.0});
        continue;
      }
      result.output = files[n + ".log"].substr(0, 64 * 1024);
      result.side_output = files[n + ".pfm"];
      if (code == 124 || (code == 128 + SIGKILL && static_cast<double>(milliseconds) >=
                                                       1000.0 * render_seconds(*cases[i]))) {
        result.timed_out = true;
        stopped = cases[i]->view.file.stem().string();
      } else if (code > 128 && code < 128 + 65) {
        result.signal = code - 128;
      } else {
        result.exit_code = code;
      }
      results.push_back({result, static_cast<double>(milliseconds) / 1000.0});
    }
    return results;
  }

  // One view in a process of its own, without a sandbox (--no-sandbox): its image read back
  // from the file it wrote into side_output.
  ProcessResult render_alone(const Case& c) {
    const std::string chapter = c.view.chapter;
    ProcessLimits limits = render_limits(render_seconds(c));
    const fs::path image = make_folder(work_.path() / "actual" / chapter) / "image.pfm";
    fs::remove(image);
    std::vector<std::string> argv =
        render_arguments(executables_[chapter], c.view.file, image, request_.backend);
    argv.insert(argv.end(), {"--shaders", staged(chapter).string()});
    limits.working_directory = make_folder(work_.path() / "scratch").string();
    limits.environment.push_back(std::string("SHADELAB_SHADER_DEFINES=") + kNanThroughClamp);
    ProcessResult run = shadelab::run_process(argv, limits);
    std::ifstream in(image, std::ios::binary);
    run.side_output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return run;
  }

  // Grades one view from its render's result.
  CaseResult evaluate(const Case& c, const Render& render) {
    const ProcessResult& run = render.run;
    const std::string chapter = c.view.chapter;
    const std::string name = c.view.file.stem().string();
    CaseResult result = new_case(c);
    result.seconds = render.seconds;
    if (run.output.rfind("not run: ", 0) == 0) {
      result.message = run.output;
      return result;
    }
    if (!run.succeeded()) {
      // The chapter's own one-line error (a shader's file:line, say) names the student's file.
      result.details = shorten(rename_paths(run.output, paths_for(chapter)));
      result.message = "the render " + run.describe(render_seconds(c));
      if (const std::string first = result.details.substr(0, result.details.find('\n'));
          !first.empty()) {
        result.message += ": " + first;
      }
      return result;
    }
    // The image is the student program's word: checked against the size asked for before
    // anything is allocated for it.
    Image actual;
    try {
      if (run.side_output_cut) throw shadelab::Error("it is larger than any image asked for");
      actual = shadelab::parse_pfm(run.side_output, "the image", kSizeAsked);
    } catch (const shadelab::Error& error) {
      result.message =
          std::string("no image: the program wrote no readable image (") + error.what() + ")";
      return result;
    }
    long bad = 0;
    for (glm::vec4& p : actual.pixels) {
      if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b)) ++bad;
    }
    const shadelab::CompareThresholds thresholds;
    const shadelab::CompareResult compared = compare_images(actual, c.reference, thresholds);
    result.passed = bad == 0 && compared.passed(thresholds);
    result.message =
        bad > 0 ? std::to_string(bad) + " pixels are NaN or Inf (an 8-bit image " +
                      "would hide them, and so would clamp() on some GPUs): " + compared.summary()
                : compared.summary();
    if (!c.view.hidden || request_.show_hidden) {
      const fs::path folder = request_.out / chapter;
      fs::create_directories(folder);
      result.expected = folder / (name + ".expected.png");
      result.actual = folder / (name + ".actual.png");
      shadelab::write_png(c.reference, result.expected);
      shadelab::write_png(actual, result.actual);
      if (!compared.same_size) {
        result.explanation = "your image is " + std::to_string(actual.width) + "x" +
                             std::to_string(actual.height) + ", the expected one " +
                             std::to_string(c.reference.width) + "x" +
                             std::to_string(c.reference.height);
      } else if (!result.passed) {
        const Difference difference =
            explain_difference(actual, c.reference, compared, view_output(c.view.file));
        result.explanation = difference.words;
        if (request_.hints) result.hint = hint(c, actual, compared);
        result.difference_note = difference.map_note;
        result.difference = folder / (name + ".diff.png");
        shadelab::write_png(difference.map, result.difference);
        if (difference.dark) {
          result.exposure = difference.exposure;
          result.boosted_expected = folder / (name + ".expected.bright.png");
          result.boosted_actual = folder / (name + ".actual.bright.png");
          shadelab::write_png(difference.boosted_expected, result.boosted_expected);
          shadelab::write_png(difference.boosted_actual, result.boosted_actual);
        }
      }
    }
    return result;
  }

  const Paths& paths_;
  const Request& request_;
  fs::path chapters_dir_;
  // A private folder for one grading run, removed when the run ends (and on SIGINT, SIGTERM or
  // SIGHUP). It is outside --out, so a report folder only ever holds reports and images; the
  // sandbox's user reads the staged files from it.
  TemporaryFolder work_{"shadelab-grade",
                        fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec};
  std::map<std::string, fs::path> executables_;
  std::map<std::string, std::string> details_;
  // The number a check's {number} stands for: new for every run, so that no program built from
  // a student's files can know the answer beforehand.
  unsigned number_ = std::random_device()();
  std::string build_digest_;
};

}  // namespace

int ChapterResult::passed() const {
  return static_cast<int>(
      std::count_if(cases.begin(), cases.end(), [](const CaseResult& c) { return c.passed; }));
}

double ChapterResult::score() const {
  return cases.empty() ? 0.0 : static_cast<double>(passed()) / static_cast<double>(cases.size());
}

double Report::points() const {
  double total = 0.0;
  for (const ChapterResult& chapter : chapters) total += chapter.score();
  return total;
}

bool Report::all_passed() const {
  return std::all_of(chapters.begin(), chapters.end(), [](const ChapterResult& chapter) {
    return !chapter.cases.empty() && chapter.passed() == static_cast<int>(chapter.cases.size());
  });
}

std::vector<std::string> chapters_with_exercises(const Paths& paths) {
  std::vector<std::string> chapters;
  for (const auto& entry : fs::directory_iterator(paths.source_dir / "chapters")) {
    if (fs::is_directory(entry.path() / "exercise")) {
      chapters.push_back(entry.path().filename().string());
    }
  }
  std::sort(chapters.begin(), chapters.end());
  return chapters;
}

std::vector<View> views_to_grade(const Paths& paths, const std::vector<std::string>& chapters,
                                 const fs::path& hidden_views) {
  if (!hidden_views.empty()) check_hidden_views(hidden_views, chapters_with_exercises(paths));
  std::vector<View> views;
  for (const std::string& chapter : chapters) {
    std::vector<View> mine;
    for (const auto& entry :
         fs::directory_iterator(paths.source_dir / "chapters" / chapter / "views")) {
      if (entry.path().extension() == ".json") mine.push_back({chapter, entry.path(), false});
    }
    const fs::path hidden = hidden_views / chapter;
    if (!hidden_views.empty() && fs::is_directory(hidden)) {
      for (const auto& entry : fs::directory_iterator(hidden)) {
        if (entry.path().extension() == ".json") mine.push_back({chapter, entry.path(), true});
      }
    }
    std::sort(mine.begin(), mine.end(), [](const View& a, const View& b) {
      return std::pair(a.hidden, a.file.filename()) < std::pair(b.hidden, b.file.filename());
    });
    views.insert(views.end(), mine.begin(), mine.end());
  }
  return views;
}

std::vector<std::string> chapters_built_on(const Paths& paths, const std::string& chapter) {
  static const shadelab::Pattern uses(R"(^\s*USES\s+([^)]*))");
  std::set<std::string> found;
  std::vector<std::string> todo = {chapter};
  while (!todo.empty()) {
    const fs::path file = paths.source_dir / "chapters" / todo.back() / "CMakeLists.txt";
    todo.pop_back();
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      const auto match = uses.search(line);
      if (!match) continue;
      std::istringstream names((*match)[1]);
      for (std::string name; names >> name;) {
        if (name.size() > 3 && name < chapter && found.insert(name).second) todo.push_back(name);
      }
    }
  }
  return {found.begin(), found.end()};
}

Image read_reference(const fs::path& without_extension) {
  const fs::path pfm = fs::path(without_extension.string() + ".pfm");
  const fs::path png = fs::path(without_extension.string() + ".png");
  if (fs::exists(pfm)) return shadelab::read_pfm(pfm);
  if (fs::exists(png)) return shadelab::read_png(png);
  throw shadelab::Error("no reference image " + pfm.string() + " or " + png.string() +
                        " (render the references again, or bless the view's golden)");
}

double read_reference_seconds(const fs::path& without_extension) {
  std::ifstream in(without_extension.string() + ".seconds");
  double seconds = 0.0;
  return in >> seconds && std::isfinite(seconds) && seconds > 0.0 ? seconds : 0.0;
}

namespace {

// The machine's load averages, as /proc/loadavg says them ("1.52 1.20 0.98"), or "unknown".
std::string load_averages() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  std::string five;
  std::string fifteen;
  return in >> one >> five >> fifteen ? one + " " + five + " " + fifteen : "unknown";
}

}  // namespace

void render_references(const Paths& paths, const std::vector<View>& views, const fs::path& folder,
                       double seconds_per_render, const std::string& backend) {
  // The solutions are the tutorial's own programs: they run outside the sandbox, before any
  // student code, into a folder no sandbox is shown.
  // Private, and each view handed over as a copy: the references of hidden views, and a hidden
  // view's path in a command line, are for no other account of a shared server to see.
  const fs::path scratch = folder / ".scratch";
  fs::create_directories(scratch);
  fs::permissions(folder, fs::perms::owner_all);
  std::size_t number = 0;
  for (const View& view : views) {
    const fs::path stem = folder / view.chapter / view.file.stem();
    // The copy names each mesh by its real path: the solution runs outside any sandbox.
    const fs::path copy = scratch / (std::to_string(number++) + ".json");
    const auto same = [](std::size_t, const fs::path& file) { return file; };
    write_file(copy, relocate_view(view.file, same, same).text);
    const fs::path output = stem.string() + ".pfm";
    fs::create_directories(output.parent_path());
    const fs::path exe = paths.binary_dir / "bin" / view.chapter;
    if (!fs::exists(exe)) {
      throw shadelab::Error("no solution build of " + view.chapter + " at " + exe.string() +
                            " (run ./shadelab build)");
    }
    // A solution that runs out of time is the machine's problem (a loaded server, a small
    // container), not the view's: it gets a second try with a limit long enough for any view,
    // and if that fails too the message says so, with the load.
    ProcessLimits limits = render_limits(seconds_per_render);
    limits.working_directory = scratch.string();
    const auto start = std::chrono::steady_clock::now();
    ProcessResult run = shadelab::run_process(render_arguments(exe, copy, output, backend), limits);
    if (run.timed_out) {
      limits.seconds = std::max(kLongestReferenceSeconds, 4.0 * seconds_per_render);
      run = shadelab::run_process(render_arguments(exe, copy, output, backend), limits);
      if (run.timed_out) {
        throw shadelab::Error(
            "this machine is too slow or too busy to grade now: the solution of " + view.chapter +
            " took over " + std::to_string(static_cast<int>(seconds_per_render)) +
            " s and then over " + std::to_string(static_cast<int>(limits.seconds)) +
            " s to render " + view.file.string() + " (load averages " + load_averages() +
            "); the view itself is fine. Grade again when the machine is quieter, or give "
            "more time with --timeout");
      }
    }
    if (!run.succeeded()) {
      throw shadelab::Error("the solution of " + view.chapter + " cannot render " +
                            view.file.string() + " (" + run.describe(limits.seconds) +
                            "); fix the view before grading anyone:\n" + run.output);
    }
    // The students' limits are scaled from this (grade(): --timeout, or more).
    std::ofstream(stem.string() + ".seconds") << seconds_since(start) << "\n";
  }
  fs::remove_all(scratch);
}

namespace {

// What every view's reference depends on besides the view: the grader (its render options,
// kSize among them), the solution programs, what they read as they run (the chapters' shaders
// and files, the framework's shaders, the assets) and the backend. The chapters' views/ are left
// out: each view is its own key (reference_view_key), so an edited view renders only itself.
std::string reference_tree(const Paths& paths, const std::string& backend) {
  Digest digest;
  digest.add_file("/proc/self/exe");
  digest.add(std::string("size ") + kSize + " backend " + backend);
  for (const std::string& chapter : chapters_with_exercises(paths)) {
    digest.add(chapter);
    digest.add_file(paths.binary_dir / "bin" / chapter);
  }
  std::vector<fs::path> files;
  std::error_code error;
  const fs::path chapters = paths.source_dir / "chapters";
  for (auto it = fs::recursive_directory_iterator(chapters, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it.depth() == 1 && it->path().filename() == "views") {
      it.disable_recursion_pending();
    } else if (it->is_regular_file(error)) {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    digest.add(fs::relative(file, chapters).string());
    digest.add_file(file);
  }
  digest.add_tree(paths.source_dir / "common/shaders");
  digest.add_tree(paths.source_dir / "assets");
  return digest.hex();
}

// A view's own part of its reference's key: its text and the bytes of the meshes and textures
// it names (wherever they are: a hidden view's folder is no part of the tree). Its file's name
// is not: the cache never says which hidden view an entry is.
std::string reference_view_key(const View& view) {
  Digest digest;
  digest.add_file(view.file);
  const auto same = [](std::size_t, const fs::path& file) { return file; };
  const RelocatedView relocated = relocate_view(view.file, same, same);
  for (const fs::path& mesh : relocated.meshes) digest.add_file(mesh);
  digest.add("textures");
  for (const fs::path& texture : relocated.textures) digest.add_file(texture);
  // A model's .mtl files (as staged, which keeps every line the solution reads) and their
  // textures: an edited material is a new reference.
  digest.add("materials");
  for (const StagedModel& model : relocated.models) {
    for (const auto& [name, library] : model.libraries) digest.add(library);
    for (const auto& [texture, name] : model.textures) digest.add_file(texture);
  }
  return digest.hex();
}

}  // namespace

ReferenceCounts prepare_references(const Paths& paths, const std::vector<View>& views,
                                   const fs::path& folder, const fs::path& cache,
                                   double seconds_per_render, const std::string& backend) {
  ReferenceCounts counts;
  if (cache.empty()) {
    render_references(paths, views, folder, seconds_per_render, backend);
    counts.rendered = static_cast<int>(views.size());
    return counts;
  }
  const ReferenceCache store(cache);
  const std::string tree = reference_tree(paths, backend);
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::owner_all);
  std::vector<View> missing;
  std::vector<std::string> missing_keys;
  for (const View& view : views) {
    const std::string key = reference_view_key(view);
    const fs::path stem = folder / view.chapter / view.file.stem();
    if (const std::optional<fs::path> entry = store.find(tree, view.chapter, key)) {
      // A tree pruned by another grader between find and copy is rendered after all.
      std::error_code error;
      fs::create_directories(stem.parent_path(), error);
      bool copied = !error;
      for (const char* extension : {".pfm", ".seconds"}) {
        copied = copied && fs::copy_file(entry->string() + extension, stem.string() + extension,
                                         fs::copy_options::overwrite_existing, error);
      }
      if (copied) {
        ++counts.from_cache;
        continue;
      }
    }
    missing.push_back(view);
    missing_keys.push_back(key);
  }
  store.touch(tree);
  if (missing.empty()) return counts;
  render_references(paths, missing, folder, seconds_per_render, backend);
  counts.rendered = static_cast<int>(missing.size());
  for (std::size_t i = 0; i < missing.size(); ++i) {
    // A cache that cannot be written costs the next run time, never this run its grade.
    try {
      store.store(tree, missing[i].chapter, missing_keys[i],
                  folder / missing[i].chapter / missing[i].file.stem());
    } catch (const std::exception& error) {
      std::cerr << "shadelab grade: warning: the reference of " << missing[i].chapter
                << " was not kept in the cache " << cache.string() << ": " << error.what()
                << "\n";
      break;
    }
  }
  return counts;
}

Report grade(const Paths& paths, const Request& request) {
  return Grader(paths, request).run();
}

std::string list_visible(const Paths& paths, const Request& request) {
  return Grader(paths, request).visible();
}

}  // namespace grader
