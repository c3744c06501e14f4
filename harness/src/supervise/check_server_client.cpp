// The batch worker's end of `shadergrade check --serve` (the server itself
// is in the CLI, cli/grading/check_server.cpp). The two talk over a socket pair, not
// pipes, so that a write to a server that died fails with an error instead
// of a SIGPIPE that would end the whole batch.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "shadergrade/supervise.hpp"

namespace sg {

namespace fs = std::filesystem;

nlohmann::json to_json(const CheckRequest& request) {
  return {{"student", request.student.string()},
          {"out", request.out.string()},
          {"json", request.json.string()},
          {"grades", request.grades.string()},
          {"tasks", request.tasks},
          {"wall_seconds", request.limits.wall_seconds},
          {"memory_bytes", request.limits.memory_bytes},
          {"output_bytes", request.limits.output_bytes},
          {"cpu_seconds", request.limits.cpu_seconds},
          {"file_bytes", request.limits.file_bytes},
          {"open_files", request.limits.open_files},
          {"processes", request.limits.processes},
          {"isolate", request.limits.isolate}};
}

CheckRequest check_request_from_json(const nlohmann::json& message) {
  CheckRequest request;
  request.student = message.value("student", std::string());
  request.out = message.value("out", std::string());
  request.json = message.value("json", std::string());
  request.grades = message.value("grades", std::string());
  if (auto it = message.find("tasks"); it != message.end() && it->is_array()) {
    for (const auto& t : *it) {
      if (t.is_string()) request.tasks.push_back(t.get<std::string>());
    }
  }
  request.limits.wall_seconds = message.value("wall_seconds", request.limits.wall_seconds);
  request.limits.memory_bytes = message.value("memory_bytes", request.limits.memory_bytes);
  request.limits.output_bytes = message.value("output_bytes", request.limits.output_bytes);
  request.limits.cpu_seconds = message.value("cpu_seconds", request.limits.cpu_seconds);
  request.limits.file_bytes = message.value("file_bytes", request.limits.file_bytes);
  request.limits.open_files = message.value("open_files", request.limits.open_files);
  request.limits.processes = message.value("processes", request.limits.processes);
  request.limits.isolate = message.value("isolate", request.limits.isolate);
  return request;
}

nlohmann::json to_json(const ChildOutcome& outcome) {
  return {{"started", outcome.started}, {"exit_code", outcome.exit_code},
          {"signal", outcome.signal},   {"killed_for_time", outcome.killed_for_time},
          {"seconds", outcome.seconds}, {"max_rss_kb", outcome.max_rss_kb},
          {"output", outcome.output}};
}

ChildOutcome child_outcome_from_json(const nlohmann::json& message) {
  ChildOutcome outcome;
  outcome.started = message.value("started", false);
  outcome.exit_code = message.value("exit_code", -1);
  outcome.signal = message.value("signal", 0);
  outcome.killed_for_time = message.value("killed_for_time", false);
  outcome.seconds = message.value("seconds", 0.0);
  outcome.max_rss_kb = message.value("max_rss_kb", 0L);
  outcome.output = message.value("output", std::string());
  return outcome;
}

bool CheckServer::start() {
  // A server that will not start is not tried forever: the caller's other
  // way works without it.
  if (failed_starts_ >= 2) return false;
  std::vector<char*> args;
  for (const auto& a : argv_) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int fds[2];
  const int null_fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (argv_.empty() || null_fd < 0 ||
      socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    why_not_ = std::string("cannot start the check server: ") + std::strerror(errno);
    if (null_fd >= 0) close(null_fd);
    ++failed_starts_;
    return false;
  }
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(fds[1], STDIN_FILENO);
    dup2(fds[1], STDOUT_FILENO);
    dup2(null_fd, STDERR_FILENO);  // its children report through their replies
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  close(null_fd);
  if (pid < 0) {
    close(fds[0]);
    why_not_ = std::string("cannot start the check server: ") + std::strerror(errno);
    ++failed_starts_;
    return false;
  }
  pid_ = pid;
  to_server_ = from_server_ = fds[0];
  pending_.clear();
  // Preparing reads the sheet and the cached references: seconds, not minutes.
  auto ready = read_line(300);
  auto message = ready ? nlohmann::json::parse(*ready, nullptr, false) : nlohmann::json();
  if (!message.is_object() || !message.value("ready", false)) {
    why_not_ = message.is_object() ? message.value("error", std::string("not ready"))
                                   : std::string("the check server ended before it was ready");
    stop();
    ++failed_starts_;
    return false;
  }
  return true;
}

void CheckServer::stop() {
  if (to_server_ >= 0) close(to_server_);
  to_server_ = from_server_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);  // its running child, if any, follows (PR_SET_PDEATHSIG)
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
}

std::optional<std::string> CheckServer::read_line(double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(seconds));
  char buffer[1 << 16];
  for (;;) {
    if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
      std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return line;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{from_server_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) return std::nullopt;
    if (ready <= 0) continue;
    const ssize_t n = read(from_server_, buffer, sizeof buffer);
    if (n <= 0) return std::nullopt;  // the server ended
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
}

ChildOutcome CheckServer::check(const CheckRequest& request) {
  ChildOutcome failed;
  if (pid_ < 0 && !start()) {
    failed.output = why_not_;
    return failed;
  }
  const std::string line =
      to_json(request).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::size_t sent = 0;
  while (sent < line.size()) {
    const ssize_t n = send(to_server_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  // The server enforces the child's limit itself; this one only catches a
  // server that stopped answering.
  auto answer = sent == line.size() ? read_line(request.limits.wall_seconds + 30) : std::nullopt;
  auto message = answer ? nlohmann::json::parse(*answer, nullptr, false) : nlohmann::json();
  if (!message.is_object()) {
    why_not_ = "the check server stopped answering";
    stop();
    failed.output = why_not_;
    return failed;
  }
  return child_outcome_from_json(message);
}

}  // namespace sg
