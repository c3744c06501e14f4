// What the subcommands of `shadergrade` share: exit codes, options every
// command takes, the watchdog, and how a command registers itself.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/pipeline.hpp"

namespace sg::cli {

// Exit codes: 0 every task passes (compare: within tolerance; calibrate:
// every verdict right), 1 some task fails or does not build, 2 usage or
// setup error (bad spec, no renderer, a reference that cannot be had), 3 a
// compile or render ran past the time limit and the run was stopped (a
// batch marks that task `timeout`).
constexpr int kExitPass = protocol::kExitPass;
constexpr int kExitFail = protocol::kExitFail;
constexpr int kExitSetup = protocol::kExitSetup;
constexpr int kExitTimeout = protocol::kExitTimeout;

void print_diagnostics(const Diagnostics& diagnostics);

// Writes an output file atomically and prints what went wrong, if anything;
// true when it was written.
bool write_output(const std::filesystem::path& path, const std::string& text);

// "auto" colours a terminal unless NO_COLOR is set.
bool use_color(const std::string& mode);

// The sheet a command grades when --sheet is not given: exercises/sheet1, or
// where that is absent the only sheet under exercises/ (a student kit of
// another sheet holds just that one); with no exercises/ here, the same in
// the installed sheets (PREFIX/share/shadergrade/exercises).
std::string default_sheet();

struct CommonOptions {
  std::string sheet = default_sheet();
  std::string driver;
  std::string backend = "auto";
  int threads = 2;
  double time_limit = 60;
};

void add_common(CLI::App* app, CommonOptions& common);
GraderOptions grader_options(const CommonOptions& common);

// Stops the process when one step of the grader (a compile, a render) takes
// longer than the limit: a shader with an endless loop never returns from
// the driver, and a student's check must end with a message, not hang.
// (A batch of submissions wants each one in a child process instead.)
class Watchdog {
 public:
  // `task_limit` (0: none) bounds a whole task, all its compiles and renders.
  // `give_up` (may be empty) is called with the task and a sentence when
  // the limit is hit; when it returns, the process ends with kExitTimeout.
  using GiveUp = std::function<void(const std::string& task, const std::string& why)>;
  Watchdog(const Grader& grader, double limit_seconds, double task_limit_seconds = 0,
           GiveUp give_up = {})
      : grader_(grader),
        limit_(limit_seconds),
        task_limit_(task_limit_seconds),
        give_up_(std::move(give_up)),
        thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return done_; })) {
      const Grader::Activity now = grader_.activity();
      const auto clock = std::chrono::steady_clock::now();
      const double step = std::chrono::duration<double>(clock - now.since).count();
      const double task = std::chrono::duration<double>(clock - now.task_since).count();
      std::string why;  // the same words for the same shader on any machine
      if (!now.what.empty() && step > limit_) {
        std::fprintf(stderr,
                     "error: gave up after %.0f s %s: does a loop in the shader never end?\n",
                     limit_, now.what.c_str());
        why = "stopped after " + seconds(limit_) +
              " s, the time limit of one compile or render (--time-limit): does a loop in the "
              "shader never end, or is something in it huge (a large array, a loop the "
              "compiler unrolls)?";
      } else if (task_limit_ > 0 && !now.task.empty() && task > task_limit_) {
        std::fprintf(stderr,
                     "error: gave up on task '%s' after %.0f s, its time limit, %s: does a loop "
                     "in the shader run too long?\n",
                     now.task.c_str(), task_limit_, now.what.c_str());
        why = "stopped after " + seconds(task_limit_) +
              " s, the time limit of the whole task: does a loop in the shader run too long?";
      } else {
        continue;
      }
      if (give_up_ && !now.task.empty()) {
        std::fflush(stderr);
        give_up_(now.task, why);
      }
      std::fprintf(stderr,
                   "The tasks after it were not graded; check them alone with --task ID. "
                   "--time-limit sets the limit.\n");
      // For a batch, which task ran out of time, in a line of its own.
      if (!now.task.empty()) std::fputs(protocol::timeout_task_line(now.task).c_str(), stderr);
      std::fflush(stderr);
      std::_Exit(kExitTimeout);
    }
  }

  static std::string seconds(double s) { return std::to_string(static_cast<long>(s + 0.5)); }

  const Grader& grader_;
  const double limit_;
  const double task_limit_;
  const GiveUp give_up_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

// A subcommand registers its options on the app and returns what runs it.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_check_command(CLI::App& app);
Command add_bake_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_grade_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_kit_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_normalmap_command(CLI::App& app);
Command add_lean_command(CLI::App& app);
Command add_new_sheet_command(CLI::App& app);

}  // namespace sg::cli
