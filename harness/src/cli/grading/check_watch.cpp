// `shadergrade check --watch`: the check kept open while a student edits,
// for a terminal without a display (WSL, SSH, a lab machine). One grader
// lives for the whole session, so a save costs only the changed task's
// compiles, renders and comparisons: its backend, the references and the
// unchanged tasks' results stay.
//
// The student's folder is watched with inotify, and with it each folder
// below where a task's files were found. An editor's save is one or
// more events (a write, or a new file renamed over the old one); those that
// arrive within a short settle time are taken together, mapped to the tasks
// whose shader files they name, and only those tasks are checked again.
// After each check the compact summary (the tasks' verdicts and the total)
// is drawn anew; Enter prints the last full report, q and Enter (or the end
// of standard input) ends the session. The summary comes first: matching a
// failing render against the known mistakes, which the summary does not
// show, costs more than the check itself, so it runs after the summary is on
// screen and before the next save is read.
//
// A shader that hangs or crashes the renderer ends this process as it
// would end a plain check; the relaunch starts the watch again with that
// task settled, and the next save of its files checks it afresh.

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>

#include "grading/check_command.hpp"
#include "grading/save_watch.hpp"
#include "shadergrade/lang.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/supervise.hpp"
#include "shadergrade/task_files.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

// Events closer together than this are one save (an editor's write, rename
// and attribute change come within a few milliseconds).
constexpr int kSettleMilliseconds = 30;

// The tasks whose vertex or fragment file is `name` (match_task_file).
std::set<std::string> tasks_of_file(const SheetSpec& sheet, const std::string& name,
                                    const std::vector<std::string>& selected) {
  std::set<std::string> out;
  for (const TaskSpec& task : sheet.tasks) {
    if (!selected.empty() &&
        std::find(selected.begin(), selected.end(), task.id) == selected.end()) {
      continue;
    }
    // Under the names the check finds the task's files by, so that a save
    // of Phong.frag or phong.fs is seen as well.
    if (task.vertex_file == name || task.fragment_file == name ||
        match_task_file(name, fs::path(task.vertex_file).filename().string()) ||
        match_task_file(name, fs::path(task.fragment_file).filename().string())) {
      out.insert(task.id);
    }
  }
  return out;
}

// Reads every pending event of the watch and adds the tasks they touch.
bool read_events(SaveWatch& watch, const SheetSpec& sheet, const std::vector<std::string>& selected,
                 std::set<std::string>& changed) {
  std::set<std::string> names;
  const bool ok = watch.read(names);
  for (const std::string& name : names) {
    for (const std::string& task : tasks_of_file(sheet, name, selected)) changed.insert(task);
  }
  return ok;
}

// Adds to the watch the folders below the student's where the selected
// tasks' files are (find_task_files, as the check finds them): a repository
// checked out whole keeps them in student/<sheet>/, and a save there is a
// save of the task. Looked for again after each check, so a folder the
// student moves the files into is watched from the next save on.
void watch_task_folders(SaveWatch& watch, const SheetSpec& sheet, const fs::path& student,
                        const std::vector<std::string>& selected) {
  for (const TaskSpec& task : sheet.tasks) {
    if (!selected.empty() &&
        std::find(selected.begin(), selected.end(), task.id) == selected.end()) {
      continue;
    }
    for (const TaskFilePlace& place :
         find_task_files(student, task.vertex_file, task.fragment_file, sheet.id)) {
      if (!place.relative.empty()) watch.also(place.folder);
    }
  }
}

// The tasks of `fresh` replace theirs in `last`, in the sheet's order.
void merge(CheckResult& last, CheckResult fresh) {
  for (TaskResult& task : fresh.tasks) {
    auto it = std::find_if(last.tasks.begin(), last.tasks.end(),
                           [&](const TaskResult& t) { return t.task_id == task.task_id; });
    if (it != last.tasks.end()) *it = std::move(task);
  }
  last.diagnostics = std::move(fresh.diagnostics);
  last.renderer = fresh.renderer;
  last.backend = fresh.backend;
}

class Session {
 public:
  Session(Grader& grader, const CheckRun& run) : grader_(grader), run_(run) {
    terminal_.color = use_color(run.color);
    terminal_.language = run.language;
    terminal_.verbose = run.verbose;
    redraw_ = isatty(STDOUT_FILENO) == 1;
  }

