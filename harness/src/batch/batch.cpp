#include "shadergrade/batch.hpp"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include "shadergrade/files.hpp"
#include "shadergrade/submissions.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

// What the child's exit says about one task (or all, when tasks is empty).
std::string describe_signal(int signal) {
  const char* name = strsignal(signal);
  return "ended by signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : "");
}

// The last lines of a child's output, for a message.
std::string tail(const std::string& output, std::size_t lines = 6) {
  std::size_t at = output.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) {
    const std::size_t nl = output.rfind('\n', at - 1);
    if (nl == std::string::npos) return output;
    at = nl;
    if (n == lines) return output.substr(at + 1);
  }
  return output;
}

// Without the child's own words: which scene it had reached depends on
// the machine's speed, and the same inputs must give the same results.
std::string timeout_message(double task_time_limit) {
  return "stopped at the time limit of " + std::to_string(static_cast<int>(task_time_limit)) +
         " s per task: does a loop in the shader never end?";
}

bool ran_out_of_memory(const ChildOutcome& o) {
  return protocol::reports_out_of_memory(o.output);
}

class Grading {
 public:
  explicit Grading(const BatchOptions& options) : options_(options) {}

  // The full result of a student's check, hidden scenes named: the
  // tutor's, so it lies beside the students' folders, not in one. (The
  // folder is made once, by grade_batch.)
  fs::path grades_file(const fs::path& student_out) const {
    return options_.out / "grades" / (student_out.filename().string() + ".json");
  }

  // What every check of the batch is run with, in a child of its own or in
  // the check server.
  std::vector<std::string> common_arguments() const {
    std::vector<std::string> argv = common_flags();
    argv.insert(argv.end(), {"--backend", options_.backend});
    if (!options_.gallium_driver.empty())
      argv.insert(argv.end(), {"--driver", options_.gallium_driver});
    return argv;
  }

  std::vector<std::string> common_flags() const {
    return {"--sheet",
            options_.sheet.string(),
            "--cache",
            (options_.out / ".cache").string(),
            "--color",
            "never",
            "--conceal-hidden",
            "--no-relaunch",  // a batch retries each task in a child of its own
            "--html",         // the student's folder gets its report.html
            "--threads",
            "1",
            "--time-limit",
            std::to_string(options_.task_time_limit),
            "--task-time-limit",
            std::to_string(options_.task_time_limit)};
  }

  std::vector<std::string> server_arguments() const {
    std::vector<std::string> argv = {options_.program, "check", "--serve"};
    for (auto& a : common_arguments()) argv.push_back(std::move(a));
    return argv;
  }

  std::vector<std::string> check_arguments(const CheckRequest& request) const {
    std::vector<std::string> argv = {options_.program, "check",
                                     "--student",      request.student.string(),
                                     "--out",          request.out.string(),
                                     "--json",         request.json.string(),
                                     "--grades",       request.grades.string()};
    for (auto& a : common_arguments()) argv.push_back(std::move(a));
    for (const auto& task : request.tasks) {
      argv.push_back("--task");
      argv.push_back(task);
    }
    return argv;
  }

  CheckRequest request(const fs::path& student, const fs::path& out, const std::string& task,
                       int tasks) const {
    CheckRequest r;
    r.student = student;
    r.out = out;
    r.json = out / "results.json";
    r.grades = grades_file(out);
    if (!task.empty()) r.tasks = {task};
    r.limits = limits(tasks);
    return r;
  }

  // One check, in the worker's check server when it has one (a child forked
  // from a prepared process), else in a fresh process. Both run the same
  // check with the same limits.
  ChildOutcome run_check(CheckServer* server, const CheckRequest& request) const {
    if (server) {
      ChildOutcome o = server->check(request);
      if (o.started) return o;
    }
    return run_child(check_arguments(request), request.limits);
  }

  ChildLimits limits(int tasks) const {
    // The child's own watchdog stops a stuck task first, with a message;
    // the wall clock is the backstop for a child that cannot even run it.
    return grading_limits(options_.task_time_limit * tasks + 15, options_.memory_limit);
  }

