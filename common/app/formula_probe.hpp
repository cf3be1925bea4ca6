// A C++ exercise's formula cases: the chapter's functions called on inputs worked out by hand,
// the C++ side of the GLSL cases that tests/formula_check renders into a pixel. A chapter's
// formula probe (a program of its own, PROBES formula_probe.cpp: NN_name_formula_probe from the
// solution, NN_name_exercise_formula_probe from the student's files) lists its cases as C++
// expressions:
//
//   int main(int argc, char** argv) {
//     return shadelab::run_formula_probe(argc, argv, {
//         SHADELAB_FORMULA(lesson::face_normal(point(0, 0, 0), point(1, 0, 0), point(0, 1, 0))),
//     });
//   }
//
// and its chapter.json names each by that expression ("formulas": {"probe": "formula_probe",
// "cases": [{"value": "lesson::face_normal(point(0, 0, 0), ...)", "expect": ...}]}).
// Run with --cases FILE (the "cases" of such a declaration, expected values left out), the probe
// prints one JSON line per case, {"case": K, "value": [x, y, z]} or {"case": K, "error": "..."},
// as formula_check --values does: whoever reads them compares with the hand-worked answers.
//
// Built from a student's files the probe is the student's program, which can print anything,
// and the hand-worked answers are public. So the grader also runs every case at inputs of its
// own (--number N, N drawn anew for each grading run): the probe's helpers pass each input
// through varied(), which returns it unchanged when the case is evaluated as written and moves
// it by a draw seeded with N otherwise, and the line gains "varied": [x, y, z] (the value there)
// and "inputs" (what was drawn, in words). The grader runs the solution's probe with the same N
// and compares: to print the right "varied" value a program must compute the formula.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

// Only declarations here: the probe's command line and its JSON lines are compiled once, in the
// framework (formula_probe.cpp), and a probe's own unit is its cases and nothing else. With the
// JSON parser inline, each of the eight probes took about 20 s to compile, a third of a clean
// build on two cores.
namespace shadelab {

using FormulaResult = std::array<double, 3>;

inline FormulaResult formula_value(double x) {
  return {x, x, x};
}
inline FormulaResult formula_value(bool b) {
  return formula_value(b ? 1.0 : 0.0);
}
inline FormulaResult formula_value(const glm::vec3& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}
inline FormulaResult formula_value(const glm::ivec2& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), 0.0};
}

struct FormulaCase {
  std::string expression;  // as written in the probe, and in chapter.json's "value"
  std::function<FormulaResult()> evaluate;
};

// `x` as written, or moved by up to `spread` for this run. Equal inputs of one case move alike
// (the two copies of a welded vertex stay one position).
float varied(float x, float spread);
glm::vec3 varied(const glm::vec3& p, float spread);

// `x` as written, or times a factor between 1 - spread and 1 + spread: a zero stays zero, and
// equal factors stay equal (a uniform scale stays uniform).
float varied_factor(float x, float spread);

// The identity as written; for this run, a rotation drawn for the case (a unit quaternion from
// four draws): a case whose answer a rotation leaves alone still has an answer of the run's own.
glm::mat3 varied_rotation();

// An expression with its whitespace left out: the preprocessor's #expression and a person's
// chapter.json may space it differently.
std::string formula_key(const std::string& expression);

// Without --cases, every case with its value, for a person; with --cases FILE, the lines
// described above, one per case of the file, in its order; with --number N too, each also at
// the inputs N gives.
int run_formula_probe(int argc, char** argv, const std::vector<FormulaCase>& cases);

}  // namespace shadelab

// One case: the expression, kept as text (its name in chapter.json) and compiled (its value).
// Variadic, so that the commas of braced arguments do not split it.
#define SHADELAB_FORMULA(...)                                           \
  ::shadelab::FormulaCase {                                             \
#__VA_ARGS__, [] { return ::shadelab::formula_value(__VA_ARGS__); } \
  }
