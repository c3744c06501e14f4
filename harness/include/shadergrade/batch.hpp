// Batch grading: every submission of a course graded in child processes of
// its own (supervise.hpp), with a time and a memory limit, results journaled
// as they finish so that a killed run resumes, and the gradebook written at
// the end.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/protocol.hpp"
#include "shadergrade/supervise.hpp"

namespace sg {

// --- grades ------------------------------------------------------------------

struct TaskGrade {
  std::string task;
  Verdict verdict = Verdict::error;
  double points = 0;
  double max_points = 0;
  std::vector<std::string> failing_scenes;
  std::vector<std::string> mistakes;  // diagnosed known mistakes, each once
  std::string message;                // why, for error, timeout and crash
  // How the task's files were found and what the editor left in them
  // ("Phong.frag for phong.frag", "BOM in phong.vert"): protocol's
  // GradedTask::submission.
  std::vector<std::string> submission;
};

struct StudentGrade {
  std::string id;
  std::string source;        // the entry in the submissions folder
  std::string content_hash;  // of the submission's files
  std::vector<TaskGrade> tasks;
  std::string problem;  // a submission that could not be graded at all (unpacking)
  double seconds = 0;
  long max_rss_kb = 0;
  double total() const;
};

// The grade of a task whose child did not end normally: past its time or
// CPU limit (timeout), out of memory or over the file-size limit (error),
// killed by any other signal (crash, naming the signal). Nothing when the
// child exited on its own, and its grades file tells.
std::optional<TaskGrade> abnormal_end(const ChildOutcome& outcome, const std::string& task,
                                      double max_points, double task_time_limit,
                                      std::size_t memory_limit);

nlohmann::json to_json(const StudentGrade& grade);
StudentGrade student_grade_from_json(const nlohmann::json& j);

// Reads a child's --grades file into task grades.
std::vector<TaskGrade> task_grades_from_check(const nlohmann::json& check);

// --- the journal ---------------------------------------------------------------

// One JSON line per graded submission, appended and flushed as each ends, so
// that a run killed at any point loses at most the submissions in flight.
// Keyed by id, content hash and the sheet's version: a changed submission
// or sheet is graded again.
class Journal {
 public:
  Journal(std::filesystem::path file, std::string sheet_key);
  // Loads the entries written so far; a torn last line (a kill mid-write) is ignored.
  void load();
  const StudentGrade* find(const std::string& id, const std::string& content_hash) const;
  // The newest entry of every student, sorted by id.
  std::vector<StudentGrade> latest() const;
  Diagnostics append(const StudentGrade& grade);

 private:
  std::filesystem::path file_;
  std::string sheet_key_;
  std::vector<StudentGrade> entries_;
};

// --- the gradebook -------------------------------------------------------------

// gradebook.csv in the layout Moodle's grade import reads: the identifier
// column (its header the tutor chooses, mapped in the import form to a user
// field), one column per task, and the total; rows sorted by identifier.
std::string gradebook_csv(const std::vector<StudentGrade>& grades,
                          const std::vector<std::string>& task_ids, const std::string& id_column);

// tasks.csv: a row per student and task with verdict, points, the failing
// scenes and the diagnosed mistakes.
std::string task_details_csv(const std::vector<StudentGrade>& grades);

// summary.html: the score distribution, the pass rate and verdicts per
// task with the scenes that fail most, the most frequent diagnosed
// mistakes, and the slowest submissions.
std::string summary_html(const std::vector<StudentGrade>& grades,
                         const std::vector<std::string>& task_ids,
                         const std::map<std::string, double>& task_points,
                         const std::string& title);

// The newest entry of every student in a journal, whatever sheet it was
// graded with (for comparing a regrade with an earlier run).
std::vector<StudentGrade> read_journal(const std::filesystem::path& file);

// What moved between two runs: every student whose points or verdicts
// changed, with the tasks, their verdicts before and after, and the scenes
// that now fail or pass; new and vanished students too. Starts with the count.
std::string grade_diff(const std::vector<StudentGrade>& before,
                       const std::vector<StudentGrade>& after);

// A CSV field, quoted when it needs to be.
std::string csv_field(const std::string& text);

}  // namespace sg

// --- the batch -------------------------------------------------------------------

namespace sg {

struct BatchOptions {
  std::filesystem::path submissions;  // one entry per student
  std::filesystem::path sheet;        // the spec the children grade with
  std::filesystem::path out;          // gradebook, journal, one folder per student
  std::string program;                // the shadergrade binary the children run
  int jobs = 2;
  // The children's --backend and --driver: every submission renders alike.
  std::string backend = "auto";
  std::string gallium_driver;
  double task_time_limit = 30;            // seconds one task of one student may take
  std::size_t memory_limit = 3ull << 30;  // bytes of address space per child
  int shard_index = 0;                    // grade every shard_count-th submission
  int shard_count = 1;
  std::vector<std::string> task_ids;          // the sheet's tasks, in order
  std::map<std::string, double> task_points;  // their points
  std::string sheet_key;                      // what the journal keys results by
  std::string id_column = "ID number";
  std::string title = "Grades";  // of summary.html
  // The reference solutions: graded once before the batch, so that their
  // renders are in the shared cache before any student needs them (and a
  // broken reference stops the batch instead of failing everyone).
  std::filesystem::path reference_dir;
};

struct BatchProgress {
  int done = 0;
  int total = 0;
  int from_journal = 0;
  std::string last_id;
  double elapsed_seconds = 0;
};

struct BatchResult {
  std::vector<StudentGrade> grades;  // sorted by id
  Diagnostics diagnostics;           // stray entries, unreadable submissions, write errors
  int graded = 0;                    // graded in this run
  int from_journal = 0;              // taken from an earlier, interrupted run
  IsolationSupport isolation;        // what the children got
};

// Children that run in a folder of their own show paths relative to the
// folder this variable names (the batch's working directory); see
// display_path in pipeline.hpp.
inline constexpr const char* kDisplayBaseVariable = "SHADERGRADE_DISPLAY_BASE";

// Grades every submission (of this shard) and writes out/gradebook.csv,
// out/tasks.csv and out/students/<id>/. `progress` is called after each
// submission, from the thread that graded it, one call at a time.
BatchResult grade_batch(const BatchOptions& options,
                        const std::function<void(const BatchProgress&)>& progress);

// Combines the outputs of several shards (their journals) into one
// gradebook.csv and tasks.csv in `options.out`: the newest result of each
// student for this sheet. A student graded by two shards is an error.
BatchResult merge_batches(const std::vector<std::filesystem::path>& shard_outs,
                          const BatchOptions& options);

}  // namespace sg
