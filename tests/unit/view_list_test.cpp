// The list --render-views reads (common/app/command_line.cpp): a student's plain list of view
// files, the grader's entries with a log, a status file and a time limit, and the mistakes a
// hand-written list makes, each refused naming the entry (no GL context needed).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "common/app/command_line.hpp"
#include "common/core/error.hpp"

namespace {

namespace fs = std::filesystem;

// A list file of its own per process: CTest runs each test case as a process of its own.
fs::path list_file(const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("shadelab_view_list_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  const fs::path path = list_file(text);
  try {
    (void)shadelab::read_view_list(path);
  } catch (const shadelab::UsageError& error) {
    fs::remove(path);
    return error.what();
  }
  fs::remove(path);
  return "accepted";
}

}  // namespace

TEST_CASE("a list of view files renders each to its name, as a PNG, here") {
  const fs::path path = list_file(R"(["views/default.json", "views/edge_cases.json"])");
  const auto jobs = shadelab::read_view_list(path);
  fs::remove(path);
  REQUIRE(jobs.size() == 2);
  CHECK(jobs[0].view == "views/default.json");
  CHECK(jobs[0].output == "default.png");
  CHECK(jobs[1].output == "edge_cases.png");
  CHECK(jobs[1].log.empty());
  CHECK(jobs[1].status.empty());
  CHECK(jobs[1].seconds == 0.0);
}

TEST_CASE("an entry names its image, log, status file and time limit") {
  const fs::path path = list_file(
      R"([{"view": "v/0.json", "output": "0.pfm", "log": "0.log", "status": "0.status",
           "seconds": 12.5}])");
  const auto jobs = shadelab::read_view_list(path);
  fs::remove(path);
  REQUIRE(jobs.size() == 1);
  CHECK(jobs[0].output == "0.pfm");
  CHECK(jobs[0].log == "0.log");
  CHECK(jobs[0].status == "0.status");
  CHECK(jobs[0].seconds == 12.5);
}

TEST_CASE("a list's mistakes are refused, naming the entry") {
  CHECK(refusal("[]").find("must be a JSON array of views") != std::string::npos);
  CHECK(refusal("{\"view\": \"a.json\"}").find("must be a JSON array") != std::string::npos);
  CHECK(refusal("[\"a.json\", 3]").find("entry 2") != std::string::npos);
  CHECK(refusal(R"([{"output": "a.png"}])").find("names no \"view\"") != std::string::npos);
  CHECK(refusal(R"([{"view": "a.json", "ouput": "a.png"}])").find("unknown key \"ouput\"") !=
        std::string::npos);
  CHECK(refusal(R"([{"view": "a.json", "output": "a.jpg"}])").find(".png or .pfm") !=
        std::string::npos);
  CHECK(refusal(R"([{"view": "a.json", "seconds": 0}])").find("above 0") != std::string::npos);
  CHECK(refusal("[\"a.json\"").find("is not JSON") != std::string::npos);
  CHECK_THROWS_AS((void)shadelab::read_view_list("/nonexistent/list.json"),
                  shadelab::UsageError);
}
