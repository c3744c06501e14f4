// The relaunch after a crash or a timeout (supervise.hpp).
#include "shadergrade/supervise.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "shadergrade/files.hpp"

namespace sg {

namespace {

// Everything the crash handler touches, prepared beforehand: a signal
// handler may not allocate.
struct Prepared {
  const Grader* grader = nullptr;
  std::string exe;
  std::vector<std::string> args;      // this process's command line
  std::vector<std::string> task_ids;  // by the grader's task index
  char settled[512] = {};             // filled by the handler
  // The address-space limit (RLIMIT_AS) in bytes, 0 when none, and the
  // page size: a crash with nearly all of it mapped is memory running out.
  unsigned long long memory_limit = 0;
  unsigned long long page_size = 4096;
  std::vector<char*> argv;            // args, "--settled", settled, nullptr
};

Prepared* g_prepared = nullptr;  // set once by arm_relaunch, never freed

void append(char* buffer, std::size_t& n, std::size_t capacity, const char* text) {
  for (; *text != '\0' && n + 1 < capacity; ++text) buffer[n++] = *text;
  buffer[n] = '\0';
}

void append_number(char* buffer, std::size_t& n, std::size_t capacity, unsigned long long value) {
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value > 0 && d < 23);
  while (d > 0 && n + 1 < capacity) buffer[n++] = digits[--d];
  buffer[n] = '\0';
}

// The bytes this process has mapped, from /proc/self/statm; 0 when unknown.
// Only system calls: it runs in the crash handler.
unsigned long long mapped_bytes(unsigned long long page_size) {
  const int fd = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char text[64];
  const ssize_t got = read(fd, text, sizeof text - 1);
  close(fd);
  unsigned long long pages = 0;
  for (ssize_t i = 0; i < got && text[i] >= '0' && text[i] <= '9'; ++i)
    pages = pages * 10 + static_cast<unsigned long long>(text[i] - '0');
  return pages * page_size;
}

// Mesa and LLVM do not all check what malloc returns, so a shader whose
// compilation exhausts the memory limit often ends in SIGSEGV rather than
// std::bad_alloc. With 85 % of the limit mapped at the crash, memory is what
// ran out, on every machine alike.
bool out_of_memory(const Prepared& p) {
  if (p.memory_limit == 0) return false;
  return mapped_bytes(p.page_size) >= p.memory_limit / 100 * 85;
}

void on_crash(int signal_number) {
  Prepared* p = g_prepared;
  const int task = p && p->grader ? p->grader->task_index() : -1;
  if (task < 0 || task >= static_cast<int>(p->task_ids.size())) return;  // SA_RESETHAND: dies
  std::size_t n = 0;
  append(p->settled, n, sizeof p->settled, p->task_ids[static_cast<std::size_t>(task)].c_str());
  if (out_of_memory(*p)) {
    append(p->settled, n, sizeof p->settled, "=oom:");
    append_number(p->settled, n, sizeof p->settled, p->memory_limit >> 20);
  } else {
    append(p->settled, n, sizeof p->settled, "=crash:");
    append_number(p->settled, n, sizeof p->settled, static_cast<unsigned>(signal_number));
  }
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
  if (rlimit limit{}; getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    p->memory_limit = limit.rlim_cur;
  }
  if (const long page = sysconf(_SC_PAGESIZE); page > 0) {
    p->page_size = static_cast<unsigned long long>(page);
  }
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
    } else if (verdict == "oom") {
      s.verdict = Verdict::error;
      s.message = "ran out of memory (limit " + detail +
                  " MiB) while compiling or drawing its shaders; a huge shader or a very "
                  "large array needs more memory than the grader may use. The other tasks "
                  "were graded in a fresh process.";
    } else {
      errors.push_back(v);
      continue;
    }
    settled[task] = std::move(s);
  }
  return settled;
}

}  // namespace sg
