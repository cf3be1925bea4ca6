#include "mistakes.hpp"

#include <fstream>

#include "common/core/error.hpp"
#include "common/core/json.hpp"

namespace grader {

std::vector<KnownMistake> known_mistakes(const Paths& paths, const std::string& chapter) {
  const std::filesystem::path file = paths.source_dir / "chapters" / chapter / "chapter.json";
  std::ifstream in(file);
  if (!in) return {};
  std::vector<KnownMistake> mistakes;
  try {
    const nlohmann::json json = shadelab::parse_json(in);
    for (const auto& item : json.at("mutations")) {
      if (!item.value("grader", false) || item.at("kind") != "mistake") continue;
      mistakes.push_back({chapter, item.at("file"), item.at("find"), item.at("replace"),
                          item.at("what")});
    }
  } catch (const std::exception& error) {
    throw shadelab::Error(file.string() + ": " + error.what());
  }
  return mistakes;
}

}  // namespace grader
