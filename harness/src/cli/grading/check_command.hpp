// `shadergrade check` in two halves: preparing a grader for a sheet, and
// checking one student with it. The check command does both once; its
// `--serve` mode (what `shadergrade grade` runs) prepares once and checks
// many students, each in a child process forked from the prepared one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"

namespace sg::cli {

// Everything about one student's check.
struct CheckRun {
  std::string student;
  std::vector<std::string> tasks;
  std::string out = "out";
  std::string json;
  std::string grades;
  bool html = false;
  std::string html_file;  // default: OUT/report.html
  std::string junit;
  std::string classroom;     // GitHub Classroom's runner result (base64 of JSON)
  std::string prairielearn;  // PrairieLearn's results.json
  std::string language = "en";
  bool quiet = false;
  bool github = false;  // on GitHub Actions: annotations and a step summary
  std::string images = "failing";
  std::string color = "auto";
  bool verbose = false;
  bool conceal_hidden = false;
  double time_limit = 60;  // one compile or render
  double task_time_limit = 0;
  double render_time_limit = 5;  // one draw of the student's shaders (Watchdog)
  // Start again without a task that hangs or crashes the process (see
  // supervise.hpp); off in a batch, which retries each task itself.
  bool relaunch = false;
  std::vector<std::string> settled;  // --settled values of an earlier process
};

struct CheckOptions {
  CommonOptions common;
  CheckRun run;
  std::string cache;
  bool baked = false;
  bool no_cache = false;
  bool serve = false;
  bool watch = false;
  bool no_relaunch = false;
};

GraderOptions check_grader_options(const CheckOptions& opt, const SheetSpec& sheet);

// Which scenes get diff images (--images).
ImagePolicy image_policy(const CheckRun& run);

// The tasks an earlier process settled (--settled); false, said on stderr,
// when a value is malformed.
bool settled_tasks(const CheckRun& run, std::map<std::string, Grader::Settled>& settled);

// Grades the student, prints the report and writes the files `run` names.
// Returns the exit code of `shadergrade check`.
int check_student(Grader& grader, const CheckRun& run);

// `check --watch` (check_watch.cpp): checks the student, then again each
// task whose files are saved, until standard input says q or ends.
int watch_checks(Grader& grader, const CheckRun& run);

// The server of `check --serve` (check_server.cpp): answers one request
// line on standard input with one reply line on standard output, until
// standard input ends.
int serve_checks(Grader& grader, const CheckRun& defaults);

}  // namespace sg::cli
