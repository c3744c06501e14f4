// Child processes with limits. Between fork() and exec() (or the body of a
// forked function) the child only calls async-signal-safe functions to set
// itself up: every allocation (the argv array) happens before the fork, so
// forking from a threaded program is safe for run_child.
#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "shadergrade/supervise.hpp"

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

// Everything a child's set-up needs that takes an allocation, made before
// the fork: after it, a child of a threaded parent may not allocate.
struct ChildSetup {
  std::string work_dir;  // fresh temporary folder; empty when not isolated
  std::string uid_map, gid_map;
  std::vector<std::string> environment;  // for exec: the parent's, with TMPDIR
  std::vector<char*> envp;
};

// How the child got its network namespace: set in the child, read by the
// probe in isolation_support().
const char* g_network_isolation = nullptr;

void write_proc_file(const char* path, const std::string& text) {
  const int fd = open(path, O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  (void)!write(fd, text.data(), text.size());
  close(fd);
}

// A network namespace of its own: directly when privileged, else inside a
// new user namespace that maps the user to itself (unprivileged user
// namespaces are on by default in Debian). Without the maps, files the child
// creates would belong to nobody and creating them would fail.
void leave_network(const ChildSetup& setup) {
  if (unshare(CLONE_NEWNET) == 0) {
    g_network_isolation = "new network namespace";
  } else if (unshare(CLONE_NEWUSER | CLONE_NEWNET) == 0) {
    write_proc_file("/proc/self/setgroups", "deny");
    write_proc_file("/proc/self/uid_map", setup.uid_map);
    write_proc_file("/proc/self/gid_map", setup.gid_map);
    g_network_isolation = "new user and network namespace";
  }
}

void limit(int resource, std::size_t value) {
  if (value == 0) return;
  const rlimit r{static_cast<rlim_t>(value), static_cast<rlim_t>(value)};
  setrlimit(resource, &r);
}

// In the child, before it runs anything: its own process group (so that a
// kill reaches whatever it starts), its isolation and limits, and its
// output into the pipe.
void enter_child(const ChildLimits& limits, const ChildSetup& setup, int write_fd) {
  setpgid(0, 0);
  // Ends with the parent: a child must not outlive a killed batch.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (limits.isolate) {
    leave_network(setup);
    if (!setup.work_dir.empty() && chdir(setup.work_dir.c_str()) != 0) _exit(71);
  }
  limit(RLIMIT_AS, limits.memory_bytes);
  if (limits.cpu_seconds > 0) {
    // The hard limit a little above the soft one: at the soft limit the
    // child gets SIGXCPU, which names the cause; at the hard one, SIGKILL.
    const auto seconds = static_cast<rlim_t>(std::ceil(limits.cpu_seconds));
    const rlimit cpu{seconds, seconds + 2};
    setrlimit(RLIMIT_CPU, &cpu);
  }
  limit(RLIMIT_FSIZE, limits.file_bytes);
  limit(RLIMIT_NOFILE, limits.open_files);
  limit(RLIMIT_NPROC, limits.processes);
  const rlimit no_core{0, 0};  // a crashing shader compiler must not fill the disk
  setrlimit(RLIMIT_CORE, &no_core);
  dup2(write_fd, STDOUT_FILENO);
  dup2(write_fd, STDERR_FILENO);
}

// Under an address-space limit, glibc's malloc arenas count in full: each
// thread that allocates may reserve one of 64 MiB, most of it never used, so
// a renderer with a thread per core reaches a limit of 1 GiB on address
// space alone, and which allocation fails first depends on the machine. Two
// arenas keep the limit a limit on the memory the child uses.
constexpr const char* kArenaLimit = "MALLOC_ARENA_MAX=2";

ChildSetup prepare_child(const ChildLimits& limits, bool for_exec) {
  ChildSetup setup;
  const bool limit_arenas = limits.memory_bytes > 0 && std::getenv("MALLOC_ARENA_MAX") == nullptr;
  if (!limits.isolate && !(for_exec && limit_arenas)) return setup;
  if (limits.isolate) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/shadergrade-child-XXXXXX";
    if (mkdtemp(pattern.data()) != nullptr) setup.work_dir = pattern;
    setup.uid_map = std::to_string(getuid()) + " " + std::to_string(getuid()) + " 1";
    setup.gid_map = std::to_string(getgid()) + " " + std::to_string(getgid()) + " 1";
  }
  if (for_exec) {
    for (char** e = environ; *e != nullptr; ++e) {
      if (std::strncmp(*e, "TMPDIR=", 7) != 0) setup.environment.emplace_back(*e);
    }
    if (const char* tmp = std::getenv("TMPDIR"); tmp != nullptr && setup.work_dir.empty()) {
      setup.environment.push_back(std::string("TMPDIR=") + tmp);
    }
    if (!setup.work_dir.empty()) setup.environment.push_back("TMPDIR=" + setup.work_dir);
    if (limit_arenas) setup.environment.emplace_back(kArenaLimit);
    for (auto& e : setup.environment) setup.envp.push_back(e.data());
    setup.envp.push_back(nullptr);
  }
  return setup;
}

