#include "common/core/pattern.hpp"

#include <regex>

namespace shadelab {

struct Pattern::Compiled {
  std::regex regex;
};

namespace {

Pattern::Groups groups_of(const std::match_results<std::string_view::const_iterator>& match) {
  Pattern::Groups groups;
  groups.reserve(match.size());
  for (const auto& group : match) groups.push_back(group.matched ? group.str() : std::string());
  return groups;
}

}  // namespace

Pattern::Pattern(std::string_view expression)
    : compiled_(
          std::make_unique<Compiled>(Compiled{std::regex(expression.begin(), expression.end())})) {}

Pattern::~Pattern() = default;

std::optional<Pattern::Groups> Pattern::match(std::string_view text) const {
  std::match_results<std::string_view::const_iterator> match;
  if (!std::regex_match(text.begin(), text.end(), match, compiled_->regex)) return std::nullopt;
  return groups_of(match);
}

std::optional<Pattern::Groups> Pattern::search(std::string_view text) const {
  std::match_results<std::string_view::const_iterator> match;
  if (!std::regex_search(text.begin(), text.end(), match, compiled_->regex)) return std::nullopt;
  return groups_of(match);
}

std::vector<Pattern::Groups> Pattern::search_all(std::string_view text) const {
  std::vector<Groups> all;
  using Iterator = std::regex_iterator<std::string_view::const_iterator>;
  for (auto it = Iterator(text.begin(), text.end(), compiled_->regex); it != Iterator(); ++it) {
    all.push_back(groups_of(*it));
  }
  return all;
}

}  // namespace shadelab
