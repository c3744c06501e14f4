// What the processes of a batch say to each other, in one place: the
// verdicts and their names, the exit codes of `check`, the line its
// watchdog writes, and the grades file (`check --grades`), which a check
// writes and a batch reads back through this one writer and this one reader.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

enum class Verdict { pass, fail, error, timeout, crash, skipped };

// "pass", "fail", "error", "timeout", "crash", "skipped": the names in every
// report, gradebook and grades file.
const char* verdict_name(Verdict verdict);
std::optional<Verdict> verdict_from_name(std::string_view name);

namespace protocol {

// Exit codes of `check` (and of `grade` for its own setup): the README's
// "Exit codes" table.
inline constexpr int kExitPass = 0;     // every task passes
inline constexpr int kExitFail = 1;     // some task fails or does not build
inline constexpr int kExitSetup = 2;    // the sheet, a folder or an option is wrong
inline constexpr int kExitTimeout = 3;  // the watchdog stopped a task (named on stderr)

// The watchdog's last line before it exits with kExitTimeout.
std::string timeout_task_line(const std::string& task);
// The task that line names in a child's output, if any.
std::optional<std::string> timed_out_task(std::string_view output);

// Whether a child's output says it ran out of memory (an allocation that
// failed in the harness, the C library or the driver).
bool reports_out_of_memory(std::string_view output);

// The grades file.
struct GradedScene {
  std::string id;
  bool hidden = false;
  bool rendered = false;
  bool passed = false;
  double differing_share = 0;  // when rendered
  double mean_error = 0;       // when rendered
  std::string mistake;         // the diagnosed known mistake's id, or empty
};

struct GradedTask {
  std::string id;
  Verdict verdict = Verdict::error;
  double points = 0;
  double max_points = 0;
  std::vector<std::string> messages;
  // How the task's files were found and what the editor left in them
  // (TaskResult::submission_notes), for the tutor's tasks.csv.
  std::vector<std::string> submission;
  std::vector<GradedScene> scenes;
};

struct GradesFile {
  std::string sheet;
  std::string sheet_version;
  std::string renderer;
  nlohmann::json backend = nlohmann::json::object();
  double score = 0;
  double max_score = 0;
  std::vector<std::string> messages;
  std::vector<GradedTask> tasks;
};

nlohmann::json to_json(const GradesFile& grades);
// Nullopt for what is not a grades file (not an object, no task list); a
// task with an unknown verdict reads as an error.
std::optional<GradesFile> grades_from_json(const nlohmann::json& json);

}  // namespace protocol
}  // namespace sg
