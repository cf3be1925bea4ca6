#include "reference_cache.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <utility>
#include <vector>

#include "cleanup.hpp"
#include "common/core/error.hpp"

namespace fs = std::filesystem;

namespace grader {

namespace {

// A folder a killed grader left half-written is removed once it is this old: long enough that
// no grader still writing it (one entry is two small files) can lose it.
constexpr auto kAbandonedAfter = std::chrono::hours(1);

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? std::string() : std::string(value);
}

}  // namespace

fs::path default_reference_cache() {
  const std::string chosen = environment("SHADELAB_REFERENCE_CACHE");
  if (chosen == "off") return {};
  if (!chosen.empty()) return fs::absolute(chosen);
  // The XDG Base Directory Specification: a relative $XDG_CACHE_HOME is invalid and ignored.
  const std::string xdg = environment("XDG_CACHE_HOME");
  if (!xdg.empty() && fs::path(xdg).is_absolute()) return fs::path(xdg) / "shadelab/references";
  const std::string home = environment("HOME");
  if (!home.empty()) return fs::path(home) / ".cache/shadelab/references";
  return {};
}

ReferenceCache::ReferenceCache(fs::path root) : root_(std::move(root)) {
  std::error_code error;
  if (!fs::exists(fs::symlink_status(root_, error))) {
    fs::create_directories(root_.parent_path(), error);
    if (fs::create_directory(root_, error)) fs::permissions(root_, fs::perms::owner_all, error);
  }
  // lstat: a link, even to a good folder, could be turned elsewhere later by whoever owns it.
  struct stat status {};
  const bool ours = ::lstat(root_.c_str(), &status) == 0 && S_ISDIR(status.st_mode) &&
                    status.st_uid == ::geteuid() && (status.st_mode & (S_IWGRP | S_IWOTH)) == 0;
  if (!ours) {
    throw shadelab::Error(
        "the reference cache " + root_.string() +
        " is not a folder of this user's that only this user can write to (another account "
        "could plant reference images there): remove it, or name another with "
        "--reference-cache DIR or SHADELAB_REFERENCE_CACHE, or grade with --no-reference-cache");
  }
}

std::optional<fs::path> ReferenceCache::find(const std::string& tree, const std::string& chapter,
                                             const std::string& view_key) const {
  const fs::path entry = root_ / tree / chapter / view_key / "image";
  std::error_code error;
  if (fs::is_regular_file(entry.string() + ".pfm", error)) return entry;
  return std::nullopt;
}

void ReferenceCache::store(const std::string& tree, const std::string& chapter,
                           const std::string& view_key, const fs::path& without_extension) const {
  std::string pattern = (root_ / ".incoming-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw shadelab::Error("cannot write into the reference cache " + root_.string() +
                          " (mkdtemp failed): free some disk space or grade with "
                          "--no-reference-cache");
  }
  const fs::path incoming(pattern);
  remove_on_signal(incoming);
  for (const char* extension : {".pfm", ".seconds"}) {
    fs::copy_file(without_extension.string() + extension,
                  incoming / (std::string("image") + extension));
  }
  const fs::path entry = root_ / tree / chapter / view_key;
  fs::create_directories(entry.parent_path());
  // Renaming a folder onto another that has files fails: a racing grader's entry stays.
  std::error_code error;
  fs::rename(incoming, entry, error);
  if (error) fs::remove_all(incoming, error);
  forget_on_signal(incoming);
  touch(tree);
  prune(tree);
}

void ReferenceCache::touch(const std::string& tree) const {
  std::error_code error;
  fs::last_write_time(root_ / tree, fs::file_time_type::clock::now(), error);
}

void ReferenceCache::prune(const std::string& keep) const {
  std::error_code error;
  std::vector<std::pair<fs::file_time_type, fs::path>> trees;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& entry : fs::directory_iterator(root_, error)) {
    const fs::file_time_type time = fs::last_write_time(entry.path(), error);
    if (error) continue;
    const std::string name = entry.path().filename().string();
    if (name.rfind(".incoming-", 0) == 0) {
      if (now - time > kAbandonedAfter) fs::remove_all(entry.path(), error);
    } else if (name != keep && entry.is_directory(error)) {
      trees.emplace_back(time, entry.path());
    }
  }
  std::sort(trees.begin(), trees.end(), [](const auto& a, const auto& b) { return a > b; });
  // `keep` is one of the kept ones.
  for (std::size_t i = kKeptReferenceTrees - 1; i < trees.size(); ++i) {
    fs::remove_all(trees[i].second, error);
  }
}

}  // namespace grader