  int run(const std::map<std::string, Grader::Settled>& settled) {
    SaveWatch watch(run_.student, WatchFor::every_step);
    if (!watch.ok()) {
      std::cerr << "error: cannot watch " << run_.student << ": " << watch.error() << "\n";
      return kExitSetup;
    }
    const int fd = watch.fd();
    last_ = checked(run_.tasks, settled);
    watch_task_folders(watch, grader_.sheet(), run_.student, run_.tasks);
    show({});
    explain(last_);
    for (bool watching = true; watching;) {
      std::array<pollfd, 2> waits = {pollfd{fd, POLLIN, 0}, pollfd{STDIN_FILENO, POLLIN, 0}};
      if (poll(waits.data(), waits.size(), -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      if (waits[1].revents & (POLLIN | POLLHUP)) watching = answer_input();
      if (waits[0].revents & POLLIN) {
        std::set<std::string> changed;
        if (!read_events(watch, grader_.sheet(), run_.tasks, changed)) break;
        // Let the rest of the save arrive.
        while (poll(waits.data(), 1, kSettleMilliseconds) > 0) {
          read_events(watch, grader_.sheet(), run_.tasks, changed);
        }
        if (changed.empty()) continue;
        const std::vector<std::string> tasks(changed.begin(), changed.end());
        CheckResult fresh = checked(tasks, {});
        watch_task_folders(watch, grader_.sheet(), run_.student, run_.tasks);
        merge(last_, fresh);
        show(changed);
        explain(fresh);
        merge(last_, std::move(fresh));
      }
    }
    return last_.all_passed() ? kExitPass : kExitFail;
  }

 private:
  CheckResult checked(const std::vector<std::string>& tasks,
                      const std::map<std::string, Grader::Settled>& settled) {
    Watchdog::GiveUp give_up;
    if (run_.relaunch) {
      give_up = [](const std::string& task, const std::string& why) {
        std::fprintf(stderr, "Watching again in a fresh process.\n");
        relaunch_after_timeout(task, why);
      };
    }
    const auto started = std::chrono::steady_clock::now();
    CheckResult result = [&] {
      Watchdog watchdog(grader_, run_.time_limit, run_.task_time_limit, give_up,
                        run_.render_time_limit);
      return grader_.check(run_.student, tasks, settled);
    }();
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  }

  // The known mistakes each failing scene resembles (the grader was made
  // without its diagnosis, see run_check), then the images.
  void explain(CheckResult& result) {
    {
      Watchdog watchdog(grader_, run_.time_limit, run_.task_time_limit, {});
      for (TaskResult& task_result : result.tasks) {
        if (const TaskSpec* task = grader_.sheet().find_task(task_result.task_id)) {
          grader_.diagnose_failing_scenes(*task, task_result);
        }
      }
    }
    grader_.warn_of_broken_catalogue(result);
    ImageIndex fresh;
    print_diagnostics(write_scene_images(result, run_.out, image_policy(run_), fresh));
    for (auto& [key, paths] : fresh) images_[key] = paths;
  }

  // The compact summary, drawn over the last one on a terminal.
  void show(const std::set<std::string>& changed) {
    TerminalOptions compact = terminal_;
    compact.quiet = true;
    if (redraw_) std::cout << "\x1b[H\x1b[2J";
    std::cout << terminal_report(last_, grader_.sheet(), images_, compact);
    if (!changed.empty()) {
      std::string names;
      for (const std::string& task : changed) names += (names.empty() ? "" : ", ") + task;
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.2f", seconds_);
      std::cout << lang::catalogue(run_.language)(
                       "watch.checked_again", {{"tasks", names}, {"seconds", seconds}})
                << "\n";
    }
    prompt();
  }

  // What standard input holds now, line by line (read from the descriptor,
  // which poll watches, not through a buffered stream): an empty line
  // prints the full report, q ends the session, and so does the end of it.
  bool answer_input() {
    std::array<char, 256> buffer{};
    const ssize_t length = read(STDIN_FILENO, buffer.data(), buffer.size());
    if (length < 0) return errno == EINTR || errno == EAGAIN;
    if (length == 0) return false;
    input_.append(buffer.data(), static_cast<std::size_t>(length));
    for (std::size_t end; (end = input_.find('\n')) != std::string::npos;) {
      const std::string line = input_.substr(0, end);
      input_.erase(0, end + 1);
      if (line == "q" || line == "quit") return false;
      if (redraw_) std::cout << "\x1b[H\x1b[2J";
      std::cout << terminal_report(last_, grader_.sheet(), images_, terminal_);
      prompt();
    }
    return true;
  }

  void prompt() const {
    std::cout << lang::catalogue(run_.language)("watch.prompt", {{"folder", run_.student}})
              << std::endl;
  }

  Grader& grader_;
  const CheckRun& run_;
  TerminalOptions terminal_;
  bool redraw_ = false;
  CheckResult last_;
  ImageIndex images_;
  double seconds_ = 0;
  std::string input_;  // standard input not yet ended by a newline
};

}  // namespace

int watch_checks(Grader& grader, const CheckRun& run) {
  std::map<std::string, Grader::Settled> settled;
  if (!settled_tasks(run, settled)) return kExitSetup;
  std::error_code ec;
  if (!fs::is_directory(run.student, ec)) {
    std::cerr << "error: " << run.student << " is not a folder to watch\n";
    return kExitSetup;
  }
  if (run.relaunch) arm_relaunch(grader);
  return Session(grader, run).run(settled);
}

}  // namespace sg::cli
