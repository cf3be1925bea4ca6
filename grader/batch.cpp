#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string_view>
#include <sys/stat.h>
#include <system_error>
#include <thread>
#include <unistd.h>

#include "cleanup.hpp"
#include "common/core/error.hpp"
#include "common/core/json.hpp"
#include "common/core/subprocess.hpp"
#include "digest.hpp"
#include "reports.hpp"
#include "staging.hpp"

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

// What a walk of a student's folder reads before it stops (for that student alone): deeper or
// larger than any submission needs, and a student's folder is theirs to fill.
constexpr int kMaxDepth = 16;
constexpr std::size_t kMaxEntries = 10000;
constexpr std::size_t kMaxKeyedFileBytes = 1U << 20;  // larger files: keyed by what stat says
constexpr std::uintmax_t kMaxKeyedBytes = 64U << 20;  // read for one student's key, in all
constexpr std::size_t kMaxGitFileBytes = 1U << 20;    // .git/HEAD, a ref, packed-refs

// The code point of the UTF-8 sequence at `at`, and its length; a length of 0 when the bytes
// there are no valid sequence (overlong, a surrogate, past U+10FFFF, cut short).
std::pair<char32_t, std::size_t> decode_utf8(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return {lead, 1};
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || at + length > text.size()) return {0, 0};
  char32_t point = lead & (0x7F >> length);
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return {0, 0};
    point = (point << 6) | (byte(at + i) & 0x3F);
  }
  static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (point < kSmallest[length] || point > 0x10FFFF || (point >= 0xD800 && point <= 0xDFFF)) {
    return {0, 0};
  }
  return {point, length};
}

bool is_control(char32_t point) { return point < 0x20 || (point >= 0x7F && point < 0xA0); }

bool is_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = decode_utf8(text, at).second;
    if (length == 0) return false;
    at += length;
  }
  return true;
}

// A name as a message or the gradebook shows it: on one line and valid UTF-8, with a control
// character or a byte that is no UTF-8 written as \n, \t or \xNN.
std::string shown(std::string_view name) {
  std::string text;
  for (std::size_t at = 0; at < name.size();) {
    const auto [point, length] = decode_utf8(name, at);
    if (length != 0 && !is_control(point)) {
      text.append(name.substr(at, length));
      at += length;
      continue;
    }
    for (std::size_t i = 0; i < std::max<std::size_t>(length, 1); ++i, ++at) {
      const auto byte = static_cast<unsigned char>(name[at]);
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      text += byte == '\n' ? "\\n" : byte == '\t' ? "\\t" : byte == '\r' ? "\\r" : escaped;
    }
  }
  return text;
}

// Why a student's folder name cannot name their reports and row, or "".
std::string name_problem(std::string_view name) {
  if (!is_utf8(name)) {
    return "the folder's name is not valid UTF-8 (its other bytes are shown as \\xNN): rename "
           "the folder";
  }
  for (std::size_t at = 0; at < name.size(); at += decode_utf8(name, at).second) {
    if (is_control(decode_utf8(name, at).first)) {
      return "the folder's name holds a control character (a newline is shown as \\n): rename "
             "the folder";
    }
  }
  return {};
}

// The names in the open folder `fd`, but . and .., sorted; false when it cannot be read.
bool list_folder(int fd, std::vector<std::string>& names) {
  const int copy = dup(fd);  // closedir closes the descriptor it was given
  DIR* dir = copy >= 0 ? fdopendir(copy) : nullptr;
  if (dir == nullptr) {
    if (copy >= 0) close(copy);
    return false;
  }
  while (const dirent* entry = readdir(dir)) {
    const std::string_view name = entry->d_name;
    if (name != "." && name != "..") names.emplace_back(name);
  }
  closedir(dir);
  std::sort(names.begin(), names.end());
  return true;
}

// One student's folder into a resume key: every entry by name and content (links by their
// text, never followed), read through descriptors like staging does. Returns "" or why the
// walk stopped. The top-level .git is left out: the commit stands for it (a fresh clone of the
// same commit is the same submission).
struct KeyWalk {
  Digest& key;
  std::size_t entries = 0;
  std::uintmax_t bytes = 0;

