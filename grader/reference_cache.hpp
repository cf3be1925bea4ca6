// The references' cache: the solution's image of each view, kept between grading runs under a
// digest of everything that determines it, so that a solution tree renders each view once, not
// once per run (a batch, a Gradescope image that bakes it at setup, an instructor grading again).
//
// Layout: ROOT/TREE/CHAPTER/VIEW/image.pfm and image.seconds, where TREE digests what every
// view's reference depends on (the grader, the solution programs, the tutorial's shaders and
// assets, the image size, the backend) and VIEW the view itself (its JSON, its meshes and
// textures). An entry is written in a folder of its own beside the trees and renamed into place
// whole, so a grader racing another (a batch at -j 2 beside a second one) reads a finished entry
// or none. ROOT is 0700 and owned by the grader's user; no sandbox mounts it (the sandbox is an
// allow-list of mounts, sandbox.hpp), and a hidden view's entry is named by its digest, not by
// its file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

// The solution trees kept: the newest by last use, older ones removed after each store. A
// course has one solution tree at a time; four cover switching between two backends or two
// branches of it without re-rendering, at a few megabytes each (a 256x256 PFM is 768 KiB).
constexpr int kKeptReferenceTrees = 4;

// The cache's folder when none is given: $SHADELAB_REFERENCE_CACHE, else
// $XDG_CACHE_HOME/shadelab/references, else $HOME/.cache/shadelab/references; empty (no cache)
// when none of them is set, or when $SHADELAB_REFERENCE_CACHE is "off".
std::filesystem::path default_reference_cache();

class ReferenceCache {
 public:
  // Creates `root` (0700) when it is missing; throws shadelab::Error when it is not a folder of
  // this user's that no one else may write to (another account could plant references there).
  explicit ReferenceCache(std::filesystem::path root);

  // The entry of view `view_key` of solution tree `tree`, as the path without extension that
  // read_reference() takes (ENTRY/image), or nullopt when it is not cached.
  [[nodiscard]] std::optional<std::filesystem::path> find(const std::string& tree,
                                                          const std::string& chapter,
                                                          const std::string& view_key) const;

  // Copies `without_extension`.pfm and .seconds into the cache as that entry (when another
  // grader stored it first, theirs is kept), marks `tree` as just used and removes the trees
  // beyond kKeptReferenceTrees.
  void store(const std::string& tree, const std::string& chapter, const std::string& view_key,
             const std::filesystem::path& without_extension) const;

  // Marks `tree` as just used (its folder's time), so that pruning keeps the trees in use.
  void touch(const std::string& tree) const;

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }

 private:
  void prune(const std::string& keep) const;
  std::filesystem::path root_;
};

}  // namespace grader
