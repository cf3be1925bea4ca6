// Taking a submission in: what a student hands in is untrusted bytes, names and links. Staging
// copies exactly the chapter's exercise files into the grader's own folder, refusing links,
// oversized files and includes that reach outside what a student may use, each with a message
// that names the file, the line and what to do.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "grading.hpp"

namespace grader {

// The files a student writes for a chapter: what its exercise/ folder holds, minus its README.
std::vector<std::string> exercise_files(const Paths& paths, const std::string& chapter);

// The chapter and those before it (NN_name folders of chapters/, in order): what a chapter's
// programs, and so a student's files for it, may use.
std::vector<std::string> chapters_up_to(const Paths& paths, const std::string& chapter);

// A file descriptor, closed when it goes.
class Descriptor {
 public:
  Descriptor() = default;
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(Descriptor&& other) noexcept;
  Descriptor& operator=(Descriptor&& other) noexcept;
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor();
  [[nodiscard]] int get() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Opens the folder `name` of the open folder `at` (AT_FDCWD: `name` is a path), never through a
// link as its last part; false (errno set) when it cannot. A student may change their folder
// while it is read: what is opened this way is what is read, whatever the name means later.
Descriptor open_folder(int at, const std::string& name);

// A file of a student's folder, read through one descriptor: opened in its folder without
// following a link and without blocking (a FIFO), checked with fstat (a regular file, no other
// name, at most `max_bytes`), read up to that bound.
struct UntrustedFile {
  enum class Status { read, missing, link, not_regular, hard_link, too_large, unreadable };
  Status status = Status::missing;
  std::string kind;  // not_regular: "a folder", "a FIFO", "a socket", "a device"
  std::string text;  // read: its bytes
  int error = 0;     // unreadable: the errno
};
UntrustedFile read_untrusted(int folder, const std::string& name, std::size_t max_bytes);

// Copies `files` from `from` (the student's NN_name folder) into `to`. Returns "" or why the
// chapter cannot be graded: a missing file, a symbolic or hard link, a file over 1 MiB, an
// include by absolute path or of a later chapter (C++: also any ".."), reported as FILE:LINE.
// The submission's folder, `from` and each file are opened without following a link and read
// through those descriptors, so a file swapped for a link after its check is never followed.
std::string stage_exercise(const std::string& chapter, const std::vector<std::string>& files,
                           const std::filesystem::path& from, const std::filesystem::path& to);

// What a compile of `chapter`'s exercise needs from the main build `binary_dir`: the exported
// target files, the framework's libraries and generated headers, the lesson libraries of the
// `earlier` chapters only (never the graded chapter's own compiled solution), and the objects
// of what the student does not write (main.cpp, the given lesson files) of `chapter` and the
// earlier chapters.
std::vector<std::filesystem::path> exported_build_files(const std::filesystem::path& binary_dir,
                                                        const std::vector<std::string>& earlier,
                                                        const std::string& chapter);

// An OBJ model's material libraries (its mtllib lines) and the textures they name, as a render
// sandbox gets them: every name checked as a view's textures are (relative to the model's
// folder, no "..", no link on the way, a regular file there; a texture an image file and no
// golden, X.png beside X.json), the .mtl read within 1 MiB and at most kMaxObjMaterials
// newmtl, each texture at most 64 MiB. The grader rewrites the copies rather than telling the
// program where the files went: the OBJ's mtllib lines name the staged libraries, and each
// library's texture lines the staged textures, so what the program reads in the sandbox names
// exactly the files that were checked and copied, and nothing else (texture lines of keywords
// no chapter reads, map_Ka or refl, are blanked rather than staged). The rest of each line, and
// every other line, is kept as it was: outside a sandbox the solution reads the originals and
// must see the same materials.
struct StagedModel {
  std::string obj;  // the OBJ with its mtllib lines rewritten; empty when it names no library
  std::vector<std::pair<std::string, std::string>> libraries;  // staged name, rewritten text
  std::vector<std::pair<std::filesystem::path, std::string>> textures;  // real file, staged name
};

// `prefix` starts each staged name (3_0 gives 3_0_m0.mtl and 3_0_t0.png, beside 3_0.obj); `shown`
// says in a message where the model comes from (the view and its key). Throws
// shadelab::UsageError naming the file and line of the first name or bound that is refused.
StagedModel stage_model_materials(const std::filesystem::path& obj, const std::string& prefix,
                                  const std::string& shown);

// Throws shadelab::UsageError unless `folder` exists and holds only NN_name/ folders of chapters
// with an exercise, each holding only .json views.
void check_hidden_views(const std::filesystem::path& folder,
                        const std::vector<std::string>& known_chapters);

}  // namespace grader
