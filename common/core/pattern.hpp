// A regular expression (std::regex, ECMAScript grammar) behind a plain, non-template interface.
// std::regex is all templates: each unit that includes <regex> and matches spends about four
// seconds compiling them (measured with GCC 12 at -O2). Here they are compiled once.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class Pattern {
 public:
  // [0] is the whole match, [1...] the groups; a group that took no part is empty.
  using Groups = std::vector<std::string>;

  // Throws std::regex_error for a malformed expression (a programming error: they are literals).
  explicit Pattern(std::string_view expression);
  ~Pattern();
  Pattern(const Pattern&) = delete;
  Pattern& operator=(const Pattern&) = delete;

  // The whole of text matches.
  [[nodiscard]] std::optional<Groups> match(std::string_view text) const;
  // The first match anywhere in text.
  [[nodiscard]] std::optional<Groups> search(std::string_view text) const;
  // Every match in text, left to right, none overlapping.
  [[nodiscard]] std::vector<Groups> search_all(std::string_view text) const;

 private:
  struct Compiled;
  std::unique_ptr<Compiled> compiled_;
};

}  // namespace shadelab
