#include "relaunch.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "shadergrade/files.hpp"

namespace sg::cli {

namespace {

// Everything the crash handler touches, prepared beforehand: a signal
// handler may not allocate.
struct Prepared {
  const Grader* grader = nullptr;
  std::string exe;
  std::vector<std::string> args;      // this process's command line
  std::vector<std::string> task_ids;  // by the grader's task index
  char settled[512] = {};             // filled by the handler
  std::vector<char*> argv;            // args, "--settled", settled, nullptr
};

Prepared* g_prepared = nullptr;  // set once by arm_relaunch, never freed

void append(char* buffer, std::size_t& n, std::size_t capacity, const char* text) {
  for (; *text != '\0' && n + 1 < capacity; ++text) buffer[n++] = *text;
  buffer[n] = '\0';
}

void on_crash(int signal_number) {
  Prepared* p = g_prepared;
  const int task = p && p->grader ? p->grader->task_index() : -1;
  if (task < 0 || task >= static_cast<int>(p->task_ids.size())) return;  // SA_RESETHAND: dies
  std::size_t n = 0;
  append(p->settled, n, sizeof p->settled, p->task_ids[static_cast<std::size_t>(task)].c_str());
  append(p->settled, n, sizeof p->settled, "=crash:");
  char digits[16];
  int d = 0;
  for (int v = signal_number; v > 0 && d < 15; v /= 10)
    digits[d++] = static_cast<char>('0' + v % 10);
  while (d > 0 && n + 1 < sizeof p->settled) p->settled[n++] = digits[--d];
  p->settled[n] = '\0';
  static const char kMessage[] =
      "error: the grader crashed during a task; grading the other tasks in a fresh process\n";
  (void)!write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  execv(p->exe.c_str(), p->argv.data());
}

std::vector<std::string> command_line() {
  std::vector<std::string> args;
  auto text = read_file("/proc/self/cmdline");
  if (!text) return args;
  std::size_t start = 0;
  while (start < text->size()) {
    const std::size_t end = text->find('\0', start);
    args.push_back(text->substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return args;
}

// "SIGSEGV, Segmentation fault"
std::string signal_name(int signal_number) {
  const char* abbreviation = signal_number > 0 ? sigabbrev_np(signal_number) : nullptr;
  if (!abbreviation) return "signal " + std::to_string(signal_number);
  return std::string("SIG") + abbreviation + ", " + strsignal(signal_number);
}

}  // namespace

void arm_relaunch(const Grader& grader) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  auto args = command_line();
  if (ec || args.empty()) return;
  auto* p = new Prepared;
  p->grader = &grader;
  p->exe = exe.string();
  p->args = std::move(args);
  for (const auto& t : grader.sheet().tasks) p->task_ids.push_back(t.id);
  for (auto& a : p->args) p->argv.push_back(a.data());
  static char settled_flag[] = "--settled";
  p->argv.push_back(settled_flag);
  p->argv.push_back(p->settled);
  p->argv.push_back(nullptr);
  g_prepared = p;

  // Its own stack: a compiler that recursed until the stack ran out
  // leaves none for the handler.
  static char alternate_stack[1 << 16];
  stack_t stack{};
  stack.ss_sp = alternate_stack;
  stack.ss_size = sizeof alternate_stack;
  sigaltstack(&stack, nullptr);
  struct sigaction action {};
  action.sa_handler = on_crash;
  // SA_NODEFER: the signal is not blocked in the handler, so the new
  // process does not inherit it blocked; SA_RESETHAND: a second one ends us.
  action.sa_flags = SA_ONSTACK | SA_NODEFER | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) sigaction(s, &action, nullptr);
}

void relaunch_after_timeout(const std::string& task, const std::string& detail) {
  Prepared* p = g_prepared;
  if (!p) return;
  std::vector<char*> argv(p->argv.begin(), p->argv.end() - 3);  // without the crash slot
  static char settled_flag[] = "--settled";
  std::string value = task + "=timeout:" + detail;
  argv.push_back(settled_flag);
  argv.push_back(value.data());
  argv.push_back(nullptr);
  std::cout.flush();
  std::fflush(nullptr);
  execv(p->exe.c_str(), argv.data());
}

std::map<std::string, Grader::Settled> parse_settled(const std::vector<std::string>& values,
                                                     std::vector<std::string>& errors) {
  std::map<std::string, Grader::Settled> settled;
  for (const std::string& v : values) {
    const auto equals = v.find('=');
    const auto colon = v.find(':', equals == std::string::npos ? 0 : equals);
    if (equals == std::string::npos || colon == std::string::npos || equals == 0) {
      errors.push_back(v);
      continue;
    }
    const std::string task = v.substr(0, equals);
    const std::string verdict = v.substr(equals + 1, colon - equals - 1);
    const std::string detail = v.substr(colon + 1);
    Grader::Settled s;
    if (verdict == "timeout") {
      s.verdict = Verdict::timeout;
      s.message = detail;
    } else if (verdict == "crash") {
      s.verdict = Verdict::crash;
      s.message = "the grader crashed on this task (" + signal_name(std::atoi(detail.c_str())) +
                  ") while compiling or drawing its shaders. A very deeply nested expression "
                  "or a huge shader can overflow the shader compiler's stack; the other tasks "
                  "were graded in a fresh process.";
    } else {
      errors.push_back(v);
      continue;
    }
    settled[task] = std::move(s);
  }
  return settled;
}

}  // namespace sg::cli
