// Child processes with limits. Between fork() and exec() (or the body of a
// forked function) the child only calls async-signal-safe functions to set
// itself up: every allocation (the argv array) happens before the fork, so
// forking from a threaded program is safe for run_child.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "shadergrade/batch.hpp"

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

// In the child, before it runs anything: its own process group (so that a
// kill reaches whatever it starts), its limits, and its output into the pipe.
void enter_child(const ChildLimits& limits, int write_fd) {
  setpgid(0, 0);
  // Ends with the parent: a child must not outlive a killed batch.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (limits.memory_bytes > 0) {
    const rlimit as{limits.memory_bytes, limits.memory_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
  const rlimit no_core{0, 0};  // a crashing shader compiler must not fill the disk
  setrlimit(RLIMIT_CORE, &no_core);
  dup2(write_fd, STDOUT_FILENO);
  dup2(write_fd, STDERR_FILENO);
}

// In the parent: collects the child's output until it ends or its time is
// up, then reaps it and whatever is left of its process group.
ChildOutcome await_child(pid_t pid, int read_fd, Clock::time_point start,
                         const ChildLimits& limits) {
  ChildOutcome outcome;
  outcome.started = true;
  setpgid(pid, pid);  // also here, so that the kill below cannot race the child's own call
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(limits.wall_seconds));
  char buffer[4096];
  bool open = true;
  while (open) {
    const auto now = Clock::now();
    if (now >= deadline) {
      kill(-pid, SIGKILL);
      outcome.killed_for_time = true;
      break;
    }
    const int wait_ms = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1);
    pollfd p{read_fd, POLLIN, 0};
    const int ready = poll(&p, 1, std::min(wait_ms, 1000));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = read(read_fd, buffer, sizeof buffer);
    if (n <= 0) {
      open = false;  // the child closed its end: it is ending
    } else if (outcome.output.size() < limits.output_bytes) {
      outcome.output.append(buffer, static_cast<std::size_t>(n));
      if (outcome.output.size() > limits.output_bytes) outcome.output.resize(limits.output_bytes);
    }
  }
  close(read_fd);

  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  // Whatever the child left running in its group goes with it.
  kill(-pid, SIGKILL);
  outcome.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.max_rss_kb = usage.ru_maxrss;
  if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
  return outcome;
}

ChildOutcome not_started(const char* what) {
  ChildOutcome outcome;
  outcome.output = std::string("cannot start a child process: ") + what;
  return outcome;
}

}  // namespace

ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int pipe_fds[2];
  if (argv.empty()) return not_started("nothing to run");
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return not_started(std::strerror(errno));
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return not_started(std::strerror(errno));
  }
  if (pid == 0) {
    enter_child(limits, pipe_fds[1]);
    execv(args[0], args.data());
    static const char kMessage[] = "exec failed\n";
    (void)!write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    _exit(127);
  }
  close(pipe_fds[1]);
  return await_child(pid, pipe_fds[0], start, limits);
}

ChildOutcome run_forked(const std::function<int()>& body, const ChildLimits& limits) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return not_started(std::strerror(errno));
  std::cout.flush();  // nothing buffered may be written twice
  std::fflush(nullptr);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return not_started(std::strerror(errno));
  }
  if (pid == 0) {
    close(pipe_fds[0]);
    enter_child(limits, pipe_fds[1]);
    int code = 70;  // EX_SOFTWARE: the body threw
    try {
      code = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "error: unknown exception\n");
    }
    std::cout.flush();
    std::fflush(nullptr);
    // Not exit(): the parent's static objects are the parent's to destroy.
    _exit(code);
  }
  close(pipe_fds[1]);
  return await_child(pid, pipe_fds[0], start, limits);
}

}  // namespace sg