  std::string add(int folder, const std::string& path, int depth) {
    std::vector<std::string> names;
    if (!list_folder(folder, names)) {
      key.add("unreadable");
      return {};
    }
    for (const std::string& name : names) {
      if (depth == 0 && name == ".git") continue;
      const std::string inner = path.empty() ? name : path + "/" + name;
      if (++entries > kMaxEntries) {
        return "the submission holds more than " + std::to_string(kMaxEntries) +
               " files and folders: hand in the chapters' folders (NN_name/FILE) only";
      }
      if (!is_utf8(name)) {
        return "the name of " + shown(inner) +
               " in the submission is not valid UTF-8: rename it (its other bytes are shown as "
               "\\xNN)";
      }
      key.add(inner);
      struct stat status {};
      if (fstatat(folder, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) != 0) {
        key.add("gone");
      } else if (S_ISDIR(status.st_mode)) {
        if (depth + 1 > kMaxDepth) {
          return shown(inner) + " is nested more than " + std::to_string(kMaxDepth) +
                 " folders deep in the submission: hand in the chapters' folders (NN_name/FILE)";
        }
        const Descriptor inside = open_folder(folder, name);
        if (!inside) {
          key.add("changed");  // swapped while it was read: a changing folder is a new key
          continue;
        }
        key.add("folder");
        if (std::string problem = add(inside.get(), inner, depth + 1); !problem.empty()) {
          return problem;
        }
      } else if (S_ISLNK(status.st_mode)) {
        char target[4096];
        const ssize_t length = readlinkat(folder, name.c_str(), target, sizeof target);
        key.add("link:" + std::string(target, length > 0 ? static_cast<std::size_t>(length) : 0));
      } else if (S_ISREG(status.st_mode) && status.st_nlink == 1 &&
                 static_cast<std::uintmax_t>(status.st_size) <= kMaxKeyedFileBytes &&
                 bytes + static_cast<std::uintmax_t>(status.st_size) <= kMaxKeyedBytes) {
        const UntrustedFile file = read_untrusted(folder, name, kMaxKeyedFileBytes);
        bytes += file.text.size();
        key.add("file:" + std::to_string(static_cast<int>(file.status)));
        key.add(file.text);
      } else {
        // A file staging refuses (too large, a hard link), past the bytes read, or no file: what
        // stat says of it is enough to see that it changed.
        key.add("stat:" + std::to_string(status.st_mode) + ":" + std::to_string(status.st_size) +
                ":" + std::to_string(status.st_ino) + ":" + std::to_string(status.st_nlink) +
                ":" + std::to_string(status.st_mtim.tv_sec) + "." +
                std::to_string(status.st_mtim.tv_nsec));
      }
    }
    return {};
  }
};