  // One child for every task: the fast path. When it ends abnormally, the
  // task that ran out of time (named by the child's watchdog) is recorded
  // in `timed_out` and false returned.
  bool grade_all(CheckServer* server, const fs::path& student, const fs::path& out,
                 StudentGrade& grade, std::vector<TaskGrade>& timed_out) const {
    std::error_code ec;
    fs::remove(grades_file(out), ec);
    const ChildOutcome o =
        run_check(server, request(student, out, "", static_cast<int>(options_.task_ids.size())));
    grade.seconds += o.seconds;
    grade.max_rss_kb = std::max(grade.max_rss_kb, o.max_rss_kb);
    if (o.exit_code == protocol::kExitTimeout) {
      if (const auto task = protocol::timed_out_task(o.output)) {
        TaskGrade t;
        t.task = *task;
        t.verdict = Verdict::timeout;
        t.max_points = max_points(t.task);
        t.message = timeout_message(options_.task_time_limit);
        timed_out.push_back(std::move(t));
      }
      return false;
    }
    if (!o.started || o.signal != 0 || o.killed_for_time ||
        (o.exit_code != protocol::kExitPass && o.exit_code != protocol::kExitFail)) {
      return false;
    }
    auto text = read_file(grades_file(out));
    if (!text) return false;
    auto j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded()) return false;
    grade.tasks = task_grades_from_check(j);
    (void)write_file_atomically(out / "feedback.txt", {o.output});
    return true;
  }

  // One child per task, after the fast path ended abnormally: a crash or a
  // timeout then costs only the task that caused it.
  void grade_each(CheckServer* server, const fs::path& student, const fs::path& out,
                  StudentGrade& grade, const std::vector<TaskGrade>& known) const {
    grade.tasks.clear();
    std::string feedback;
    for (const std::string& task : options_.task_ids) {
      auto settled = std::find_if(known.begin(), known.end(),
                                  [&](const TaskGrade& t) { return t.task == task; });
      if (settled != known.end()) {
        grade.tasks.push_back(*settled);
        continue;
      }
      std::error_code ec;
      fs::remove(grades_file(out), ec);
      const ChildOutcome o = run_check(server, request(student, out, task, 1));
      grade.seconds += o.seconds;
      grade.max_rss_kb = std::max(grade.max_rss_kb, o.max_rss_kb);
      feedback += o.output;
      if (auto abnormal = abnormal_end(o, task, max_points(task), options_.task_time_limit,
                                       options_.memory_limit)) {
        grade.tasks.push_back(std::move(*abnormal));
        continue;
      }
      TaskGrade t;
      t.task = task;
      t.max_points = max_points(task);
      if (auto text = read_file(grades_file(out))) {
        auto j = nlohmann::json::parse(*text, nullptr, false);
        auto tasks = j.is_discarded() ? std::vector<TaskGrade>() : task_grades_from_check(j);
        if (tasks.size() == 1) {
          grade.tasks.push_back(tasks.front());
          continue;
        }
        t.verdict = Verdict::error;
        t.message = "unreadable result: " + tail(o.output, 3);
      } else {
        t.verdict = Verdict::error;
        t.message = "exit code " + std::to_string(o.exit_code) + ": " + tail(o.output, 3);
      }
      grade.tasks.push_back(std::move(t));
    }
    (void)write_file_atomically(out / "feedback.txt", {feedback});
  }

  double max_points(const std::string& task) const {
    auto it = options_.task_points.find(task);
    return it == options_.task_points.end() ? 0.0 : it->second;
  }

 private:
  const BatchOptions& options_;
};

// gradebook.csv, tasks.csv and summary.html from the grades of a run.
void write_outputs(const BatchOptions& options, BatchResult& result) {
  result.diagnostics.append(
      write_file_atomically(options.out / "gradebook.csv",
                            {gradebook_csv(result.grades, options.task_ids, options.id_column)}));
  result.diagnostics.append(
      write_file_atomically(options.out / "tasks.csv", {task_details_csv(result.grades)}));
  result.diagnostics.append(write_file_atomically(
      options.out / "summary.html",
      {summary_html(result.grades, options.task_ids, options.task_points, options.title)}));
}

}  // namespace

std::optional<TaskGrade> abnormal_end(const ChildOutcome& o, const std::string& task,
                                      double max_points, double task_time_limit,
                                      std::size_t memory_limit) {
  TaskGrade t;
  t.task = task;
  t.max_points = max_points;
  if (o.killed_for_time || o.exit_code == protocol::kExitTimeout) {
    t.verdict = Verdict::timeout;
    t.message = timeout_message(task_time_limit);
  } else if (o.signal == SIGXCPU) {
    t.verdict = Verdict::timeout;
    t.message = "used up the CPU time allowed for this task: does a loop in the shader never end?";
  } else if (o.signal == SIGXFSZ) {
    t.verdict = Verdict::error;
    t.message = "the grader wrote a file over the size limit on this task: " + tail(o.output, 3);
  } else if (ran_out_of_memory(o)) {
    t.verdict = Verdict::error;
    t.message = "ran out of memory (limit " + std::to_string(memory_limit >> 20) +
                " MiB): " + tail(o.output, 3);
  } else if (o.signal != 0) {
    t.verdict = Verdict::crash;
    t.message = "the grader " + describe_signal(o.signal) + " on this task: " + tail(o.output, 3);
  } else {
    return std::nullopt;
  }
  return t;
}

namespace {

// The children run in folders of their own, so every path they are handed
// must be absolute; messages still name files relative to where the tutor
// started the batch (see display_path).
BatchOptions with_absolute_paths(BatchOptions options) {
  std::error_code ec;
  for (fs::path* p : {&options.submissions, &options.sheet, &options.out, &options.reference_dir}) {
    if (!p->empty()) *p = fs::absolute(*p, ec).lexically_normal();
  }
  if (!options.program.empty()) {
    options.program = fs::absolute(options.program, ec).lexically_normal().string();
  }
  if (std::getenv(kDisplayBaseVariable) == nullptr) {
    setenv(kDisplayBaseVariable, fs::current_path(ec).c_str(), 0);
  }
  return options;
}

}  // namespace

