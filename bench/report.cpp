#include "bench/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "common/core/error.hpp"

namespace bench {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::ofstream open(const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream file(path);
  if (!file) throw shadelab::Error("cannot write " + path.string());
  return file;
}

}  // namespace

void write_csv(const std::vector<Result>& results, const Machine& machine,
               const std::filesystem::path& path) {
  std::ofstream file = open(path);
  file << "suite,variant,chapter,segments,lights,width,height,frames,median_ms,p10_ms,p90_ms,"
          "cpu_median_ms,load_average,lights_per_pixel,list_ms,max_8bit,p99_8bit,rmse_8bit,"
          "note,gl_renderer,cpu\n";
  for (const Result& r : results) {
    file << csv_field(r.suite) << ',' << csv_field(r.variant) << ',' << r.chapter << ','
         << r.segments << ',' << r.lights << ',' << r.width << ',' << r.height << ','
         << r.time.frames << ',' << r.time.median_ms << ',' << r.time.p10_ms << ',' << r.time.p90_ms
         << ',' << r.time.cpu_median_ms << ',' << r.load << ',' << r.lights_per_pixel << ','
         << r.list_ms << ',' << r.max_8bit << ',' << r.p99_8bit << ',' << r.rmse_8bit << ','
         << csv_field(r.note) << ',' << csv_field(machine.renderer) << ',' << csv_field(machine.cpu)
         << '\n';
  }
}

void write_svg(const std::vector<Result>& results, const Machine& machine,
               const std::filesystem::path& path) {
  constexpr double kWidth = 900;
  constexpr double kHeight = 560;
  constexpr double kLeft = 70;
  constexpr double kRight = 230;  // room for the legend
  constexpr double kTop = 40;
  constexpr double kBottom = 60;
  constexpr double kFloor = 1e-3;  // RMSE drawn at this value when it is 0 (exact)
  const std::array<const char*, 8> colours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                              "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  std::vector<const Result*> points;
  for (const Result& r : results) {
    if (r.rmse_8bit >= 0 && r.time.median_ms > 0) points.push_back(&r);
  }
  double t_low = 1e9;
  double t_high = 1e-9;
  double e_high = 1.0;
  for (const Result* r : points) {
    t_low = std::min(t_low, r->time.median_ms);
    t_high = std::max(t_high, r->time.median_ms);
    e_high = std::max(e_high, r->rmse_8bit);
  }
  if (points.empty()) t_low = 0.1, t_high = 10;
  const double lx0 = std::floor(std::log10(t_low));
  const double lx1 = std::max(std::ceil(std::log10(t_high)), lx0 + 1);
  const double ly0 = std::log10(kFloor);
  const double ly1 = std::ceil(std::log10(e_high));
  const auto x_of = [&](double ms) {
    return kLeft + (std::log10(ms) - lx0) / (lx1 - lx0) * (kWidth - kLeft - kRight);
  };
  const auto y_of = [&](double e) {
    const double l = std::log10(std::max(e, kFloor));
    return kHeight - kBottom - (l - ly0) / (ly1 - ly0) * (kHeight - kTop - kBottom);
  };
  std::ofstream svg = open(path);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
      << kHeight << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kLeft << "\" y=\"20\" font-size=\"13\">Frame time vs error against the "
      << "double-precision reference, " << xml_escape(machine.renderer) << "</text>\n";
  for (double l = lx0; l <= lx1; l += 1) {
    const double x = x_of(std::pow(10.0, l));
    svg << "<line x1=\"" << x << "\" y1=\"" << kTop << "\" x2=\"" << x << "\" y2=\""
        << kHeight - kBottom << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\""
        << kHeight - kBottom + 15 << "\" text-anchor=\"middle\">" << std::pow(10.0, l)
        << " ms</text>\n";
  }
  for (double l = ly0; l <= ly1; l += 1) {
    const double y = y_of(std::pow(10.0, l));
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << y << "\" x2=\"" << kWidth - kRight
        << "\" y2=\"" << y << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 5 << "\" y=\""
        << y + 4 << "\" text-anchor=\"end\">" << (l == ly0 ? std::string("exact")
                                                           : std::to_string(std::pow(10.0, l)).substr(0, 6))
        << "</text>\n";
  }
  svg << "<text x=\"" << (kLeft + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 20
      << "\" text-anchor=\"middle\">median frame time (log), p10-p90 as a bar</text>\n"
      << "<text x=\"15\" y=\"" << (kTop + kHeight - kBottom) / 2
      << "\" transform=\"rotate(-90 15 " << (kTop + kHeight - kBottom) / 2
      << ")\" text-anchor=\"middle\">RMSE to the reference, 8-bit units (log)</text>\n";
  std::map<std::string, std::size_t> suites;
  for (const Result* r : points) suites.emplace(r->suite, suites.size());
  for (const Result* r : points) {
    const char* colour = colours.at(suites.at(r->suite) % colours.size());
    const double x = x_of(r->time.median_ms);
    const double y = y_of(r->rmse_8bit);
    svg << "<line x1=\"" << x_of(std::max(r->time.p10_ms, 1e-6)) << "\" y1=\"" << y
        << "\" x2=\"" << x_of(std::max(r->time.p90_ms, 1e-6)) << "\" y2=\"" << y
        << "\" stroke=\"" << colour << "\"/><circle cx=\"" << x << "\" cy=\"" << y
        << "\" r=\"3.5\" fill=\"" << colour << "\"><title>" << xml_escape(r->variant) << ": "
        << r->time.median_ms << " ms, RMSE " << r->rmse_8bit << "</title></circle>\n";
  }
  double legend_y = kTop + 10;
  for (const auto& [suite, index] : suites) {
    svg << "<circle cx=\"" << kWidth - kRight + 20 << "\" cy=\"" << legend_y << "\" r=\"4\" fill=\""
        << colours.at(index % colours.size()) << "\"/><text x=\"" << kWidth - kRight + 30
        << "\" y=\"" << legend_y + 4 << "\">" << xml_escape(suite) << "</text>\n";
    legend_y += 18;
  }
  svg << "</svg>\n";
}

}  // namespace bench
