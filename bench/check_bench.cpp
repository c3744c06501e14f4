// Times a full Sheet 1 check, split into its phases, the way a student's
// `make check` runs it (references cached after the first run): on the
// reference solutions (every scene passes, no images written), on the
// templates (every scene fails, four PNGs written per scene, no known
// mistake matches) and on one known mistake per task (failing scenes are
// matched and named). Prints a table; not a test. The wall time of the command itself adds process
// start-up: measure it with `time build/bin/shadergrade check`.
//
//   build/bin/check_bench [runs]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "shadergrade/pipeline.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Run {
  sg::PhaseTimes phases;
  double report = 0;
  double total = 0;
  double score = 0;
};

// One check as the command runs it: a fresh grader (and GL context), the
// sheet loaded, every task graded, the terminal report and failing images written.
Run one_check(const fs::path& cache, const fs::path& out, const fs::path& student) {
  const auto start = std::chrono::steady_clock::now();
  auto sheet = sg::load_sheet(fs::path(SHADERGRADE_SOURCE_DIR) / "exercises/sheet1");
  if (!sheet) {
    std::fprintf(stderr, "%s", sheet.diagnostics().to_string().c_str());
    std::exit(2);
  }
  sg::GraderOptions options;
  options.cache_dir = cache;
  options.flip_threads = 2;
  sg::Grader grader(sheet.value(), options);
  sg::CheckResult result = grader.check(student);
  const auto report_start = std::chrono::steady_clock::now();
  sg::ImageIndex images;
  (void)sg::write_scene_images(result, out, sg::ImagePolicy::failing, images);
  const std::string text = sg::terminal_report(result, grader.sheet(), images, {});
  Run run;
  run.report = seconds_since(report_start);
  run.total = seconds_since(start);
  run.phases = grader.times();
  run.score = result.score();
  return run;
}

void print(const char* label, const Run& r) {
  std::printf(
      "%-32s total %6.3f s | setup %.3f validate %.3f compile %.3f render %.3f "
      "reference %.3f compare %.3f diagnose %.3f report %.3f | score %.1f\n",
      label, r.total, r.phases.backend_setup, r.phases.validate, r.phases.compile, r.phases.render,
      r.phases.reference, r.phases.compare, r.phases.diagnose, r.report, r.score);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
  const fs::path root = fs::temp_directory_path() / "shadergrade-check-bench";
  fs::remove_all(root);
  const fs::path source = SHADERGRADE_SOURCE_DIR;
  // A student folder with one known mistake per task.
  const fs::path mistaken = root / "mistaken";
  fs::create_directories(mistaken);
  for (const char* m : {"gouraud/blinn/gouraud", "phong/not-renormalised/phong",
                        "normalmap/green-flipped/normalmap", "gamma/no-encode/gamma"}) {
    for (const char* ext : {".vert", ".frag"}) {
      const fs::path from = source / "reference/sheet1/mistakes" / (std::string(m) + ext);
      fs::copy_file(from, mistaken / from.filename());
    }
  }
  print("cold (references rendered)",
        one_check(root / "cache", root / "out", source / "reference/sheet1"));
  print("cold mistakes (theirs rendered)", one_check(root / "cache", root / "out", mistaken));
  for (const fs::path& student :
       {source / "reference/sheet1", source / "student/sheet1", mistaken}) {
    Run best;
    best.total = 1e9;
    for (int i = 0; i < runs; ++i) {
      Run r = one_check(root / "cache", root / "out", student);
      if (r.total < best.total) best = r;
    }
    const std::string name =
        student == mistaken ? "one mistake per task" : student.lexically_relative(source).string();
    print(("best warm, " + name).c_str(), best);
  }
  fs::remove_all(root);
  return 0;
}