// After the child: its temporary folder goes, with whatever it left there.
void clean_up(const ChildSetup& setup) {
  if (setup.work_dir.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(setup.work_dir, ec);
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

// The part run_child and run_forked share: the pipe, the set-up, the fork,
// and in the parent the wait and the clean-up. `in_child` runs in the child
// after enter_child and must not return.
template <class InChild>
ChildOutcome run_in_child(const ChildLimits& limits, bool for_exec, const InChild& in_child) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return not_started(std::strerror(errno));
  const ChildSetup setup = prepare_child(limits, for_exec);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    clean_up(setup);
    return not_started(std::strerror(errno));
  }
  if (pid == 0) {
    close(pipe_fds[0]);
    enter_child(limits, setup, pipe_fds[1]);
    in_child(setup);
  }
  close(pipe_fds[1]);
  ChildOutcome outcome = await_child(pid, pipe_fds[0], start, limits);
  clean_up(setup);
  return outcome;
}

}  // namespace

ChildOutcome run_child(const std::vector<std::string>& argv, const ChildLimits& limits) {
  if (argv.empty()) return not_started("nothing to run");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return run_in_child(limits, true, [&](const ChildSetup& setup) {
    if (setup.envp.empty()) {
      execv(args[0], args.data());
    } else {
      execve(args[0], args.data(), setup.envp.data());
    }
    static const char kMessage[] = "exec failed\n";
    (void)!write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    _exit(127);
  });
}

ChildOutcome run_forked(const std::function<int()>& body, const ChildLimits& limits) {
  std::cout.flush();  // nothing buffered may be written twice
  std::fflush(nullptr);
  return run_in_child(limits, false, [&](const ChildSetup& setup) {
    // The caller is single-threaded (see the header), so the child may.
    if (!setup.work_dir.empty()) setenv("TMPDIR", setup.work_dir.c_str(), 1);
    // The arenas of threads the child starts (see kArenaLimit).
    if (limits.memory_bytes > 0 && std::getenv("MALLOC_ARENA_MAX") == nullptr) {
      mallopt(M_ARENA_MAX, 2);
    }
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
  });
}

IsolationSupport isolation_support() {
  ChildLimits limits;
  limits.wall_seconds = 10;
  limits.isolate = true;
  const ChildOutcome o = run_forked(
      [] {
        std::fputs(g_network_isolation ? g_network_isolation : "", stdout);
        return g_network_isolation ? 0 : 1;
      },
      limits);
  IsolationSupport support;
  support.network_namespace = o.exit_code == 0;
  support.how = support.network_namespace
                    ? o.output
                    : "no network namespace: this system allows neither unshare(CLONE_NEWNET) "
                      "nor an unprivileged user namespace, so the children keep the network";
  return support;
}

// Counts the tasks (threads) the user runs now: RLIMIT_NPROC limits that
// count, not the child's own, so the limit must leave room for them.
std::size_t user_task_count() {
  std::size_t count = 0;
  const uid_t uid = getuid();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    struct stat st {};
    if (stat(entry.path().c_str(), &st) != 0 || st.st_uid != uid) continue;
    std::error_code task_ec;
    for (auto it = std::filesystem::directory_iterator(entry.path() / "task", task_ec);
         !task_ec && it != std::filesystem::directory_iterator(); it.increment(task_ec)) {
      ++count;
    }
  }
  return count;
}

ChildLimits grading_limits(double wall_seconds, std::size_t memory_bytes) {
  ChildLimits l;
  l.wall_seconds = wall_seconds;
  l.memory_bytes = memory_bytes;
  // llvmpipe renders on one thread per core, so CPU time may run ahead of
  // the wall clock by that factor; past it the child is no longer rendering.
  l.cpu_seconds = wall_seconds * std::max(2u, std::thread::hardware_concurrency()) + 10;
  l.file_bytes = std::size_t{1} << 30;  // a report with every image inline stays far below
  l.open_files = 1024;
  // Root is not held to RLIMIT_NPROC; for anyone else it counts every one of
  // the user's threads, so the limit is what runs now plus room to render.
  static const std::size_t running = user_task_count();
  l.processes = running + 512;
  l.isolate = true;
  return l;
}

}  // namespace sg
