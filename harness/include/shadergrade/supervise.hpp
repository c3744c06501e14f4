// Supervising the code a student hands in: whatever their shader does, the
// grade comes back. Four parts, each for one way a shader can stop a check:
// - the watchdog ends a process whose compile or render never returns;
// - the relaunch goes on after a crash or a timeout in a fresh process, with
//   that task settled;
// - child processes run a check (or a whole student) with time, memory and
//   file limits, in a process group of their own;
// - the check server's client lets a batch worker hand students to one
//   prepared process that forks a child per student.
// The exit codes and markers the processes share are in protocol.hpp.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shadergrade/pipeline.hpp"
#include "shadergrade/protocol.hpp"

namespace sg {

// --- the watchdog ------------------------------------------------------------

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
  // `render_limit` (0: the same as `limit_seconds`) bounds one draw of the
  // student's own shaders more tightly than compiles and the sheet's
  // renders: those scenes draw in milliseconds, so one that takes seconds
  // holds a loop that does not end (llvmpipe stops such a loop only after
  // 65535 iterations per pixel, some 20 s later, and draws what it left).
  // Where the validation found such a loop in them, the bound is 1 s.
  Watchdog(const Grader& grader, double limit_seconds, double task_limit_seconds = 0,
           GiveUp give_up = {}, double render_limit_seconds = 0);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  void watch();

  const Grader& grader_;
  const double limit_;
  const double task_limit_;
  const double render_limit_;
  const GiveUp give_up_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

// --- the relaunch ------------------------------------------------------------
//
// When a student's shader hangs the renderer or crashes the process, the
// check cannot go on in that process: a thread stuck in the driver never
// returns, and after a SIGSEGV nothing is safe. So `check` starts itself
// again, with the same arguments plus `--settled TASK=VERDICT:DETAIL`: the
// new process gives that task its verdict without running it and grades
// every other task. Each relaunch settles one more task, so they end.

// Reads this process's command line and installs the crash handler; after
// it, a crash during a task (SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT)
// relaunches with that task settled as `crash`. `grader` must outlive the
// check. Without a readable /proc/self/cmdline it does nothing.
void arm_relaunch(const Grader& grader);

// Relaunches with `task` settled as `timeout`; returns only when that is
// not possible (never armed, or exec failed). Safe from any thread.
void relaunch_after_timeout(const std::string& task, const std::string& detail);

// The --settled values, "phong=timeout:stopped after 10 s" and
// "phong=crash:11", as the grader takes them; `errors` gets the malformed.
std::map<std::string, Grader::Settled> parse_settled(const std::vector<std::string>& values,
                                                     std::vector<std::string>& errors);

// --- child processes ---------------------------------------------------------

// What a child may use. The resource limits are setrlimit's; 0 means none.
struct ChildLimits {
  double wall_seconds = 60;            // killed (with its process group) after this
  std::size_t memory_bytes = 0;        // address-space limit (RLIMIT_AS)
  std::size_t output_bytes = 1 << 16;  // stdout and stderr kept, the rest dropped
  // A backstop behind the wall clock: a child that escapes its parent's
  // watch (the parent killed) still ends, with SIGXCPU.
  double cpu_seconds = 0;      // RLIMIT_CPU, summed over the child's threads
  std::size_t file_bytes = 0;  // RLIMIT_FSIZE: no file it writes grows past this
  std::size_t open_files = 0;  // RLIMIT_NOFILE
  std::size_t processes = 0;   // RLIMIT_NPROC: counts the user's threads, all of them
  // Run in a fresh temporary folder (the working directory and TMPDIR,
  // removed afterwards) and in a network namespace of its own, which has no
  // interface but a downed loopback, where the system allows one (see
  // isolation_support()). Paths handed to an isolated child must be absolute.
  bool isolate = false;
};

// What isolation this system grants a child, found by trying it once.
struct IsolationSupport {
  bool network_namespace = false;
  std::string how;  // "new network namespace", "user and network namespace", or why not
};
IsolationSupport isolation_support();

// The limits a batch gives each grading child: the wall clock and memory
// given, the others generous for a check and fatal for a runaway.
ChildLimits grading_limits(double wall_seconds, std::size_t memory_bytes);

struct ChildOutcome {
  bool started = false;  // false when fork or exec failed (see output)
  int exit_code = -1;    // when it exited
  int signal = 0;        // when a signal ended it
  bool killed_for_time = false;
  double seconds = 0;
  long max_rss_kb = 0;
  std::string output;  // stdout and stderr together, truncated to output_bytes
};

// Runs argv[0] (a path) with the arguments, in a process group of its own so
// that whatever it starts ends with it. Blocks until it ends. The child is
// killed when the thread that started it ends.
ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits);

// Runs `body` in a forked child under the same limits; its return value is
// the exit code. Only for a single-threaded caller: the child gets a copy
// of the caller's memory but none of its other threads, so a lock another
// thread held at the fork would stay locked in the child forever.
ChildOutcome run_forked(const std::function<int()>& body, const ChildLimits& limits);

// --- the check server (`shadergrade check --serve`) --------------------------
//
// One JSON object per line each way. The server first sends {"ready": true,
// "renderer": "..."} (or {"ready": false, "error": "..."}); then every
// request line gets one reply line, the outcome of the child that checked.

struct CheckRequest {
  std::filesystem::path student, out, json, grades;
  std::vector<std::string> tasks;  // empty: every task
  ChildLimits limits;
};

nlohmann::json to_json(const CheckRequest& request);
CheckRequest check_request_from_json(const nlohmann::json& message);
nlohmann::json to_json(const ChildOutcome& outcome);
ChildOutcome child_outcome_from_json(const nlohmann::json& message);

// A batch worker's end of a check server: started on the first check, and
// started again after it dies. Not thread-safe: one per worker.
class CheckServer {
 public:
  // `argv`: the server's command line (argv[0] a path).
  explicit CheckServer(std::vector<std::string> argv) : argv_(std::move(argv)) {}
  ~CheckServer() { stop(); }
  CheckServer(const CheckServer&) = delete;
  CheckServer& operator=(const CheckServer&) = delete;

  // The outcome of the check; `started` is false when no server could be
  // had or it failed mid-way (`why_not` says why), and the caller then
  // checks another way.
  ChildOutcome check(const CheckRequest& request);
  const std::string& why_not() const { return why_not_; }

 private:
  bool start();
  void stop();
  // The next line from the server, waiting at most `seconds`.
  std::optional<std::string> read_line(double seconds);

  std::vector<std::string> argv_;
  int pid_ = -1;
  int to_server_ = -1;
  int from_server_ = -1;
  std::string pending_;  // read but not yet returned
  std::string why_not_;
  int failed_starts_ = 0;
};

}  // namespace sg
