#include "bench/cook_torrance.hpp"

#include <fstream>
#include <sstream>
#include <utility>

#include "common/core/error.hpp"

namespace bench {

nlohmann::json cook_torrance_view(const std::string& brdf) {
  nlohmann::json view = {{"camera", {{"position", {0, 0, 5.4}}, {"target", {0, 0, 0}}}},
                         {"ambient", {0.03, 0.03, 0.03}},
                         {"options", {{"brdf", brdf}}}};
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 5; ++column) {
      view["objects"].push_back({{"position", {(column - 2) * 0.8, (1 - row) * 0.8, 0}},
                                 {"scale", 0.36},
                                 {"color", {0.95, 0.64, 0.54}},
                                 {"roughness", 0.1 + 0.2 * column},
                                 {"metallic", 0.5 * row}});
    }
  }
  view["lights"] = {{{"type", "directional"}, {"direction", {-0.4, -0.5, -1}}, {"intensity", 3}},
                    {{"type", "point"}, {"position", {2, 1.5, 2.5}}, {"intensity", 3}}};
  return view;
}

std::vector<ShaderVariant> brdf_term_variants(const std::filesystem::path& chapter_dir,
                                              const std::filesystem::path& out) {
  const std::filesystem::path file = chapter_dir / "brdf.glsl";
  std::ifstream in(file);
  if (!in) throw shadelab::Error("bench: cannot read " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  const std::string source = text.str();
  // The return line of each factor, and a constant of about its size in the grid's highlights.
  const std::pair<const char*, const char*> d{"return a2 / (PI * d * d);", "return 1.0 / PI;"};
  const std::pair<const char*, const char*> g{"return 0.5 / (view_term + light_term);",
                                              "return 0.25;"};
  const std::pair<const char*, const char*> f{"return F0 + (1.0 - F0) * (x2 * x2 * x);",
                                              "return F0;"};
  const std::vector<std::pair<std::string, std::vector<std::pair<const char*, const char*>>>>
      variants = {{"without D", {d}}, {"without G", {g}}, {"without F", {f}},
                  {"without D, G, F", {d, g, f}}};
  std::vector<ShaderVariant> result;
  for (const auto& [label, replacements] : variants) {
    std::string changed = source;
    for (const auto& [find, replace] : replacements) {
      const std::size_t at = changed.find(find);
      if (at == std::string::npos) {
        throw shadelab::Error("bench: " + file.string() + " no longer holds '" + find +
                              "'; update bench/cook_torrance.cpp's variants to the new code");
      }
      changed.replace(at, std::string(find).size(), replace);
    }
    std::string folder = label;
    for (char& c : folder) c = (c == ' ' || c == ',') ? '_' : c;
    const std::filesystem::path dir = out / folder;
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "brdf.glsl") << changed;
    result.push_back({label, dir});
  }
  return result;
}

}  // namespace bench
