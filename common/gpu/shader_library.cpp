#include "common/gpu/shader_library.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>
#include <utility>

#include "common/core/error.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::vector<fs::file_time_type> stamps_of(const std::vector<fs::path>& files) {
  std::vector<fs::file_time_type> stamps;
  for (const fs::path& file : files) {
    std::error_code error;
    stamps.push_back(fs::last_write_time(file, error));  // a missing file reads as "changed"
  }
  return stamps;
}

// The chapter's number, from its folder name "NN_name"; -1 for a folder without one.
int chapter_number(const fs::path& dir) {
  const std::string name = dir.filename().string();
  if (name.size() < 3 || !std::isdigit(static_cast<unsigned char>(name[0])) ||
      !std::isdigit(static_cast<unsigned char>(name[1])) || name[2] != '_') {
    return -1;
  }
  return std::stoi(name.substr(0, 2));
}

bool same_spec(const ProgramSpec& a, const ProgramSpec& b) {
  return a.vertex == b.vertex && a.fragment == b.fragment && a.defines == b.defines;
}

}  // namespace

ShaderLibrary::ShaderLibrary(fs::path chapter_dir, fs::path chapters_dir, fs::path override_dir)
    : chapter_dir_(std::move(chapter_dir)),
      chapters_dir_(std::move(chapters_dir)),
      override_dir_(std::move(override_dir)) {}

fs::path ShaderLibrary::find(const std::string& name) const {
  const fs::path path = name.find('/') != std::string::npos ? chapters_dir_ / name
                                                            : chapter_dir_ / name;
  // The --shaders folder replaces this chapter's files, however the program names them.
  if (!override_dir_.empty() && fs::exists(override_dir_ / path.filename()) &&
      fs::weakly_canonical(path.parent_path()) == fs::weakly_canonical(chapter_dir_)) {
    return override_dir_ / path.filename();
  }
  return path;
}

IncludeRules ShaderLibrary::include_rules() const {
  IncludeRules rules;
  rules.search_dirs = {chapter_dir_, chapters_dir_, SHADELAB_COMMON_SHADERS_DIR};
  rules.preferred_dir = override_dir_;
  rules.replaced_dir = chapter_dir_;
  // A chapter builds on the ones before it and never knows a later one: its shaders (and a
  // student's replacements for them) may include this chapter, earlier chapters and the common
  // shaders, nothing else.
  rules.allowed_roots = {chapter_dir_, SHADELAB_COMMON_SHADERS_DIR};
  if (!override_dir_.empty()) rules.allowed_roots.push_back(override_dir_);
  const int own = chapter_number(chapter_dir_);
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(chapters_dir_, error)) {
    const int number = chapter_number(entry.path());
    if (number >= 0 && number < own && entry.is_directory()) {
      rules.allowed_roots.push_back(entry.path());
    }
  }
  return rules;
}

namespace {

// Defines for every program, from SHADELAB_SHADER_DEFINES ("NAME VALUE" entries separated by
// ';'): a debugging knob. The test that proves no clamp hides a NaN sets
// "clamp(x, low, high) (x)", so that saturate() passes its argument through.
std::vector<std::string> defines_from_environment() {
  std::vector<std::string> defines;
  if (const char* text = std::getenv("SHADELAB_SHADER_DEFINES")) {
    std::string entry;
    for (const char* c = text;; ++c) {
      if (*c == ';' || *c == '\0') {
        if (!entry.empty()) defines.push_back(entry);
        entry.clear();
        if (*c == '\0') break;
      } else {
        entry += *c;
      }
    }
  }
  return defines;
}

}  // namespace

void ShaderLibrary::build(Entry& entry) const {
  const IncludeRules rules = include_rules();
  std::vector<std::string> defines = common_defines_;
  defines.insert(defines.end(), entry.spec.defines.begin(), entry.spec.defines.end());
  static const std::vector<std::string> extra = defines_from_environment();
  defines.insert(defines.end(), extra.begin(), extra.end());
  const ShaderSource vertex = load_shader_source(rules, find(entry.spec.vertex), defines);
  const ShaderSource fragment = load_shader_source(rules, find(entry.spec.fragment), defines);
  entry.program = ShaderProgram(vertex, fragment);
  entry.files = vertex.files;
  entry.files.insert(entry.files.end(), fragment.files.begin(), fragment.files.end());
  entry.stamps = stamps_of(entry.files);
}

const ShaderProgram& ShaderLibrary::program(const ProgramSpec& spec) {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return same_spec(e.spec, spec); });
  if (it != entries_.end()) return it->program;
  Entry entry{spec, {}, {}, {}};
  build(entry);
  entries_.push_back(std::move(entry));
  return entries_.back().program;
}

bool ShaderLibrary::reload_changed() {
  bool changed = false;
  for (Entry& entry : entries_) {
    if (stamps_of(entry.files) == entry.stamps) continue;
    Entry rebuilt{entry.spec, {}, entry.files, stamps_of(entry.files)};
    try {
      build(rebuilt);
      entry = std::move(rebuilt);
      error_.clear();
      changed = true;
    } catch (const Error& failure) {
      // Keep drawing with the last good program; remember the stamps so we retry on next save.
      entry.stamps = rebuilt.stamps;
      error_ = failure.what();
    }
  }
  return changed;
}

}  // namespace shadelab