// The first line of a small file of .git, read like a submission's files ("" when refused).
std::string git_line(int folder, const std::string& name) {
  const UntrustedFile file = read_untrusted(folder, name, kMaxGitFileBytes);
  if (file.status != UntrustedFile::Status::read) return {};
  std::string line = file.text.substr(0, file.text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

// A commit's id as git writes it: 40 hex digits (SHA-1) or 64 (SHA-256).
bool is_object_id(std::string_view text) {
  return (text.size() == 40 || text.size() == 64) &&
         text.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

// refs/... in the characters git's own branch and tag names use, no part empty or starting with
// a dot (no "..", no climbing out of .git), no ".lock".
bool is_ref_name(std::string_view ref) {
  if (ref.rfind("refs/", 0) != 0 || ref.size() > 255 || ref.back() == '/' ||
      ref.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._/-") !=
          std::string_view::npos) {
    return false;
  }
  for (std::size_t start = 0; start <= ref.size();) {
    const std::size_t end = std::min(ref.find('/', start), ref.size());
    const std::string_view part = ref.substr(start, end - start);
    if (part.empty() || part.front() == '.' ||
        (part.size() >= 5 && part.substr(part.size() - 5) == ".lock")) {
      return false;
    }
    start = end + 1;
  }
  return true;
}

// The first line of the loose ref file .git/REF, each folder on the way opened without
// following a link.
std::string loose_ref(int git, const std::string& ref) {
  Descriptor folder;
  int at = git;
  std::size_t start = 0;
  for (std::size_t slash; (slash = ref.find('/', start)) != std::string::npos; start = slash + 1) {
    folder = open_folder(at, ref.substr(start, slash - start));
    if (!folder) return {};
    at = folder.get();
  }
  return git_line(at, ref.substr(start));
}

// REF's commit in .git/packed-refs ("HEX REF" lines; "#" and "^" lines say other things).
std::string packed_ref(int git, const std::string& ref) {
  const UntrustedFile file = read_untrusted(git, "packed-refs", kMaxGitFileBytes);
  if (file.status != UntrustedFile::Status::read) return {};
  std::istringstream lines(file.text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos && line.substr(space + 1) == ref) return line.substr(0, space);
  }
  return {};
}

// The commit a student's checkout (GitHub Classroom: a clone of their repository) is at, from
// .git/HEAD and the ref it names, or "" when the folder is no checkout or anything looks wrong.
// Read like the rest of the folder (no link followed, bounded) and never by running git: a
// student's repository is untrusted, and its config and hooks can run code.
std::string read_commit(int student) {
  const Descriptor git = open_folder(student, ".git");
  if (!git) return {};
  std::string head = git_line(git.get(), "HEAD");
  for (int hops = 0; hops < 5 && !is_object_id(head); ++hops) {
    if (head.rfind("ref: ", 0) != 0 || !is_ref_name(head.substr(5))) return {};
    const std::string ref = head.substr(5);
    head = loose_ref(git.get(), ref);
    if (head.empty()) head = packed_ref(git.get(), ref);
  }
  return is_object_id(head) ? head : std::string();
}

// A folder of the batch: a student, or why they cannot be graded.
struct Student {
  std::string name;     // as the file system has it (bytes)
  std::string refused;  // "": graded; else why not
};

// Every folder of the batch (and every link, which is refused in its own row); the files beside
// them are no students.
std::vector<Student> list_students(int batch, const fs::path& shown_batch) {
  std::vector<std::string> names;
  if (!list_folder(batch, names)) {
    throw shadelab::Error("cannot list --batch " + shown_batch.string() + ": " +
                          std::strerror(errno));
  }
  std::vector<Student> students;
  for (const std::string& name : names) {
    struct stat status {};
    if (fstatat(batch, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISDIR(status.st_mode)) {
      students.push_back({name, name_problem(name)});
    } else if (S_ISLNK(status.st_mode)) {
      std::string refused = name_problem(name);
      if (refused.empty()) {
        refused = "the student's folder is a symbolic link: put the folder itself in --batch "
                  "(links are never followed)";
      }
      students.push_back({name, refused});
    }
  }
  return students;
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
  for (const Format format : kAllFormats) {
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
  // A signal that ends the grader waits for this write: no temporary file is left behind.
  const WholeWrite whole;
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(getpid());
  std::error_code error;
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.flush();
    if (!out) error = std::make_error_code(std::errc::io_error);
  }
  if (!error) fs::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw shadelab::Error("cannot write " + path.string() + " (" + error.message() +
                          "): check that its folder exists and may be written");
  }
}

int grade_batch(const Paths& paths, const fs::path& self, const BatchRequest& request) {
  // The batch's folder is the instructor's (a link to it is followed); what is in it is not.
  const Descriptor batch(open(request.batch.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!batch) {
    throw shadelab::UsageError("--batch " + request.batch.string() + " is not a folder");
  }
  if (is_inside(request.out, request.batch)) {
    throw shadelab::UsageError("--out " + request.out.string() + " is inside --batch " +
                               request.batch.string() +
                               ": it would be graded as a student next time; put it elsewhere");
  }
  // Reports live where no student's name can reach: OUT/students/NAME/ and OUT/gradebook.csv.
  const fs::path book_file = request.out / "gradebook.csv";
  const fs::path students_dir = request.out / "students";
  std::error_code error;
  if (fs::exists(fs::symlink_status(book_file, error)) && !fs::is_regular_file(book_file, error)) {
    throw shadelab::UsageError(book_file.string() +
                               " is not a file (an older grader's reports of a student named "
                               "gradebook.csv?): move it out of --out and run again");
  }
  std::vector<std::string> chapters = request.chapters;
  if (chapters.empty()) chapters = chapters_with_exercises(paths);
  const std::vector<View> views = views_to_grade(paths, chapters, request.hidden_views);
  fs::create_directories(students_dir);

  // The batch's own temporary folder, removed on every exit (a signal too): the references,
  // rendered once for the class before any student's code runs, private, in a folder that no
  // sandbox is shown; and the child graders' work folders (their $TMPDIR), so that none is left
  // when a child is killed. A solution that cannot render a view stops the run here.
  const TemporaryFolder temporary(
      "shadelab-batch", fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
  const fs::path references = temporary.path() / "references";
  fs::create_directory(references);
  fs::permissions(references, fs::perms::owner_all);
  const ReferenceCounts made = prepare_references(
      paths, views, references, request.reference_cache, request.seconds_per_render,
      request.backend);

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

  const std::vector<Student> students = list_students(batch.get(), request.batch);
  // What became of each student, written by the one worker that takes them.
  struct Outcome {
    std::string note;    // "": graded (the report says how); else why there is no grade
    std::string commit;  // "" when their folder is no git checkout
  };
  std::vector<Outcome> outcomes(students.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> graded{0};
  std::atomic<int> skipped{0};
  std::atomic<int> broken{0};

  // A student who cannot be graded gets a note in their row and, where their name can name a
  // folder, a report that says why (an earlier run's report must never pass for this one's).
  // Never throws: it is what the worker does when anything else did.
  auto fail = [&](std::size_t i, const char* why) noexcept {
    try {
      outcomes[i].note = std::string("not graded: ") + why;
      ++broken;
      std::cerr << "shadelab grade: " + shown(students[i].name) + ": " + why + "\n";
      if (name_problem(students[i].name).empty()) {
        const fs::path folder = students_dir / students[i].name;
        write_no_grade(folder, why);
        std::error_code ignored;
        fs::remove(folder / "grading-key.txt", ignored);
      }
    } catch (...) {
      // The note is what the gradebook shows; a report that could not be written changes
      // nothing there.
    }
  };

  auto grade_student = [&](std::size_t i) {
    const Student& student = students[i];
    if (!student.refused.empty()) return fail(i, student.refused.c_str());
    const Descriptor folder_fd = open_folder(batch.get(), student.name);
    if (!folder_fd) {
      return fail(i, "the student's folder could not be opened: it is gone, or is no folder "
                     "now (links are never followed)");
    }
    outcomes[i].commit = read_commit(folder_fd.get());
    Digest key;
    key.add(against.hex());
    key.add("commit:" + outcomes[i].commit);
    if (std::string problem = KeyWalk{key}.add(folder_fd.get(), "", 0); !problem.empty()) {
      return fail(i, problem.c_str());
    }
    const fs::path folder = students_dir / student.name;
    const fs::path key_file = folder / "grading-key.txt";
    if (fs::exists(folder / "report.json") && fs::exists(key_file) &&
        read_text(key_file) == key.hex() + "\n") {
      ++skipped;
      return;
    }
    std::vector<std::string> argv = {self.string(),
                                     "--submission",
                                     (request.batch / student.name).string(),
                                     "--out",
                                     folder.string(),
                                     "--references",
                                     references.string()};
    argv.insert(argv.end(), request.passthrough.begin(), request.passthrough.end());
    shadelab::ProcessLimits limits;
    limits.seconds = 1800.0;
    limits.environment = {"TMPDIR=" + temporary.path().string()};
    stop_here_if_stopping();
    const shadelab::ProcessResult run = shadelab::run_process(argv, limits);
    // A child ended by the signal that ends this grader is no verdict on the student.
    stop_here_if_stopping();
    if (run.exit_code != 0 && run.exit_code != 1) {
      const std::string why = "the grader " + run.describe(limits.seconds) + ": " + run.output;
      return fail(i, why.c_str());
    }
    write_atomically(key_file, key.hex() + "\n");
    ++graded;
  };

  // One student's trouble of any kind stays in their row: no exception leaves a worker.
  auto worker = [&]() noexcept {
    for (std::size_t i; (i = next++) < students.size();) {
      try {
        grade_student(i);
      } catch (const std::exception& problem) {
        fail(i, problem.what());
      } catch (...) {
        fail(i, "an unknown error");
      }
    }
  };
  std::vector<std::thread> pool;
  const auto jobs = static_cast<std::size_t>(std::max(1, request.jobs));
  for (std::size_t j = 0; j < std::min(jobs, std::max<std::size_t>(1, students.size())); ++j) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads than asked for: those there are take every student
    }
  }
  if (pool.empty()) worker();
  for (std::thread& thread : pool) thread.join();

  std::string book = csv_field("student") + ",score,max_score";
  for (const std::string& chapter : chapters) book += "," + csv_field(chapter);
  book += ",note,commit\n";
  for (std::size_t i = 0; i < students.size(); ++i) {
    std::string line = csv_field(shown(students[i].name));
    std::string note = outcomes[i].note;
    std::map<std::string, double> scores;
    double score = 0.0;
    if (note.empty()) {
      try {
        const nlohmann::json report =
            shadelab::parse_json(read_text(students_dir / students[i].name / "report.json"));
        score = report.at("score").get<double>();
        for (const auto& chapter : report.at("chapters")) {
          scores[chapter.at("chapter").get<std::string>()] = chapter.at("score").get<double>();
        }
        if (report.contains("error")) note = "not graded: " + report["error"].get<std::string>();
      } catch (const std::exception&) {
        note = "no report";
      }
    }
    line += "," + score_text(score) + "," + std::to_string(chapters.size());
    for (const std::string& chapter : chapters) {
      line += "," + score_text(scores.count(chapter) != 0 ? scores[chapter] : 0.0);
    }
    line += "," + csv_field(shown(note.substr(0, note.find('\n'))));
    line += "," + csv_field(outcomes[i].commit) + "\n";
    book += line;
  }
  write_atomically(book_file, book);
  std::cout << "graded " << graded << ", up to date " << skipped;
  if (broken > 0) std::cout << ", could not grade " << broken;
  std::cout << "; gradebook: " << book_file.string() << "\n";
  std::cout << "references: " << made.rendered << " rendered, " << made.from_cache
            << " from the cache\n";
  return broken > 0 ? shadelab::kExitFailure : shadelab::kExitSuccess;
}

}  // namespace grader
