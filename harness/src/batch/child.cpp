// Child processes with limits. fork() in a threaded program is safe here
// because the child only calls async-signal-safe functions before exec:
// every allocation (the argv array) happens before the fork.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "shadergrade/batch.hpp"

namespace sg {

ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits) {
  ChildOutcome outcome;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int pipe_fds[2];
  if (argv.empty() || pipe2(pipe_fds, O_CLOEXEC) != 0) {
    outcome.output = "cannot start a child process: " + std::string(std::strerror(errno));
    return outcome;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    outcome.output = "cannot start a child process: " + std::string(std::strerror(errno));
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return outcome;
  }
  if (pid == 0) {
    setpgid(0, 0);
    if (limits.memory_bytes > 0) {
      const rlimit as{limits.memory_bytes, limits.memory_bytes};
      setrlimit(RLIMIT_AS, &as);
    }
    const rlimit no_core{0, 0};  // a crashing shader compiler must not fill the disk
    setrlimit(RLIMIT_CORE, &no_core);
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    execv(args[0], args.data());
    static const char kMessage[] = "exec failed\n";
    (void)!write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    _exit(127);
  }
  setpgid(pid, pid);  // also here, so that the kill below cannot race the child's own call
  close(pipe_fds[1]);
  outcome.started = true;

  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(limits.wall_seconds));
  char buffer[4096];
  bool open = true;
  while (open) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      kill(-pid, SIGKILL);
      outcome.killed_for_time = true;
      break;
    }
    const int wait_ms = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1);
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, std::min(wait_ms, 1000));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n <= 0) {
      open = false;  // the child closed its end: it is ending
    } else if (outcome.output.size() < limits.output_bytes) {
      outcome.output.append(buffer, static_cast<std::size_t>(n));
      if (outcome.output.size() > limits.output_bytes) outcome.output.resize(limits.output_bytes);
    }
  }
  close(pipe_fds[0]);

  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  // Whatever the child left running in its group goes with it.
  kill(-pid, SIGKILL);
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.max_rss_kb = usage.ru_maxrss;
  if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
  return outcome;
}

}  // namespace sg
