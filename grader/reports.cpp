#include "reports.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/json.hpp"

namespace grader {
namespace {

using Json = nlohmann::ordered_json;

// Student output (a compiler's log of their file, what their program printed) is untrusted
// text: any bytes at all. Every report keeps it valid UTF-8 (an invalid byte becomes U+FFFD)
// without control characters, a message on one line, and details quoted, so nothing a
// submission prints can end a line and start one that looks like the grader's.
std::string printable(const std::string& text) {
  std::string out;
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    const unsigned char lead = bytes[i];
    std::size_t length = 0;
    if (lead < 0x80) {
      length = 1;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
    }
    bool valid = length > 0 && i + length <= size;
    for (std::size_t k = 1; valid && k < length; ++k) valid = (bytes[i + k] & 0xC0) == 0x80;
    // Overlong forms, surrogates and code points past U+10FFFF are invalid too.
    if (valid && length == 3) {
      valid = !(lead == 0xE0 && bytes[i + 1] < 0xA0) && !(lead == 0xED && bytes[i + 1] >= 0xA0);
    }
    if (valid && length == 4) {
      valid = !(lead == 0xF0 && bytes[i + 1] < 0x90) && !(lead == 0xF4 && bytes[i + 1] >= 0x90);
    }
    if (!valid) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    if (length == 1 && lead < 0x20 && lead != '\n' && lead != '\t') {
      ++i;  // control characters (a carriage return, an escape sequence) are dropped
      continue;
    }
    out.append(text, i, length);
    i += length;
  }
  return out;
}

std::string one_line(const std::string& text) {
  std::string out = printable(text);
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

// Details as a quoted block: every line starts with "    | ".
std::string quoted(const std::string& text) {
  std::string out;
  std::istringstream lines(printable(text));
  for (std::string line; std::getline(lines, line);) out += "    | " + line + "\n";
  return out;
}

bool shown(const CaseResult& c, bool show_hidden) {
  return !c.hidden || show_hidden;
}

std::string case_name(const CaseResult& c) {
  return c.chapter + "/" + c.view + (c.hidden ? " (hidden)" : "");
}

std::string case_message(const CaseResult& c, bool show_hidden) {
  if (shown(c, show_hidden)) return one_line(c.message);
  return c.passed ? "passed" : "failed (a hidden view: ask your instructor)";
}


std::string views_pass(const ChapterResult& chapter) {
  return std::to_string(chapter.passed()) + " of " + std::to_string(chapter.cases.size()) +
         (chapter.cases.size() == 1 ? " view passes" : " views pass");
}

std::string text_report(const Report& report, bool show_hidden) {
  std::ostringstream out;
  for (const ChapterResult& chapter : report.chapters) {
    out << "chapter " << chapter.chapter << ": " << views_pass(chapter) << "\n";
    if (!chapter.note.empty()) out << "  note: " << one_line(chapter.note) << "\n";
    for (const CaseResult& c : chapter.cases) {
      out << "  " << (c.passed ? "PASS " : "FAIL ") << c.view << (c.hidden ? " (hidden)" : "")
          << ": " << case_message(c, show_hidden) << "\n";
      if (c.passed || !shown(c, show_hidden)) continue;
      if (!c.description.empty()) out << "       view:   " << one_line(c.description) << "\n";
      if (!c.explanation.empty()) out << "       what:   " << one_line(c.explanation) << "\n";
      if (!c.hint.empty()) out << "       hint:   this looks like " << one_line(c.hint) << "\n";
      if (!c.actual.empty()) {
        out << "       images: " << c.expected.string() << " (expected)\n"
            << "               " << c.actual.string() << " (yours)\n";
        if (!c.difference.empty()) {
          out << "               " << c.difference.string() << " (" << c.difference_note
              << ")\n";
        }
        if (!c.boosted_actual.empty()) {
          out << "               " << c.boosted_expected.string() << ", "
              << c.boosted_actual.string() << " (a dark view: exposure x"
              << static_cast<int>(std::lround(c.exposure)) << ")\n";
        }
      }
      // A check's own output (chapter 09's layout table, say); a compile error, the same for
      // every case, is printed once below.
      if (c.actual.empty() && !c.details.empty() && c.details != chapter.cases.front().details) {
        out << quoted(c.details);
      }
    }
    // A compile error is the same for every view: print it once per chapter.
    if (!chapter.cases.empty() && !chapter.cases.front().details.empty() &&
        chapter.passed() == 0 && shown(chapter.cases.front(), show_hidden)) {
      out << quoted(chapter.cases.front().details);
    }
  }
  char total[128];
  std::snprintf(total, sizeof total, "total: %.2f of %zu chapter%s (%.1f s)\n", report.points(),
                report.chapters.size(), report.chapters.size() == 1 ? "" : "s", report.seconds);
  out << total;
  return out.str();
}

Json json_report(const Report& report, bool show_hidden) {
  Json chapters = Json::array();
  for (const ChapterResult& chapter : report.chapters) {
    Json cases = Json::array();
    for (const CaseResult& c : chapter.cases) {
      Json item = {{"view", c.view},
                   {"hidden", c.hidden},
                   {"passed", c.passed},
                   {"message", case_message(c, show_hidden)}};
      if (shown(c, show_hidden)) {
        if (!c.description.empty()) item["description"] = printable(c.description);
        if (!c.details.empty()) item["details"] = printable(c.details);
        if (!c.explanation.empty()) item["explanation"] = printable(c.explanation);
        if (!c.hint.empty()) item["hint"] = c.hint;
        if (!c.actual.empty()) {
          item["images"] = {{"expected", c.expected.string()}, {"actual", c.actual.string()}};
          if (!c.difference.empty()) {
            item["images"]["difference"] = c.difference.string();
            item["images"]["difference_note"] = c.difference_note;
          }
          if (!c.boosted_actual.empty()) {
            item["images"]["expected_bright"] = c.boosted_expected.string();
            item["images"]["actual_bright"] = c.boosted_actual.string();
            item["images"]["exposure"] = c.exposure;
          }
        }
      }
      cases.push_back(item);
    }
    chapters.push_back({{"chapter", chapter.chapter},
                        {"passed", chapter.passed()},
                        {"cases", chapter.cases.size()},
                        {"score", chapter.score()},
                        {"results", cases}});
    if (!chapter.note.empty()) chapters.back()["note"] = chapter.note;
  }
  return {{"score", report.points()},
          {"max_score", report.chapters.size()},
          {"all_passed", report.all_passed()},
          {"seconds", report.seconds},
          // Where the solutions' images came from (reference_cache.hpp): a second run of the
          // same solution tree renders none.
          {"references",
           {{"rendered", report.references.rendered},
            {"from_cache", report.references.from_cache},
            {"given", report.references.given}}},
          {"chapters", chapters}};
}

// A case's name in the results a student reads on a course platform. A hidden view is named by
// its number in its chapter, never by its file: the name is shown with the result, and a file
// name can say what the view tests.
std::string platform_name(const CaseResult& c, int hidden_number, bool show_hidden) {
  if (shown(c, show_hidden)) return case_name(c);
  return c.chapter + "/hidden view " + std::to_string(hidden_number);
}

// What a platform shows under a case: the message, then the words and output of a shown one.
std::string platform_output(const CaseResult& c, bool show_hidden) {
  std::string output = case_message(c, show_hidden);
  if (!shown(c, show_hidden)) return output;
  if (!c.description.empty()) output += "\nview: " + one_line(c.description);
  if (!c.explanation.empty()) output += "\nwhat: " + one_line(c.explanation);
  if (!c.hint.empty()) output += "\nhint: this looks like " + c.hint;
  if (!c.details.empty()) output += "\n\n" + quoted(c.details);
  return output;
}

bool any_hidden(const Report& report) {
  return std::any_of(report.chapters.begin(), report.chapters.end(), [](const ChapterResult& ch) {
    return std::any_of(ch.cases.begin(), ch.cases.end(),
                       [](const CaseResult& c) { return c.hidden; });
  });
}

// Gradescope's autograder format (gradescope-autograders.readthedocs.io, "Autograder
// Specifications"). Each chapter is one test worth 10 points, its share of views passed, and
// each view a test of its own with a status and no points: what a student sees of a view's test
// then says nothing about the others. Points on the views would: with a hidden view in a chapter,
// its public views would each be worth less than 10 over their number, and the difference is the
// number of hidden ones. While any view is hidden, the chapters' points tests are hidden too (as
// `hidden_visibility` says), since their scores count the hidden views; Gradescope itself hides a
// student's total while any test is hidden from them. The total is the sum of the chapters'
// scores, given explicitly because Gradescope lets it override the tests' sum.
Json gradescope_report(const Report& report, bool show_hidden,
                       const std::string& hidden_visibility) {
  const bool hiding = any_hidden(report);
  Json tests = Json::array();
  double total = 0.0;
  for (const ChapterResult& chapter : report.chapters) {
    const double score = 10.0 * chapter.score();
    total += score;
    std::string output = views_pass(chapter);
    if (!chapter.note.empty()) output += "\nnote: " + one_line(chapter.note);
    const bool all_pass =
        !chapter.cases.empty() && chapter.passed() == static_cast<int>(chapter.cases.size());
    tests.push_back({{"name", chapter.chapter},
                     {"score", score},
                     {"max_score", 10.0},
                     {"status", all_pass ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", hiding ? hidden_visibility : "visible"}});
    int hidden_number = 0;
    for (const CaseResult& c : chapter.cases) {
      if (c.hidden) ++hidden_number;
      tests.push_back({{"name", platform_name(c, hidden_number, show_hidden)},
                       {"status", c.passed ? "passed" : "failed"},
                       {"output", platform_output(c, show_hidden)},
                       {"visibility", c.hidden ? hidden_visibility : "visible"}});
    }
  }
  return {{"score", total},
          {"execution_time", report.seconds},
          {"output",
           "shadelab: each chapter is a test worth 10 points, the share of its views that pass; "
           "each view is a test of its own, which says what is wrong when it fails."},
          // Plain text everywhere: a compiler's message about the student's file is the
          // student's text, and Gradescope renders HTML in the top-level output by default.
          {"output_format", "text"},
          {"test_output_format", "text"},
          {"test_name_format", "text"},
          // The autograder's own output (the build, the grader's progress) is the instructor's.
          {"stdout_visibility", "hidden"},
          {"tests", tests}};
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // XML 1.0 forbids most control characters, which compiler output may hold.
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\n' || ch == '\t') out += ch;
    }
  }
  return out;
}

std::string junit_report(const Report& report, bool show_hidden) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadelab\" time=\""
      << report.seconds << "\">\n";
  for (const ChapterResult& chapter : report.chapters) {
    out << "  <testsuite name=\"" << chapter.chapter << "\" tests=\"" << chapter.cases.size()
        << "\" failures=\"" << chapter.cases.size() - static_cast<std::size_t>(chapter.passed())
        << "\">\n";
    for (const CaseResult& c : chapter.cases) {
      out << "    <testcase classname=\"" << c.chapter << "\" name=\"" << xml_escape(c.view)
          << (c.hidden ? " (hidden)" : "") << "\" time=\"" << c.seconds << "\"";
      if (c.passed) {
        out << "/>\n";
        continue;
      }
      const std::string message = case_message(c, show_hidden);
      std::string body;
      if (shown(c, show_hidden)) {
        if (!c.description.empty()) body += "view: " + one_line(c.description) + "\n";
        if (!c.explanation.empty()) body += "what: " + one_line(c.explanation) + "\n";
        if (!c.hint.empty()) body += "hint: this looks like " + c.hint + "\n";
        body += printable(c.details);
      }
      out << ">\n      <failure message=\"" << xml_escape(message) << "\">" << xml_escape(body)
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

std::string base64(const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto n = static_cast<unsigned>(static_cast<unsigned char>(bytes[i]) << 16 |
                                         static_cast<unsigned char>(bytes[i + 1]) << 8 |
                                         static_cast<unsigned char>(bytes[i + 2]));
    out += {kAlphabet[n >> 18], kAlphabet[(n >> 12) & 63], kAlphabet[(n >> 6) & 63],
            kAlphabet[n & 63]};
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const auto n = static_cast<unsigned>(static_cast<unsigned char>(bytes[i]) << 16 |
                                         (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0));
    out +=
        {kAlphabet[n >> 18], kAlphabet[(n >> 12) & 63], two ? kAlphabet[(n >> 6) & 63] : '=', '='};
  }
  return out;
}

// The bytes of a PNG the grader wrote, as a data URL; empty when it cannot be read.
std::string png_data_url(const std::filesystem::path& png) {
  std::ifstream in(png, std::ios::binary);
  if (!in) return {};
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "data:image/png;base64," + base64(bytes);
}

std::string inline_image(const std::filesystem::path& png) {
  return "<img alt=\"" + png.filename().string() + "\" src=\"" + png_data_url(png) + "\">";
}

std::string html_report(const Report& report, bool show_hidden) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<title>shadelab grade</title><style>"
         "body{font-family:sans-serif;margin:2em;max-width:60em}"
         ".view{color:#57606a;font-style:italic}.what{font-weight:bold}"
         ".hint{background:#fff8c5;padding:.5em;border-left:4px solid #d4a72c}"
         "figcaption{max-width:256px;font-size:90%}"
         ".pass{color:#1a7f37}.fail{color:#cf222e}"
         ".images{display:flex;flex-wrap:wrap;align-items:flex-start}"
         "figure{margin:0 1em 1em 0}img{width:256px;image-rendering:pixelated}"
         "pre{background:#f6f8fa;padding:1em;overflow:auto}</style></head><body>\n"
      << "<h1>shadelab: " << report.points() << " of " << report.chapters.size()
      << (report.chapters.size() == 1 ? " chapter" : " chapters") << "</h1>\n";
  for (const ChapterResult& chapter : report.chapters) {
    out << "<h2>chapter " << chapter.chapter << ": " << views_pass(chapter) << "</h2>\n";
    if (!chapter.note.empty()) {
      out << "<p class=\"hint\">" << xml_escape(one_line(chapter.note)) << "</p>\n";
    }
    for (const CaseResult& c : chapter.cases) {
      out << "<h3 class=\"" << (c.passed ? "pass" : "fail") << "\">" << (c.passed ? "PASS" : "FAIL")
          << " " << xml_escape(case_name(c)) << "</h3><p>"
          << xml_escape(case_message(c, show_hidden)) << "</p>\n";
      if (!shown(c, show_hidden)) continue;
      // The words first (what the view is, what is wrong, what it looks like), then the
      // pictures that show it.
      if (!c.description.empty()) {
        out << "<p class=\"view\">" << xml_escape(one_line(c.description)) << "</p>\n";
      }
      if (!c.explanation.empty()) {
        out << "<p class=\"what\">" << xml_escape(one_line(c.explanation)) << "</p>\n";
      }
      if (!c.hint.empty()) {
        out << "<p class=\"hint\">Hint: this looks like " << xml_escape(c.hint) << ".</p>\n";
      }
      if (!c.actual.empty()) {
        out << "<div class=\"images\"><figure>" << inline_image(c.expected)
            << "<figcaption>expected</figcaption></figure>"
            << "<figure>" << inline_image(c.actual) << "<figcaption>yours</figcaption></figure>";
        if (!c.difference.empty() && std::filesystem::exists(c.difference)) {
          out << "<figure>" << inline_image(c.difference) << "<figcaption>"
              << xml_escape(c.difference_note) << "</figcaption></figure>";
        }
        if (!c.boosted_actual.empty()) {
          const std::string exposure = std::to_string(std::lround(c.exposure));
          out << "<figure>" << inline_image(c.boosted_expected) << "<figcaption>expected, x"
              << exposure << " brighter</figcaption></figure><figure>"
              << inline_image(c.boosted_actual) << "<figcaption>yours, x" << exposure
              << " brighter</figcaption></figure>";
        }
        out << "</div>\n";
      }
      if (!c.details.empty()) out << "<pre>" << xml_escape(printable(c.details)) << "</pre>\n";
    }
  }
  out << "</body></html>\n";
  return out.str();
}

// A chapter whose C++ did not build fails every case with this message (grading.cpp), and
// nothing of it could be graded.
bool does_not_compile(const ChapterResult& chapter) {
  return !chapter.cases.empty() &&
         std::all_of(chapter.cases.begin(), chapter.cases.end(), [](const CaseResult& c) {
           return c.message.rfind("does not compile", 0) == 0;
         });
}

// PrairieLearn's external grading results (docs.prairielearn.com, "External grading": score
// from 0 to 1, `gradable`, `message`, and tests with name, description, points, max_points,
// message, output and images). PrairieLearn shows all of it to the student at once, with no
// publication step, so a hidden view is a test named by its number with its result and nothing
// else. A chapter whose C++ does not compile makes the submission not gradable: PrairieLearn then
// neither awards nor takes points and does not count the attempt, and `format_errors` says why.
// Each view is worth 10 points over its chapter's number of views, so the tests' points add up to
// 10 per chapter and `score` is their share. The file must stay under 1 MB: the images of failing
// views (yours, then the difference) go in while they fit in kImageBytes.
Json prairielearn_report(const Report& report, bool show_hidden) {
  constexpr std::size_t kImageBytes = 600 * 1024;
  std::size_t image_bytes = 0;
  bool images_left_out = false;
  Json tests = Json::array();
  Json format_errors = Json::array();
  std::string message;
  for (const ChapterResult& chapter : report.chapters) {
    message += (message.empty() ? "" : "; ") + chapter.chapter + ": " + views_pass(chapter);
    if (does_not_compile(chapter)) {
      format_errors.push_back(chapter.chapter + ": " + one_line(chapter.cases.front().message));
    }
    const double each =
        chapter.cases.empty() ? 0.0 : 10.0 / static_cast<double>(chapter.cases.size());
    int hidden_number = 0;
    for (const CaseResult& c : chapter.cases) {
      if (c.hidden) ++hidden_number;
      Json test = {{"name", platform_name(c, hidden_number, show_hidden)},
                   {"points", c.passed ? each : 0.0},
                   {"max_points", each},
                   {"message", case_message(c, show_hidden)}};
      if (shown(c, show_hidden)) {
        if (!c.description.empty()) test["description"] = one_line(c.description);
        std::string output;
        if (!c.explanation.empty()) output += "what: " + one_line(c.explanation) + "\n";
        if (!c.hint.empty()) output += "hint: this looks like " + c.hint + "\n";
        if (!c.details.empty()) output += quoted(c.details);
        if (!output.empty()) test["output"] = output;
        // A failing view's pictures: what the student's files drew, and how it differs.
        std::vector<std::pair<std::string, std::filesystem::path>> pictures;
        if (!c.passed) {
          pictures = {{"yours", c.actual},
                      {c.difference_note.empty() ? "difference" : c.difference_note, c.difference}};
        }
        Json images = Json::array();
        for (const auto& [label, png] : pictures) {
          if (png.empty()) continue;
          const std::string url = png_data_url(png);
          if (url.empty()) continue;
          if (image_bytes + url.size() > kImageBytes) {
            images_left_out = true;
            continue;
          }
          image_bytes += url.size();
          images.push_back({{"label", label}, {"url", url}});
        }
        if (!images.empty()) test["images"] = images;
      }
      tests.push_back(test);
    }
  }
  if (images_left_out) {
    message += " (some images are left out: PrairieLearn takes at most 1 MB of results)";
  }
  const double chapters = static_cast<double>(report.chapters.size());
  Json results = {{"gradable", format_errors.empty()},
                  {"score", chapters > 0 ? report.points() / chapters : 0.0},
                  {"message", message},
                  {"tests", tests}};
  if (!format_errors.empty()) {
    results["message"] =
        "Not graded, and this attempt does not count: " + format_errors.front().get<std::string>() +
        ". Fix the error (the tests below show the compiler's messages) and submit again.";
    results["format_errors"] = format_errors;
  }
  return results;
}

}  // namespace

Format parse_format(const std::string& name) {
  if (name == "text") return Format::text;
  if (name == "json") return Format::json;
  if (name == "gradescope") return Format::gradescope;
  if (name == "prairielearn") return Format::prairielearn;
  if (name == "junit") return Format::junit;
  if (name == "html") return Format::html;
  throw shadelab::UsageError(
      "--format must be text, json, gradescope, prairielearn, junit or html, not '" + name + "'");
}

std::string report_file_name(Format format) {
  switch (format) {
    case Format::text:
      return "report.txt";
    case Format::json:
      return "report.json";
    case Format::gradescope:
      return "results.json";
    case Format::prairielearn:
      return "prairielearn.json";
    case Format::junit:
      return "junit.xml";
    case Format::html:
      return "report.html";
  }
  return "report";
}

std::string render_report(const Report& report, Format format, bool show_hidden,
                          const std::string& hidden_visibility) {
  switch (format) {
    case Format::text:
      return text_report(report, show_hidden);
    case Format::json:
      return shadelab::json_text(json_report(report, show_hidden)) + "\n";
    case Format::gradescope:
      return shadelab::json_text(gradescope_report(report, show_hidden, hidden_visibility)) + "\n";
    case Format::prairielearn:
      return shadelab::json_text(prairielearn_report(report, show_hidden)) + "\n";
    case Format::junit:
      return junit_report(report, show_hidden);
    case Format::html:
      return html_report(report, show_hidden);
  }
  return {};
}

}  // namespace grader