BatchResult grade_batch(const BatchOptions& given_options,
                        const std::function<void(const BatchProgress&)>& progress) {
  BatchResult result;
  const BatchOptions options = with_absolute_paths(given_options);
  result.isolation = isolation_support();
  auto found = discover_submissions(options.submissions);
  result.diagnostics.append(found.diagnostics());
  if (!found) return result;
  std::vector<Submission> submissions;
  for (std::size_t i = 0; i < found->size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(options.shard_count)) ==
        options.shard_index) {
      submissions.push_back((*found)[i]);
    }
  }

  std::error_code ec;
  fs::create_directories(options.out / "students", ec);
  fs::create_directories(options.out / "grades", ec);
  Grading grading(options);
  if (!options.reference_dir.empty() && fs::is_directory(options.reference_dir, ec)) {
    const fs::path out = options.out / ".reference-check";
    const CheckRequest request =
        grading.request(options.reference_dir, out, "", static_cast<int>(options.task_ids.size()));
    auto argv = grading.check_arguments(request);
    argv.push_back("--images");
    argv.push_back("none");
    // Also fills the cache with the references, which the check servers
    // then read once each.
    const ChildOutcome o = run_child(argv, request.limits);
    if (o.exit_code != 0) {
      result.diagnostics.error(options.reference_dir.generic_string(), 0,
                               "the reference solutions do not pass their own sheet, so no "
                               "student is graded:\n" +
                                   tail(o.output, 12));
      return result;
    }
  }
  Journal journal(options.out / "journal.jsonl", options.sheet_key);
  journal.load();

  std::vector<StudentGrade> grades(submissions.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // the journal, the progress callback, the diagnostics
  BatchProgress state;
  state.total = static_cast<int>(submissions.size());
  const auto started = std::chrono::steady_clock::now();

  auto worker = [&] {
    CheckServer server(grading.server_arguments());
    for (std::size_t i = next++; i < submissions.size(); i = next++) {
      const Submission& s = submissions[i];
      StudentGrade& grade = grades[i];
      grade.id = s.id;
      grade.source = s.name;
      auto folder = unpack_submission(s, options.out / ".work");
      bool reused = false;
      if (!folder) {
        grade.problem = folder.diagnostics().to_string();
        grade.content_hash = "unreadable";
        for (const auto& task : options.task_ids) {
          grade.tasks.push_back(
              {task, Verdict::error, 0, grading.max_points(task), {}, {}, grade.problem, {}});
        }
      } else {
        grade.content_hash = submission_content_hash(*folder);
        const StudentGrade* earlier = nullptr;
        {
          std::lock_guard<std::mutex> lock(mutex);
          earlier = journal.find(s.id, grade.content_hash);
          if (earlier) grade = *earlier;
        }
        reused = earlier != nullptr;
        if (!reused) {
          const fs::path out = options.out / "students" / s.id;
          std::error_code created;  // this thread's own: `ec` belongs to the caller
          fs::create_directories(out, created);
          std::vector<TaskGrade> timed_out;
          if (!grading.grade_all(&server, *folder, out, grade, timed_out)) {
            grading.grade_each(&server, *folder, out, grade, timed_out);
          }
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (!reused) {
        result.diagnostics.append(journal.append(grade));
        ++result.graded;
      } else {
        ++result.from_journal;
      }
      ++state.done;
      state.from_journal = result.from_journal;
      state.last_id = s.id;
      state.elapsed_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (progress) progress(state);
    }
  };
  std::vector<std::thread> workers;
  for (int j = 1; j < std::max(1, options.jobs); ++j) workers.emplace_back(worker);
  worker();
  for (auto& t : workers) t.join();

  result.grades = grades;  // already in id order: discovery sorts
  write_outputs(options, result);
  return result;
}

BatchResult merge_batches(const std::vector<fs::path>& shard_outs, const BatchOptions& options) {
  BatchResult result;
  std::map<std::string, std::pair<StudentGrade, fs::path>> merged;
  for (const fs::path& dir : shard_outs) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / "journal.jsonl", ec)) {
      result.diagnostics.error(dir.generic_string(), 0,
                               "no journal.jsonl here: not the output of `shadergrade grade`");
      continue;
    }
    Journal journal(dir / "journal.jsonl", options.sheet_key);
    journal.load();
    const std::vector<StudentGrade> grades = journal.latest();
    if (grades.empty()) {
      result.diagnostics.warning(dir.generic_string(), 0,
                                 "no results for this sheet version in its journal");
    }
    for (const StudentGrade& g : grades) {
      auto [it, inserted] = merged.emplace(g.id, std::make_pair(g, dir));
      if (!inserted) {
        result.diagnostics.error(dir.generic_string(), 0,
                                 "student '" + g.id + "' was graded in " +
                                     it->second.second.generic_string() +
                                     " too: were the shards cut the same way?");
      }
    }
  }
  for (auto& [id, entry] : merged) result.grades.push_back(entry.first);
  result.from_journal = static_cast<int>(result.grades.size());
  std::error_code ec;
  fs::create_directories(options.out, ec);
  write_outputs(options, result);
  return result;
}

}  // namespace sg
