#include "staging.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/pattern.hpp"

namespace grader {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxFileBytes = 1U << 20;

// The number NN of a folder named NN_name, or -1.
int chapter_number(const std::string& name) {
  static const shadelab::Pattern pattern(R"(^(\d\d)_\w+$)");
  const auto match = pattern.match(name);
  return match ? std::stoi((*match)[1]) : -1;
}

std::string kind_of(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block:
    case fs::file_type::character: return "a device";
    default: return "not a file";
  }
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Checks every #include of a staged file; returns "" or the first problem as FILE:LINE: ....
std::string check_includes(const std::string& text, const fs::path& shown, int own_number,
                           bool is_cpp) {
  static const shadelab::Pattern include(R"(^\s*#\s*include\s*[<"]([^">]*)[">])");
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const auto match = include.search(line);
    if (!match) continue;
    const fs::path name = (*match)[1];
    const std::string where = shown.string() + ":" + std::to_string(number) + ": #include \"" +
                              name.string() + "\" ";
    if (name.is_absolute()) {
      return where + "names an absolute path: include your own files, the framework's and the "
                     "earlier chapters' by their names in the tutorial";
    }
    if (is_cpp && std::find(name.begin(), name.end(), "..") != name.end()) {
      return where + "climbs out with \"..\": include files by their names in the tutorial "
                     "(\"common/...\", \"NN_chapter/...\", or your own file's name)";
    }
    if (const int other = chapter_number(name.begin()->string()); other > own_number) {
      return where + "names a later chapter: a chapter builds only on itself and the chapters "
                     "before it";
    }
  }
  return {};
}

}  // namespace

std::vector<std::string> exercise_files(const Paths& paths, const std::string& chapter) {
  std::vector<std::string> files;
  for (const auto& entry :
       fs::directory_iterator(paths.source_dir / "chapters" / chapter / "exercise")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != "README.md") files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> chapters_up_to(const Paths& paths, const std::string& chapter) {
  const int own = chapter_number(chapter);
  std::vector<std::string> chapters;
  for (const auto& entry : fs::directory_iterator(paths.source_dir / "chapters")) {
    const std::string name = entry.path().filename().string();
    const int number = chapter_number(name);
    if (entry.is_directory() && number >= 0 && number <= own) chapters.push_back(name);
  }
  std::sort(chapters.begin(), chapters.end());
  return chapters;
}

std::string stage_exercise(const std::string& chapter, const std::vector<std::string>& files,
                           const fs::path& from, const fs::path& to) {
  std::error_code error;
  if (fs::is_symlink(fs::symlink_status(from, error))) {
    return "the submission's folder " + from.string() +
           " is a symbolic link: hand in the files themselves (links are never followed)";
  }
  std::string missing;
  for (const std::string& file : files) {
    const fs::path path = from / file;
    const fs::file_status status = fs::symlink_status(path, error);
    if (fs::is_symlink(status)) {
      return path.string() + " is a symbolic link: hand in the file itself (links are never "
                             "followed)";
    }
    if (!fs::exists(status)) {
      missing += (missing.empty() ? "" : ", ") + path.string();
      continue;
    }
    // A FIFO would block the reader, a device or a folder is no source file: none is opened.
    if (!fs::is_regular_file(status)) {
      return path.string() + " is not a regular file (" + kind_of(status) +
             "): hand in the file itself";
    }
    // A hard link reaches a file the student never had (a solution, /etc/shadow) through a
    // name in their folder: the grader would read it with its own rights.
    if (fs::hard_link_count(path, error) > 1) {
      return path.string() + " is a hard link to another file: hand in a file of your own";
    }
    if (fs::file_size(path, error) > kMaxFileBytes) {
      return path.string() + " is larger than 1 MiB: that is not an exercise file";
    }
    const std::string text = read_bytes(path);
    const bool is_cpp = path.extension() == ".cpp" || path.extension() == ".hpp";
    if (std::string problem = check_includes(text, path, chapter_number(chapter), is_cpp);
        !problem.empty()) {
      return problem;
    }
    std::ofstream out(to / file, std::ios::binary);
    out << text;
    if (!out) throw shadelab::Error("cannot copy " + path.string() + " to " + to.string());
  }
  if (!missing.empty()) return "missing from the submission: " + missing;
  return {};
}

std::vector<fs::path> exported_build_files(const fs::path& binary_dir,
                                           const std::vector<std::string>& earlier,
                                           const std::string& chapter) {
  const fs::path targets = binary_dir / "shadelab-targets.cmake";
  std::vector<fs::path> files = {targets, binary_dir / "shadelab-exercises.cmake"};
  const std::string text = read_bytes(targets);
  static const shadelab::Pattern location(R"re(IMPORTED_LOCATION\w* "([^"]+)")re");
  static const shadelab::Pattern objects(R"re(IMPORTED_OBJECTS\w* "([^"]+)")re");
  static const shadelab::Pattern includes(R"re(INTERFACE_INCLUDE_DIRECTORIES "([^"]+)")re");
  static const shadelab::Pattern lesson(R"(^liblesson_(\d\d_\w+)\.a$)");
  const std::string binary = binary_dir.string();
  const fs::path chapters = binary_dir / "chapters";
  auto listed = [&](const std::string& name) {
    return std::find(earlier.begin(), earlier.end(), name) != earlier.end();
  };
  auto keep = [&](const fs::path& path) {
    if (path.string().rfind(binary, 0) != 0 || !fs::exists(path)) return;
    if (std::find(files.begin(), files.end(), path) == files.end()) files.push_back(path);
  };
  for (const auto& found : location.search_all(text)) {
    const auto match = lesson.match(fs::path(found[1]).filename().string());
    if (match && !listed((*match)[1])) continue;  // not an earlier chapter's: answers in it
    keep(found[1]);
  }
  for (const auto& found : objects.search_all(text)) {
    std::istringstream list(found[1]);
    for (std::string object; std::getline(list, object, ';');) {
      // binary/chapters/NN_name/CMakeFiles/TARGET.dir/FILE.o: only this chapter's and earlier.
      const fs::path relative = fs::path(object).lexically_relative(chapters);
      const std::string owner = relative.empty() ? "" : relative.begin()->string();
      if (owner == chapter || listed(owner)) keep(fs::path(object).lexically_normal());
    }
  }
  for (const auto& found : includes.search_all(text)) {
    std::istringstream list(found[1]);
    for (std::string dir; std::getline(list, dir, ';');) keep(dir);
  }
  return files;
}

void check_hidden_views(const fs::path& folder, const std::vector<std::string>& known_chapters) {
  const std::string usage =
      " (--views wants a folder of NN_name/ folders, one per chapter with an exercise, holding "
      "view files NAME.json)";
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw shadelab::UsageError("--views " + folder.string() + " is not a folder" + usage);
  }
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || std::find(known_chapters.begin(), known_chapters.end(), name) ==
                                     known_chapters.end()) {
      throw shadelab::UsageError("--views: " + entry.path().string() +
                                 " is not a chapter's folder" + usage);
    }
    for (const auto& view : fs::directory_iterator(entry.path())) {
      if (!view.is_regular_file() || view.path().extension() != ".json") {
        throw shadelab::UsageError("--views: " + view.path().string() + " is not a view file" +
                                   usage);
      }
    }
  }
}

}  // namespace grader
