#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>
#include <unistd.h>

#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/core/subprocess.hpp"
#include "digest.hpp"
#include "reports.hpp"

namespace grader {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_inside(const fs::path& path, const fs::path& folder) {
  const fs::path a = fs::weakly_canonical(path);
  const fs::path b = fs::weakly_canonical(folder);
  const auto [end, ignored] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return end == b.end();
}

std::string score_text(double score) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", score);
  return text;
}

}  // namespace

std::string csv_field(const std::string& text) {
  std::string field = text;
  if (!field.empty() && std::string("=+-@\t\r").find(field.front()) != std::string::npos) {
    field.insert(field.begin(), '\'');
  }
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string quoted = "\"";
  for (const char ch : field) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

void write_no_grade(const fs::path& folder, const std::string& why) {
  fs::create_directories(folder);
  for (const Format format :
       {Format::text, Format::json, Format::gradescope, Format::junit, Format::html}) {
    std::error_code ignored;
    fs::remove(folder / report_file_name(format), ignored);
  }
  const nlohmann::ordered_json report = {{"score", 0},           {"max_score", 0},
                                         {"all_passed", false}, {"error", why},
                                         {"chapters", nlohmann::json::array()}};
  write_atomically(folder / "report.json", shadelab::json_text(report) + "\n");
  write_atomically(folder / "report.txt", "no grade: " + why + "\n");
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw shadelab::Error("cannot write " + temporary.string());
  }
  fs::rename(temporary, path);
}

int grade_batch(const Paths& paths, const fs::path& self, const BatchRequest& request) {
  if (!fs::is_directory(request.batch)) {
    throw shadelab::UsageError("--batch " + request.batch.string() + " is not a folder");
  }
  if (is_inside(request.out, request.batch)) {
    throw shadelab::UsageError("--out " + request.out.string() + " is inside --batch " +
                               request.batch.string() +
                               ": it would be graded as a student next time; put it elsewhere");
  }
  std::vector<std::string> chapters = request.chapters;
  if (chapters.empty()) chapters = chapters_with_exercises(paths);
  const std::vector<View> views = views_to_grade(paths, chapters, request.hidden_views);
  fs::create_directories(request.out);

  // The references, rendered once for the class before any student's code runs, in a private
  // folder that no sandbox is shown. A solution that cannot render a view stops the run here.
  char pattern[] = "/tmp/shadelab-references-XXXXXX";
  if (mkdtemp(pattern) == nullptr) throw shadelab::Error("cannot create a temporary folder");
  const fs::path references = pattern;
  struct Remove {
    fs::path path;
    ~Remove() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } remove{references};
  render_references(paths, views, references, request.seconds_per_render, request.backend);

  // What every student is graded against: the grader, the options, the views, the solutions.
  Digest against;
  against.add_file(self);
  for (const std::string& arg : request.passthrough) against.add(arg);
  for (const View& view : views) {
    against.add(view.chapter + "/" + view.file.filename().string() + (view.hidden ? "*" : ""));
    against.add_file(view.file);
  }
  for (const std::string& chapter : chapters) {
    against.add_file(paths.binary_dir / "bin" / chapter);
  }
  against.add_tree(paths.source_dir / "chapters");
  against.add_tree(paths.source_dir / "common/shaders");
  against.add_tree(paths.source_dir / "assets/textures");

  std::vector<std::string> students;
  for (const auto& entry : fs::directory_iterator(request.batch)) {
    std::error_code error;
    if (fs::is_directory(fs::symlink_status(entry.path(), error))) {
      students.push_back(entry.path().filename().string());
    } else if (fs::is_symlink(fs::symlink_status(entry.path(), error))) {
      std::cerr << "shadelab grade: " << entry.path().string()
                << " is a symbolic link, not a student's folder: skipped\n";
    }
  }
  std::sort(students.begin(), students.end());
  std::atomic<std::size_t> next{0};
  std::atomic<int> graded{0};
  std::atomic<int> skipped{0};
  std::atomic<int> broken{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < students.size();) {
      const fs::path folder = request.out / students[i];
      Digest key;
      key.add(against.hex());
      key.add_tree(request.batch / students[i]);
      const fs::path key_file = folder / "grading-key.txt";
      if (fs::exists(folder / "report.json") && fs::exists(key_file) &&
          read_text(key_file) == key.hex() + "\n") {
        ++skipped;
        continue;
      }
      std::vector<std::string> argv = {self.string(),
                                       "--submission",
                                       (request.batch / students[i]).string(),
                                       "--out",
                                       folder.string(),
                                       "--references",
                                       references.string()};
      argv.insert(argv.end(), request.passthrough.begin(), request.passthrough.end());
      shadelab::ProcessLimits limits;
      limits.seconds = 1800.0;
      std::string why;
      try {
        const shadelab::ProcessResult run = shadelab::run_process(argv, limits);
        if (run.exit_code != 0 && run.exit_code != 1) {
          why = "the grader " + run.describe(limits.seconds) + ": " + run.output;
        }
      } catch (const std::exception& error) {
        why = error.what();
      }
      if (!why.empty()) {
        ++broken;
        std::cerr << "shadelab grade: " << students[i] << ": " << why << "\n";
        write_no_grade(folder, why);
        std::error_code ignored;
        fs::remove(key_file, ignored);
      } else {
        write_atomically(key_file, key.hex() + "\n");
      }
      ++graded;
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, request.jobs); ++j) pool.emplace_back(worker);
  for (std::thread& thread : pool) thread.join();

  std::string book = csv_field("student") + ",score,max_score";
  for (const std::string& chapter : chapters) book += "," + csv_field(chapter);
  book += ",note\n";
  for (const std::string& student : students) {
    std::string line = csv_field(student);
    std::string note;
    std::map<std::string, double> scores;
    double score = 0.0;
    try {
      const nlohmann::json report =
          shadelab::parse_json(read_text(request.out / student / "report.json"));
      score = report.at("score").get<double>();
      for (const auto& chapter : report.at("chapters")) {
        scores[chapter.at("chapter").get<std::string>()] = chapter.at("score").get<double>();
      }
      if (report.contains("error")) note = "not graded: " + report["error"].get<std::string>();
    } catch (const std::exception&) {
      note = "no report";
    }
    line += "," + score_text(score) + "," + std::to_string(chapters.size());
    for (const std::string& chapter : chapters) {
      line += "," + score_text(scores.count(chapter) != 0 ? scores[chapter] : 0.0);
    }
    line += "," + csv_field(note.substr(0, note.find('\n'))) + "\n";
    book += line;
  }
  write_atomically(request.out / "gradebook.csv", book);
  std::cout << "graded " << graded << ", up to date " << skipped;
  if (broken > 0) std::cout << ", could not grade " << broken;
  std::cout << "; gradebook: " << (request.out / "gradebook.csv").string() << "\n";
  return broken > 0 ? shadelab::kExitFailure : shadelab::kExitSuccess;
}

}  // namespace grader
