// `shadergrade calibrate`: runs the correct alternatives and the known
// mistakes through the grader and prints how far the tolerances sit from
// both (see calibrate.hpp).
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "shadergrade/calibrate.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/supervise.hpp"
#include "shadergrade/text.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct CalibrateOptions {
  CommonOptions common;
  std::string alternatives = "tests/data/alternatives/sheet1/alternatives.toml";
  std::vector<std::string> reference_sets;  // NAME=DIR
  std::vector<std::string> tasks;
  std::string out = "out";
  std::string report;
  double required_margin = 1.0;
  bool baked = false;
  bool write = false;
};

// --write: each calibrated task's suggested bounds, with the comment that
// explains them, into the file that holds the tasks. Only a sound
// calibration is written: bounds centred between catalogues that are not
// both right would move a verdict.
int write_suggested(const std::string& sheet, const std::vector<TaskCalibration>& tasks) {
  const Diagnostics blockers = check_writable(tasks);
  if (blockers.has_errors()) {
    std::cout << "--write: nothing written, since calibrating needs every verdict right:\n";
    for (const auto& d : blockers) std::cout << "  " << d.to_string() << "\n";
    return kExitFail;
  }
  auto file = task_file_of(sheet);
  if (!file) {
    print_diagnostics(file.diagnostics());
    return kExitSetup;
  }
  const std::string shown = display_path(*file);
  auto text = read_file(*file);
  if (!text) {
    std::cerr << "error: " << shown << ": cannot read the sheet spec\n";
    return kExitSetup;
  }
  std::vector<ToleranceEdit> edits;
  for (const TaskCalibration& t : tasks) {
    const Tolerance suggested = t.suggested_tolerance();
    edits.push_back(
        {t.task, suggested.max_error_share, suggested.max_mean_error, calibration_comment(t)});
  }
  auto rewrite = edit_tolerances(*text, shown, edits);
  if (!rewrite) {
    print_diagnostics(rewrite.diagnostics());
    return kExitSetup;
  }
  if (rewrite->changed.empty()) {
    std::cout << "--write: " << shown << " unchanged; its bounds are as calibrated\n";
    return kExitPass;
  }
  if (!write_output(*file, rewrite->text)) return kExitSetup;
  std::cout << "--write: wrote " << shown << ", the tolerance of task "
            << join_names(rewrite->changed) << "\n";
  return kExitPass;
}

int run_calibrate(const CalibrateOptions& opt) {
  auto sheet = load_sheet(opt.common.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return kExitSetup;
  }
  auto alternatives = load_alternatives(opt.alternatives);
  if (!alternatives) {
    print_diagnostics(alternatives.diagnostics());
    return kExitSetup;
  }
  CalibrationOptions options;
  options.task_ids = opt.tasks;
  for (const std::string& set : opt.reference_sets) {
    const auto eq = set.find('=');
    ReferenceSet r;
    r.name = eq == std::string::npos ? fs::path(set).filename().string() : set.substr(0, eq);
    r.dir = eq == std::string::npos ? set : set.substr(eq + 1);
    std::error_code ec;
    if (!fs::is_directory(r.dir, ec)) {
      std::cerr << "error: " << r.dir.generic_string()
                << ": no such folder of reference images (make one with `shadergrade bake "
                   "--out DIR`)\n";
      return kExitSetup;
    }
    options.other_references.push_back(std::move(r));
  }

  GraderOptions grader_opts = grader_options(opt.common);
  grader_opts.prefer_baked = opt.baked;
  grader_opts.include_hidden = true;  // a grading file's hidden scenes count too
  grader_opts.cache_dir = fs::path(opt.out) / ".cache";
  Grader grader(sheet.value(), grader_opts);
  auto backend = grader.backend_info();
  if (!backend) {
    print_diagnostics(backend.diagnostics());
    return kExitSetup;
  }
  const std::string renderer = backend->description() + " (" + backend_label(*backend) + ")";
  if (grader.mistakes_diagnostics().has_errors()) {
    print_diagnostics(grader.mistakes_diagnostics());
    return kExitSetup;
  }

  std::vector<TaskCalibration> tasks = [&] {
    Watchdog watchdog(grader, opt.common.time_limit);
    return calibrate(grader, *alternatives, options);
  }();
  std::string report = "shadergrade calibrate: " + grader.sheet().title + " (" +
                       display_path(grader.sheet().file) + ")\nrenderer: " + renderer +
                       (opt.baked ? ", compared with the baked images" : "") + "\n";
  for (const auto& set : options.other_references) {
    report += "alternatives also compared with the references in " + display_path(set.dir) + " (" +
              set.name + ")\n";
  }
  if (grader.sheet().grading_file.empty()) {
    report +=
        "public scenes only: the spec's bounds are set from a run on the grading file, which "
        "adds the hidden scenes\n";
  }
  report +=
      "usage = the larger of share / share bound and mean / mean bound; a render passes "
      "at usage <= 1\n\n";
  report += calibration_report(tasks);
  const Diagnostics problems = check_calibration(tasks, opt.required_margin);
  report += problems.empty() ? "every verdict is right and every margin is at least " +
                                   std::to_string(opt.required_margin).substr(0, 4) + "\n"
                             : std::to_string(problems.size()) + " problem(s):\n";
  for (const auto& d : problems) report += "  " + d.message + "\n";
  std::cout << report;
  if (!opt.report.empty()) {
    if (!write_output(opt.report, report)) return kExitSetup;
  }
  if (opt.write) {
    const int written = write_suggested(opt.common.sheet, tasks);
    if (written != kExitPass) return written;
  }
  return problems.has_errors() ? kExitFail : kExitPass;
}

}  // namespace

Command add_calibrate_command(CLI::App& app) {
  auto opt = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "run the correct alternatives and the known mistakes and show the margins of the "
      "tolerances\n\nExamples:\n  shadergrade calibrate --sheet grading/sheet1.toml\n"
      "  shadergrade calibrate --reference-images softpipe=out/softpipe-images\n"
      "  shadergrade calibrate --sheet grading/sheet1.toml --task gouraud --write");
  add_common(cmd, opt->common);
  cmd->add_option("--alternatives", opt->alternatives, "catalogue of correct alternatives")
      ->capture_default_str();
  cmd->add_option("--reference-images", opt->reference_sets,
                  "NAME=DIR: also compare the alternatives with these baked references "
                  "(another renderer's; repeatable)");
  cmd->add_option("--task", opt->tasks, "calibrate only this task (repeatable)");
  cmd->add_option("--out", opt->out, "folder for the render cache")->capture_default_str();
  cmd->add_option("--report", opt->report, "also write the table to this file");
  cmd->add_option("--require-margin", opt->required_margin,
                  "fail unless every task's margin is at least this factor")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_flag("--write", opt->write,
                "write each calibrated task's suggested bounds, with a comment on what set "
                "them, into the sheet.toml that holds the tasks (a grading file's public "
                "sheet); only when every verdict is right");
  cmd->add_flag("--baked", opt->baked,
                "use the baked images of the references and mistakes, as a student's kit does");
  return {cmd, [opt] { return run_calibrate(*opt); }};
}

}  // namespace sg::cli
