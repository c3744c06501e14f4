// Time per render through each backend (OSMesa, EGL) on the same scenes:
// the Sheet 1 reference solutions of every task on every public scene,
// through the grader as a check renders them (compile once, then draws).
// Prints a table; not a test.
//
//   build/bin/backend_bench [rounds] [osmesa|egl|both]
//
// Each backend runs in a process of its own when named alone; with "both"
// they share one, in turn.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "shadergrade/pipeline.hpp"
#include "shadergrade/spec.hpp"

namespace fs = std::filesystem;

namespace {

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6;
  };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  double wall_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall)
        .count();
  }
  double cpu_ms() const { return (cpu_seconds() - cpu) * 1e3; }
};

int bench(const std::string& backend, int rounds) {
  auto sheet = sg::load_sheet(fs::path(SHADERGRADE_SOURCE_DIR) / "exercises/sheet1");
  if (!sheet) {
    std::fprintf(stderr, "%s", sheet.diagnostics().to_string().c_str());
    return 2;
  }
  sg::GraderOptions options;
  options.backend.backend = backend;
  sg::Grader grader(sheet.value(), options);
  const fs::path solutions = fs::path(SHADERGRADE_SOURCE_DIR) / "reference/sheet1";

  Clock setup;
  auto info = grader.backend_info();
  if (!info) {
    std::fprintf(stderr, "%s: %s", backend.c_str(), info.diagnostics().to_string().c_str());
    return 2;
  }
  const double setup_ms = setup.wall_ms();

  struct Job {
    const sg::TaskSpec* task;
    const sg::SceneSpec* scene;
  };
  std::vector<Job> jobs;
  for (const sg::TaskSpec& task : grader.sheet().tasks)
    for (const sg::SceneSpec* scene : grader.scenes_of(task)) jobs.push_back({&task, scene});

  // The first round compiles and JIT-compiles each program; later ones draw.
  Clock first;
  for (const Job& job : jobs) {
    if (!grader.render(*job.task, *job.scene, solutions)) return 3;
  }
  const double first_ms = first.wall_ms() / static_cast<double>(jobs.size());
  Clock steady;
  for (int round = 0; round < rounds; ++round) {
    for (const Job& job : jobs) {
      if (!grader.render(*job.task, *job.scene, solutions)) return 3;
    }
  }
  const double renders = static_cast<double>(jobs.size()) * rounds;
  std::printf("%-7s %s (%s)\n", backend.c_str(), info->description().c_str(),
              info->context.c_str());
  std::printf(
      "        context %.1f ms | first round %.1f ms/render | steady %.2f ms/render wall, "
      "%.2f ms CPU (%d renders of %zu scenes)\n",
      setup_ms, first_ms, steady.wall_ms() / renders, steady.cpu_ms() / renders,
      static_cast<int>(renders), jobs.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 10;
  const std::string which = argc > 2 ? argv[2] : "both";
  int status = 0;
  for (const char* backend : {"osmesa", "egl"}) {
    if (which == "both" || which == backend) status |= bench(backend, rounds);
  }
  return status;
}
