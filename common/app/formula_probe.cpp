// The formula probe's inputs and its command line (formula_probe.hpp says what a probe is).
#include "common/app/formula_probe.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <initializer_list>
#include <iostream>

#include "common/core/json.hpp"

namespace shadelab {
// Named, not anonymous: the framework compiles in unity batches (cmake/CompileTime.cmake), where
// another file's mix() or seed() would meet these.
namespace formula_detail {

// Where the case being evaluated stands: as written (not varying), or at this run's inputs.
struct Variation {
  bool varying = false;
  std::uint64_t number = 0;
  std::uint64_t case_index = 0;
  std::string inputs;  // what the draws gave, in words, for the report
};

Variation& variation() {
  static Variation current;
  return current;
}

// SplitMix64's finaliser (Steele, Lea and Flood 2014): every input bit moves every output bit.
// A draw depends on the run's number, the case and the value drawn for, never on the order of
// the draws, which C++ leaves unspecified among a call's arguments.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

std::uint64_t bits_of(float x) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

// A number in [-1, 1] on a grid of 1/1024: the inputs drawn stay exact in float, so that three
// points drawn on a line stay on it (on_a_line) and a sum is the same in every build.
float unit_draw(std::uint64_t seed) {
  const auto step = static_cast<std::int64_t>(mix(seed) >> 54U) - 512;  // -512 .. 511
  return static_cast<float>(step) / 512.0F;
}

std::uint64_t seed(std::uint64_t tag, std::initializer_list<float> values) {
  Variation& v = variation();
  std::uint64_t h = mix(v.number ^ mix(v.case_index ^ mix(tag)));
  for (const float x : values) h = mix(h ^ bits_of(x));
  return h;
}

float quantised(float x) {
  return std::round(x * 1024.0F) / 1024.0F;
}

// Each input once, however often the case draws it (a uniform scale's three equal factors).
void note(const std::string& text) {
  Variation& v = variation();
  const std::string padded = "; " + v.inputs + "; ";
  if (padded.find("; " + text + "; ") != std::string::npos) return;
  v.inputs += (v.inputs.empty() ? "" : "; ") + text;
}

std::string written(float x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.4g", static_cast<double>(x));
  return text.data();
}

std::string written(const glm::vec3& v) {
  return "(" + written(v.x) + ", " + written(v.y) + ", " + written(v.z) + ")";
}

}  // namespace formula_detail

float varied(float x, float spread) {
  using namespace formula_detail;
  if (!variation().varying) return x;
  const float moved = quantised(x + spread * unit_draw(seed(1, {x, spread})));
  note(written(x) + " -> " + written(moved));
  return moved;
}

glm::vec3 varied(const glm::vec3& p, float spread) {
  using namespace formula_detail;
  if (!variation().varying) return p;
  const std::uint64_t s = seed(2, {p.x, p.y, p.z, spread});
  const glm::vec3 moved(quantised(p.x + spread * unit_draw(s)),
                        quantised(p.y + spread * unit_draw(s + 1)),
                        quantised(p.z + spread * unit_draw(s + 2)));
  note(written(p) + " -> " + written(moved));
  return moved;
}

float varied_factor(float x, float spread) {
  using namespace formula_detail;
  if (!variation().varying) return x;
  const float moved = quantised(x * (1.0F + spread * unit_draw(seed(3, {x, spread}))));
  note(written(x) + " -> " + written(moved));
  return moved;
}

glm::mat3 varied_rotation() {
  using namespace formula_detail;
  if (!variation().varying) return glm::mat3(1.0F);
  const std::uint64_t s = seed(4, {});
  glm::quat q(unit_draw(s), unit_draw(s + 1), unit_draw(s + 2), unit_draw(s + 3));
  if (glm::dot(q, q) < 1e-4F) q = glm::quat(1.0F, 0.0F, 0.0F, 0.0F);
  const glm::quat turn = glm::normalize(q);
  note("turned by the quaternion (" + written(turn.w) + "; " +
       written(glm::vec3(turn.x, turn.y, turn.z)) + ")");
  return glm::mat3_cast(turn);
}

std::string formula_key(const std::string& expression) {
  std::string key;
  for (const char c : expression) {
    if (std::isspace(static_cast<unsigned char>(c)) == 0) key += c;
  }
  return key;
}

int run_formula_probe(int argc, char** argv, const std::vector<FormulaCase>& cases) {
  using formula_detail::variation;
  const auto evaluate = [](const FormulaCase& c, nlohmann::json& out, const char* value_key,
                           const char* error_key) {
    try {
      const FormulaResult v = c.evaluate();
      out[value_key] = {v[0], v[1], v[2]};
    } catch (const std::exception& error) {
      out[error_key] = error.what();
    }
  };
  bool with_number = false;
  const auto line = [&](std::size_t index, const FormulaCase* c) {
    nlohmann::json out = {{"case", index}};
    if (c == nullptr) {
      out["error"] = "the probe has no such case";
    } else {
      variation().varying = false;
      evaluate(*c, out, "value", "error");
      if (with_number) {
        variation().varying = true;
        variation().case_index = index;
        variation().inputs.clear();
        evaluate(*c, out, "varied", "varied_error");
        out["inputs"] = variation().inputs;
        variation().varying = false;
      }
    }
    // NaN and infinity are not JSON: they are written as null, and fail.
    return json_text(out, -1);
  };
  const auto usage = [&] {
    std::cerr << "usage: " << argv[0] << " [--cases FILE [--number N]]\n";
    return 2;
  };
  if (argc == 1) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      std::cout << cases[i].expression << "\n  " << line(i, &cases[i]) << "\n";
    }
    return 0;
  }
  if ((argc != 3 && argc != 5) || std::string(argv[1]) != "--cases") return usage();
  if (argc == 5) {
    if (std::string(argv[3]) != "--number") return usage();
    char* end = nullptr;
    variation().number = std::strtoull(argv[4], &end, 10);
    if (end == argv[4] || *end != '\0') return usage();
    with_number = true;
  }
  std::ifstream in(argv[2]);
  nlohmann::json file;
  try {
    file = parse_json(in);
  } catch (const nlohmann::json::exception&) {
    file = nullptr;
  }
  if (!file.is_object() || !file.contains("cases") || !file["cases"].is_array()) {
    std::cerr << argv[0] << ": " << argv[2] << " is not a cases file\n";
    return 2;
  }
  for (std::size_t i = 0; i < file["cases"].size(); ++i) {
    const nlohmann::json& item = file["cases"][i];
    const std::string wanted =
        item.contains("value") && item["value"].is_string() ? item["value"].get<std::string>() : "";
    const FormulaCase* found = nullptr;
    for (const FormulaCase& c : cases) {
      if (formula_key(c.expression) == formula_key(wanted)) found = &c;
    }
    std::cout << line(i, found) << "\n";
  }
  return 0;
}

}  // namespace shadelab
