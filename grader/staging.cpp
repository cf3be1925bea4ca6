#include "staging.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "common/core/error.hpp"
#include "common/core/pattern.hpp"
#include "common/scene/obj_loader.hpp"
#include "common/scene/view.hpp"

namespace grader {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxFileBytes = 1U << 20;
// A model's material library, and each texture it names: real models' .mtl files are a few
// KiB, their textures a few MiB.
constexpr std::size_t kMaxLibraryBytes = 1U << 20;
constexpr std::uintmax_t kMaxModelTextureBytes = 64U << 20;

// The number NN of a folder named NN_name, or -1.
int chapter_number(const std::string& name) {
  static const shadelab::Pattern pattern(R"(^(\d\d)_\w+$)");
  const auto match = pattern.match(name);
  return match ? std::stoi((*match)[1]) : -1;
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISBLK(mode) || S_ISCHR(mode)) return "a device";
  return "not a file";
}

// Why the folder `name` of `at` (shown to the student as `shown`) did not open.
std::string folder_problem(int at, const std::string& name, const fs::path& shown, int error) {
  struct stat status {};
  if (fstatat(at, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) == 0) {
    if (S_ISLNK(status.st_mode)) {
      return "the submission's folder " + shown.string() +
             " is a symbolic link: hand in the files themselves (links are never followed)";
    }
    if (!S_ISDIR(status.st_mode)) {
      return "the submission's folder " + shown.string() + " is not a folder (" +
             kind_of(status.st_mode) + "): hand in a folder of that name holding the files";
    }
  }
  return "cannot open the submission's folder " + shown.string() + " (" + std::strerror(error) +
         "): check that the grader may read it";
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

Descriptor::Descriptor(Descriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

Descriptor& Descriptor::operator=(Descriptor&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

Descriptor::~Descriptor() {
  if (fd_ >= 0) close(fd_);
}

Descriptor open_folder(int at, const std::string& name) {
  return Descriptor(openat(at, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
}

UntrustedFile read_untrusted(int folder, const std::string& name, std::size_t max_bytes) {
  UntrustedFile file;
  // What the name is now, so that a FIFO or a device is never opened at all (opening some
  // devices does something); the descriptor's own fstat below is what decides.
  struct stat status {};
  if (fstatat(folder, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) != 0) {
    file.status = errno == ENOENT ? UntrustedFile::Status::missing
                                  : UntrustedFile::Status::unreadable;
    file.error = errno;
    return file;
  }
  auto refuse = [&](UntrustedFile::Status why) {
    file.status = why;
    file.error = errno;
    if (why == UntrustedFile::Status::not_regular) file.kind = kind_of(status.st_mode);
    return file;
  };
  if (S_ISLNK(status.st_mode)) return refuse(UntrustedFile::Status::link);
  if (!S_ISREG(status.st_mode)) return refuse(UntrustedFile::Status::not_regular);
  // Swapped since: O_NOFOLLOW refuses a link (ELOOP), O_NONBLOCK keeps a FIFO from blocking.
  const Descriptor fd(
      openat(folder, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (!fd) {
    if (errno == ELOOP) return refuse(UntrustedFile::Status::link);
    return refuse(errno == ENOENT ? UntrustedFile::Status::missing
                                  : UntrustedFile::Status::unreadable);
  }
  if (fstat(fd.get(), &status) != 0) return refuse(UntrustedFile::Status::unreadable);
  if (!S_ISREG(status.st_mode)) return refuse(UntrustedFile::Status::not_regular);
  // A hard link reaches a file the student never had (a solution, /etc/shadow) through a
  // name in their folder: the grader would read it with its own rights.
  if (status.st_nlink > 1) return refuse(UntrustedFile::Status::hard_link);
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes) {
    return refuse(UntrustedFile::Status::too_large);
  }
  // Read to the end or past the bound: a file that grows while it is read is too large too.
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t got = read(fd.get(), buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return refuse(UntrustedFile::Status::unreadable);
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > max_bytes) return refuse(UntrustedFile::Status::too_large);
  }
  file.status = UntrustedFile::Status::read;
  file.text = std::move(text);
  return file;
}

std::string stage_exercise(const std::string& chapter, const std::vector<std::string>& files,
                           const fs::path& from, const fs::path& to) {
  // The submission's folder, then the chapter's folder inside it, then each file inside that:
  // no link is followed on the part of the path that the student controls.
  const fs::path root = from.parent_path();
  const Descriptor submission = open_folder(AT_FDCWD, root.string());
  if (!submission) return folder_problem(AT_FDCWD, root.string(), root, errno);
  const Descriptor folder = open_folder(submission.get(), from.filename().string());
  if (!folder && errno != ENOENT) {
    return folder_problem(submission.get(), from.filename().string(), from, errno);
  }
  std::string missing;
  for (const std::string& file : files) {
    const fs::path path = from / file;
    const UntrustedFile taken = folder ? read_untrusted(folder.get(), file, kMaxFileBytes)
                                       : UntrustedFile{};
    switch (taken.status) {
      case UntrustedFile::Status::read: break;
      case UntrustedFile::Status::missing:
        missing += (missing.empty() ? "" : ", ") + path.string();
        continue;
      case UntrustedFile::Status::link:
        return path.string() + " is a symbolic link: hand in the file itself (links are never "
                               "followed)";
      // A FIFO would block the reader, a device or a folder is no source file: none is opened.
      case UntrustedFile::Status::not_regular:
        return path.string() + " is not a regular file (" + taken.kind +
               "): hand in the file itself";
      case UntrustedFile::Status::hard_link:
        return path.string() + " is a hard link to another file: hand in a file of your own";
      case UntrustedFile::Status::too_large:
        return path.string() + " is larger than 1 MiB: that is not an exercise file";
      case UntrustedFile::Status::unreadable:
        return path.string() + " cannot be read (" + std::strerror(taken.error) +
               "): hand in a file that its owner may read";
    }
    const bool is_cpp = path.extension() == ".cpp" || path.extension() == ".hpp";
    if (std::string problem = check_includes(taken.text, path, chapter_number(chapter), is_cpp);
        !problem.empty()) {
      return problem;
    }
    // What was read and checked is what is graded: the copy is written from those bytes.
    std::ofstream out(to / file, std::ios::binary);
    out << taken.text;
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
  static const shadelab::Pattern lesson(R"(^lib(\d\d_\w+)_library\.a$)");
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

namespace {

// A line without its end (\r\n or \n) and without the blanks tinyobjloader skips before it.
std::string statement_of(const std::string& line) {
  std::string text = line;
  if (!text.empty() && text.back() == '\r') text.pop_back();
  return text.substr(std::min(text.size(), text.find_first_not_of(" \t")));
}

bool starts_statement(const std::string& text, const std::string& keyword) {
  return text.size() > keyword.size() && text.compare(0, keyword.size(), keyword) == 0 &&
         (text[keyword.size()] == ' ' || text[keyword.size()] == '\t');
}

// The file names of an mtllib statement's rest, split as tinyobjloader splits them: at spaces,
// a backslash keeping the character after it ("my\ file.mtl").
std::vector<std::string> library_names(const std::string& rest) {
  std::vector<std::string> names(1);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '\\' && i + 1 < rest.size()) {
      names.back() += rest[++i];
    } else if (rest[i] == ' ') {
      if (!names.back().empty()) names.emplace_back();
    } else {
      names.back() += rest[i];
    }
  }
  if (names.back().empty()) names.pop_back();
  return names;
}

// Why `name`, relative to the model's folder `folder`, is no file a sandbox may get ("" when it
// is one, `file` then its path): an absolute path or ".." reaches the chapters' files and
// goldens or the instructor's, and so does a link on the way.
std::string outside_problem(const fs::path& folder, const fs::path& name, fs::path& file) {
  if (name.empty()) return "names no file";
  if (name.is_absolute()) return "is an absolute path";
  for (const fs::path& part : name) {
    if (part == "..") return "leaves the model's folder (\"..\")";
  }
  file = folder;
  for (const fs::path& part : name) {
    file /= part;
    if (fs::is_symlink(file)) return "goes through a link (" + file.string() + ")";
  }
  std::error_code error;
  if (!fs::exists(file, error)) return "is not there";
  if (!fs::is_regular_file(file, error)) return "is not a regular file";
  return {};
}

}  // namespace

StagedModel stage_model_materials(const fs::path& obj, const std::string& prefix,
                                  const std::string& shown) {
  const fs::path folder = obj.parent_path();
  const std::string rule =
      ": a model's .mtl and textures must be files in the model's folder or below it, named "
      "relative to it";
  StagedModel staged;
  std::map<fs::path, std::string> library_of;
  std::map<fs::path, std::string> texture_of;
  std::uintmax_t texture_bytes = 0;
  // One .mtl: checked, read within its bound, its texture lines renamed; its staged name.
  const auto stage_library = [&](const fs::path& file) -> std::string {
    if (const auto found = library_of.find(file); found != library_of.end()) return found->second;
    const Descriptor parent = open_folder(AT_FDCWD, file.parent_path().string());
    const UntrustedFile taken =
        parent ? read_untrusted(parent.get(), file.filename().string(), kMaxLibraryBytes)
               : UntrustedFile{UntrustedFile::Status::unreadable, {}, {}, errno};
    if (taken.status == UntrustedFile::Status::too_large) {
      throw shadelab::UsageError(shown + ": " + file.string() + " is larger than 1 MiB, which " +
                                 "no material library needs: remove what is not materials");
    }
    if (taken.status != UntrustedFile::Status::read) {
      throw shadelab::UsageError(shown + ": " + file.string() + " cannot be read as a file of " +
                                 "its own (a link, a hard link, not a regular file, or " +
                                 std::strerror(taken.error) + ")" + rule);
    }
    std::istringstream lines(taken.text);
    std::string text;
    std::size_t materials = 0;
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      const std::string where = file.string() + ":" + std::to_string(number) + ": ";
      if (starts_statement(statement_of(line), "newmtl") &&
          ++materials > shadelab::kMaxObjMaterials) {
        throw shadelab::UsageError(
            shown + ": " + where + "more than " + std::to_string(shadelab::kMaxObjMaterials) +
            " materials (newmtl): a scene takes that many objects at most; merge materials");
      }
      const std::optional<shadelab::MtlTextureStatement> texture =
          shadelab::mtl_texture_statement(line);
      if (texture && !texture->name.empty() && !texture->read) {
        text += "# " + texture->keyword + ": no chapter reads it, not staged\n";
        continue;
      }
      if (!texture || texture->name.empty()) {
        text += line + "\n";
        continue;
      }
      const fs::path name = shadelab::mtl_texture_name(texture->name);
      const std::string named = where + texture->keyword + " '" + texture->name + "' ";
      fs::path real;
      if (const std::string problem = outside_problem(folder, name, real); !problem.empty()) {
        throw shadelab::UsageError(shown + ": " + named + problem + rule);
      }
      if (!shadelab::is_image_file_name(real.string())) {
        throw shadelab::UsageError(shown + ": " + named + "is not a PNG, JPEG, TGA or BMP file" +
                                   rule);
      }
      if (fs::exists(fs::path(real).replace_extension(".json"))) {
        throw shadelab::UsageError(shown + ": " + named + "is the golden image of a view" + rule);
      }
      real = fs::weakly_canonical(real);
      auto [entry, added] = texture_of.try_emplace(real);
      if (added) {
        const std::uintmax_t bytes = fs::file_size(real);
        if (bytes > kMaxModelTextureBytes || (texture_bytes += bytes) > 4 * kMaxModelTextureBytes) {
          throw shadelab::UsageError(shown + ": " + named + "is larger than 64 MiB, or the " +
                                     "model's textures together than 256 MiB: scale them down");
        }
        entry->second =
            prefix + "_t" + std::to_string(staged.textures.size()) + real.extension().string();
        staged.textures.emplace_back(real, entry->second);
      }
      text += line.substr(0, texture->name_at) + entry->second + "\n";
    }
    const std::string name = prefix + "_m" + std::to_string(staged.libraries.size()) + ".mtl";
    staged.libraries.emplace_back(name, std::move(text));
    library_of.emplace(file, name);
    return name;
  };

  std::ifstream in(obj, std::ios::binary);
  std::string text;
  int number = 0;
  bool names_library = false;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string statement = statement_of(line);
    if (!starts_statement(statement, "mtllib")) {
      text += line + "\n";
      continue;
    }
    names_library = true;
    // tinyobjloader reads the first of the names that opens.
    const std::string where = obj.string() + ":" + std::to_string(number) + ": mtllib ";
    std::string chosen;
    for (const std::string& name : library_names(statement.substr(7))) {
      fs::path file;
      const std::string problem = outside_problem(folder, name, file);
      if (problem == "is not there") continue;
      if (!problem.empty()) {
        throw shadelab::UsageError(shown + ": " + where + "'" + name + "' " + problem + rule);
      }
      if (file.extension() != ".mtl") {
        throw shadelab::UsageError(shown + ": " + where + "'" + name + "' is not an .mtl file" +
                                   rule);
      }
      chosen = stage_library(fs::weakly_canonical(file));
      break;
    }
    if (chosen.empty()) {
      throw shadelab::UsageError(shown + ": " + where + "names no .mtl file that is there (" +
                                 statement.substr(7) + ")" + rule);
    }
    text += "mtllib " + chosen + "\n";
  }
  if (names_library) staged.obj = std::move(text);
  return staged;
}

void check_hidden_views(const fs::path& folder, const std::vector<std::string>& known_chapters) {
  const std::string usage =
      " (--views wants a folder of NN_name/ folders, one per chapter with an exercise, holding "
      "view files NAME.json and the image files their maps name)";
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
      // A view's own textures lie beside it (a view may name no file outside its folder).
      const bool texture = shadelab::is_image_file_name(view.path().filename().string());
      if (!view.is_regular_file() || (view.path().extension() != ".json" && !texture)) {
        throw shadelab::UsageError("--views: " + view.path().string() + " is not a view file" +
                                   usage);
      }
    }
  }
}

}  // namespace grader
