// Grading a class: a folder of submissions, one folder per student, each graded by a child
// grader (so one student's failure of any kind stays in that student's row), into a gradebook.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grading.hpp"

namespace grader {

struct BatchRequest {
  std::filesystem::path batch;       // one folder per student
  std::filesystem::path out;         // out/students/STUDENT/ reports, out/gradebook.csv
  std::vector<std::string> chapters;  // as for one submission
  std::vector<std::string> passthrough;  // the options every child grader is given
  std::filesystem::path hidden_views;
  double seconds_per_render = 20.0;
  std::string backend;
  std::filesystem::path reference_cache;  // see reference_cache.hpp; empty: none
  int jobs = 1;
};

// Grades every student whose submission, or anything it is graded against (chapters, views,
// solutions, the grader itself), changed since their last report; writes gradebook.csv, with a
// row for every student (a note says why one could not be graded) and the commit a student's
// git checkout was graded at. Whatever one student's folder holds (names, depth, links) or does
// to their grader, it ends in their row alone. Returns the exit code: 0, or 1 when a student
// could not be graded.
int grade_batch(const Paths& paths, const std::filesystem::path& self, const BatchRequest& request);

// A CSV field: quoted when it must be, and a leading = + - @ (a spreadsheet formula) made
// harmless with an apostrophe.
std::string csv_field(const std::string& text);

// Replaces the reports in `folder` by ones that say `why` there is no grade (a JSON report
// without chapters, so a gradebook reads 0 and the reason): a report from an earlier run must
// never pass for this one's.
void write_no_grade(const std::filesystem::path& folder, const std::string& why);

// Writes `text` to `path` atomically: a reader sees the old file or the new one, never half.
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace grader
