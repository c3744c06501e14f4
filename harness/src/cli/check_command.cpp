// `shadergrade check`: grades one student's folder and reports.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct CheckOptions {
  CommonOptions common;
  std::string student;
  std::vector<std::string> tasks;
  std::string out = "out";
  std::string json;
  std::string grades;
  std::string cache;
  std::string images = "failing";
  std::string color = "auto";
  bool verbose = false;
  bool baked = false;
  bool no_cache = false;
  double task_time_limit = 0;
  bool conceal_hidden = false;
};

// Hidden scenes as a student may see them: numbered, without description
// and without images, so that feedback handed back does not give them away.
void conceal_hidden_scenes(CheckResult& result) {
  for (auto& task : result.tasks) {
    int n = 0;
    for (auto& scene : task.scenes) {
      if (!scene.hidden) continue;
      scene.scene_id = "hidden-" + std::to_string(++n);
      scene.description = "a hidden scene";
      scene.reference.reset();  // write_scene_images then leaves it out
    }
  }
}

int run_check(const CheckOptions& opt) {
  auto sheet = load_sheet(opt.common.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return kExitSetup;
  }
  print_diagnostics(sheet.diagnostics());
  fs::path student = opt.student.empty() ? sheet->default_student_dir : fs::path(opt.student);
  if (student.empty()) student = "student/" + sheet->id;

  GraderOptions options = grader_options(opt.common);
  options.prefer_baked = opt.baked;
  // A tutor's grading file adds hidden scenes; grading with it means them.
  options.include_hidden = !sheet->grading_file.empty();
  options.keep_passing_images = opt.images == "all";
  if (!opt.no_cache)
    options.cache_dir = opt.cache.empty() ? fs::path(opt.out) / ".cache" : fs::path(opt.cache);
  Grader grader(sheet.value(), options);
  const auto started = std::chrono::steady_clock::now();
  CheckResult result = [&] {
    Watchdog watchdog(grader, opt.common.time_limit, opt.task_time_limit);
    return grader.check(student, opt.tasks);
  }();
  if (result.tasks.empty() && result.diagnostics.has_errors()) {
    print_diagnostics(result.diagnostics);
    return kExitSetup;
  }

  // The machine-readable result names every scene, for the tutor; what
  // follows may conceal the hidden ones.
  nlohmann::json grades = check_result_json(result);
  if (opt.conceal_hidden) conceal_hidden_scenes(result);

  ImageIndex images;
  const ImagePolicy policy = opt.images == "all"    ? ImagePolicy::all
                             : opt.images == "none" ? ImagePolicy::none
                                                    : ImagePolicy::failing;
  Diagnostics written = write_scene_images(result, opt.out, policy, images);
  print_diagnostics(written);

  TerminalOptions terminal;
  terminal.color = use_color(opt.color);
  terminal.verbose = opt.verbose;
  std::cout << terminal_report(result, grader.sheet(), images, terminal);

  if (opt.verbose) {
    const PhaseTimes& t = grader.times();
    std::printf(
        "\ntimes: setup %.3f s, validate %.3f s, compile %.3f s, render %.3f s, "
        "reference %.3f s, compare %.3f s, diagnose %.3f s\n",
        t.backend_setup, t.validate, t.compile, t.render, t.reference, t.compare, t.diagnose);
  }

  if (!opt.json.empty()) {
    auto json = gradescope_results(result, grader.sheet(), images);
    json["execution_time"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!write_output(opt.json, json.dump(2) + "\n")) return kExitSetup;
  }
  if (!opt.grades.empty()) {
    // The phases' seconds too: a batch benchmark sums them over the students.
    const PhaseTimes& t = grader.times();
    grades["times"] = {{"setup", t.backend_setup}, {"validate", t.validate},
                       {"compile", t.compile},     {"render", t.render},
                       {"reference", t.reference}, {"compare", t.compare},
                       {"diagnose", t.diagnose}};
    if (!write_output(opt.grades, grades.dump(2) + "\n")) return kExitSetup;
  }
  if (result.setup_failed()) return kExitSetup;
  return result.all_passed() ? kExitPass : kExitFail;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd =
      app.add_subcommand("check",
                         "grade one student's shaders\n\nExamples:\n  shadergrade check\n"
                         "  shadergrade check --task phong --out out/\n"
                         "  shadergrade check --student ~/sheet1 --json results.json");
  add_common(cmd, opt->common);
  cmd->add_option("--student", opt->student,
                  "the student's folder (default: the sheet's, student/sheet1)");
  cmd->add_option("--task", opt->tasks, "grade only this task (repeatable)");
  cmd->add_option("--out", opt->out, "folder for diff images and the cache")->capture_default_str();
  cmd->add_option("--json", opt->json, "write Gradescope-style results.json here");
  cmd->add_option("--grades", opt->grades,
                  "write the whole result as JSON here (verdicts, points, scenes, mistakes)");
  cmd->add_option("--images", opt->images, "which scenes get diff images")
      ->capture_default_str()
      ->check(CLI::IsMember({"failing", "all", "none"}));
  cmd->add_option("--color", opt->color, "colour the output")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->add_flag("--verbose,-v", opt->verbose, "also show passing scenes' statistics");
  cmd->add_flag("--baked", opt->baked,
                "compare with the baked reference images even where the solution shaders "
                "are present");
  cmd->add_option("--cache", opt->cache,
                  "folder for cached reference renders (default: OUT/.cache)");
  cmd->add_flag("--no-cache", opt->no_cache, "render the references afresh");
  cmd->add_flag("--conceal-hidden", opt->conceal_hidden,
                "name hidden scenes hidden-1, hidden-2, ... without description or images in "
                "the report, results.json and the images (for feedback handed back)");
  cmd->add_option("--task-time-limit", opt->task_time_limit,
                  "seconds one whole task may take before the run is stopped (0: no limit)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 36000.0));

  return {cmd, [opt] { return run_check(*opt); }};
}

}  // namespace sg::cli
