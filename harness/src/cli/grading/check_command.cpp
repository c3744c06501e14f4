// `shadergrade check`: grades one student's folder and reports.
#include "grading/check_command.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "shadergrade/lang.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/supervise.hpp"
#include "shadergrade/text.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

// What a scene id may hold (a TOML bare key): an id at the end of a
// sentence, before its full stop, is still a whole id.
bool id_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
}

// `text` with each of `names` (a hidden scene's id) replaced by its
// stand-in where it stands as a whole id, not inside a longer word.
std::string with_names_replaced(std::string text,
                                const std::vector<std::pair<std::string, std::string>>& names) {
  for (const auto& [name, stand_in] : names) {
    std::size_t at = text.find(name);
    while (at != std::string::npos) {
      const std::size_t end = at + name.size();
      const bool whole =
          (at == 0 || !id_character(text[at - 1])) && (end == text.size() || !id_character(text[end]));
      if (whole) text.replace(at, name.size(), stand_in);
      at = text.find(name, whole ? at + stand_in.size() : at + 1);
    }
  }
  return text;
}

Diagnostics with_names_replaced(const Diagnostics& diagnostics,
                                const std::vector<std::pair<std::string, std::string>>& names) {
  Diagnostics out;
  for (Diagnostic d : diagnostics) {
    d.message = with_names_replaced(d.message, names);
    for (auto& [slot, value] : d.slots) value = with_names_replaced(value, names);
    out.add(std::move(d));
  }
  return out;
}

// Hidden scenes as a student may see them: numbered, without description
// and without images, so that feedback handed back does not give them away,
// not even in a message that names one (a scene that did not render).
void conceal_hidden_scenes(CheckResult& result) {
  for (auto& task : result.tasks) {
    int n = 0;
    std::vector<std::pair<std::string, std::string>> names;
    for (auto& scene : task.scenes) {
      if (!scene.hidden) continue;
      const std::string stand_in = "hidden-" + std::to_string(++n);
      names.emplace_back(scene.scene_id, stand_in);
      scene.scene_id = stand_in;
      scene.description_translations.clear();
      for (const std::string& code : lang::codes()) {
        text_to_write(scene.description, scene.description_translations, code) =
            lang::catalogue(code)("scene.hidden");
      }
      scene.reference.reset();  // write_scene_images then leaves it out
    }
    // Longer ids first, so that no id's replacement breaks a longer one.
    std::sort(names.begin(), names.end(),
              [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    task.diagnostics = with_names_replaced(task.diagnostics, names);
    for (auto& scene : task.scenes) scene.diagnostics = with_names_replaced(scene.diagnostics, names);
  }
}

}  // namespace

GraderOptions check_grader_options(const CheckOptions& opt, const SheetSpec& sheet) {
  GraderOptions options = grader_options(opt.common);
  options.prefer_baked = opt.baked;
  // A tutor's grading file adds hidden scenes; grading with it means them.
  options.include_hidden = !sheet.grading_file.empty();
  options.keep_passing_images = opt.run.images == "all";
  if (!opt.no_cache) {
    options.cache_dir = opt.cache.empty() ? fs::path(opt.run.out) / ".cache" : fs::path(opt.cache);
  }
  return options;
}

namespace {

// On GitHub Actions: annotations on the student's files and lines, and the
// summary the run's page shows.
void report_to_github(const CheckResult& result, const SheetSpec& sheet) {
  std::cout << github_annotations(result);
  if (const char* summary = std::getenv("GITHUB_STEP_SUMMARY"); summary && *summary) {
    std::ofstream(summary, std::ios::app) << github_step_summary(result, sheet);
  }
}

// The files learning platforms read (--classroom, --prairielearn); false
// when one cannot be written. Invalid UTF-8 from a student's file becomes
// U+FFFD rather than an exception.
bool write_platform_results(const CheckResult& result, const SheetSpec& sheet,
                            const ImageIndex& images, const CheckRun& run) {
  auto text = [](const nlohmann::json& json) {
    return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  };
  // The reporter takes the runner's result from a step output, one line:
  // base64 without a newline, as `echo "result=$(cat FILE)"` passes it on.
  if (!run.classroom.empty() &&
      !write_output(run.classroom, base64(text(classroom_results(result, sheet))))) {
    return false;
  }
  return run.prairielearn.empty() ||
         write_output(run.prairielearn, text(prairielearn_results(result, sheet, images)) + "\n");
}

}  // namespace

ImagePolicy image_policy(const CheckRun& run) {
  return run.images == "all"    ? ImagePolicy::all
         : run.images == "none" ? ImagePolicy::none
                                : ImagePolicy::failing;
}

bool settled_tasks(const CheckRun& run, std::map<std::string, Grader::Settled>& settled) {
  std::vector<std::string> malformed;
  settled = parse_settled(run.settled, malformed);
  for (const auto& m : malformed)
    std::cerr << "error: --settled " << m << ": not TASK=VERDICT:DETAIL\n";
  return malformed.empty();
}

int check_student(Grader& grader, const CheckRun& run) {
  const auto started = std::chrono::steady_clock::now();
  std::map<std::string, Grader::Settled> settled;
  if (!settled_tasks(run, settled)) return kExitSetup;
  Watchdog::GiveUp give_up;
  if (run.relaunch) {
    arm_relaunch(grader);
    give_up = [](const std::string& task, const std::string& why) {
      std::fprintf(stderr, "Grading the other tasks in a fresh process.\n");
      relaunch_after_timeout(task, why);
    };
  }
  CheckResult result = [&] {
    Watchdog watchdog(grader, run.time_limit, run.task_time_limit, give_up,
                      run.render_time_limit);
    return grader.check(run.student, run.tasks, settled);
  }();
  if (result.tasks.empty() && result.diagnostics.has_errors()) {
    print_diagnostics(result.diagnostics);
    // A platform waiting for its file gets one that says the check failed.
    write_platform_results(result, grader.sheet(), {}, run);
    return kExitSetup;
  }

  // The machine-readable result names every scene, for the tutor; what
  // follows may conceal the hidden ones.
  nlohmann::json grades = check_result_json(result);
  if (run.conceal_hidden) conceal_hidden_scenes(result);
  // Each report below describes the failing scenes; they are measured once.
  measure_differences(result);

  ImageIndex images;
  Diagnostics written = write_scene_images(result, run.out, image_policy(run), images);
  print_diagnostics(written);

  TerminalOptions terminal;
  terminal.color = use_color(run.color);
  terminal.verbose = run.verbose;
  terminal.quiet = run.quiet;
  terminal.language = run.language;
  std::cout << terminal_report(result, grader.sheet(), images, terminal);
  if (run.github) report_to_github(result, grader.sheet());

  if (run.verbose) {
    const PhaseTimes& t = grader.times();
    std::printf(
        "\ntimes: setup %.3f s, validate %.3f s, compile %.3f s, render %.3f s, "
        "reference %.3f s, compare %.3f s, diagnose %.3f s\n",
        t.backend_setup, t.validate, t.compile, t.render, t.reference, t.compare, t.diagnose);
  }

  if (run.html) {
    const fs::path file =
        run.html_file.empty() ? fs::path(run.out) / "report.html" : fs::path(run.html_file);
    HtmlOptions html;
    html.language = run.language;
    if (!write_output(file, html_report(result, grader.sheet(), images, html))) return kExitSetup;
    std::cout << "report: " << display_path(file) << "\n";
  }
  if (!run.junit.empty() && !write_output(run.junit, junit_xml(result, grader.sheet(), images))) {
    return kExitSetup;
  }
  if (!run.json.empty()) {
    auto json = gradescope_results(result, grader.sheet(), images);
    json["execution_time"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!write_output(run.json, json.dump(2) + "\n")) return kExitSetup;
  }
  if (!write_platform_results(result, grader.sheet(), images, run)) return kExitSetup;
  if (!run.grades.empty()) {
    // The phases' seconds too: a batch benchmark sums them over the students.
    const PhaseTimes& t = grader.times();
    grades["times"] = {{"setup", t.backend_setup}, {"validate", t.validate},
                       {"compile", t.compile},     {"render", t.render},
                       {"reference", t.reference}, {"compare", t.compare},
                       {"diagnose", t.diagnose}};
    if (!write_output(run.grades, grades.dump(2) + "\n")) return kExitSetup;
  }
  if (result.setup_failed()) return kExitSetup;
  for (const auto& task : result.tasks) {
    if (task.verdict == Verdict::timeout) return kExitTimeout;
  }
  return result.all_passed() ? kExitPass : kExitFail;
}

namespace {

int run_check(CheckOptions opt) {
  auto sheet = load_sheet(opt.common.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    CheckResult unread;
    unread.diagnostics = sheet.diagnostics();
    write_platform_results(unread, SheetSpec{}, {}, opt.run);
    return kExitSetup;
  }
  print_diagnostics(sheet.diagnostics());
  if (opt.run.student.empty()) opt.run.student = sheet->default_student_dir.string();
  if (opt.run.student.empty()) opt.run.student = "student/" + sheet->id;
  opt.run.time_limit = opt.common.time_limit;
  GraderOptions options = check_grader_options(opt, *sheet);
  // The watch matches failing renders against the known mistakes itself,
  // after the verdicts are on screen (check_watch.cpp).
  if (opt.watch) options.diagnose = false;
  options.remember_references = opt.watch || opt.serve;
  Grader grader(sheet.value(), options);
  if (opt.serve) return serve_checks(grader, opt.run);
  opt.run.relaunch = !opt.no_relaunch;
  if (opt.watch) return watch_checks(grader, opt.run);
  return check_student(grader, opt.run);
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  CLI::App* cmd =
      app.add_subcommand("check",
                         "grade one student's shaders\n\nExamples:\n  shadergrade check\n"
                         "  shadergrade check --task phong --out out/\n"
                         "  shadergrade check --student ~/sheet1 --json results.json\n"
                         "  shadergrade check --html --lang de\n"
                         "  shadergrade check --quiet --junit out/junit.xml\n"
                         "  shadergrade check --watch");
  add_common(cmd, opt->common);
  cmd->add_option("--student", opt->run.student,
                  "the student's folder (default: the sheet's, student/sheet1)");
  cmd->add_option("--task", opt->run.tasks, "grade only this task (repeatable)");
  cmd->add_option("--out", opt->run.out, "folder for diff images and the cache")
      ->capture_default_str();
  cmd->add_option("--json", opt->run.json, "write Gradescope-style results.json here");
  cmd->add_option("--grades", opt->run.grades,
                  "write the whole result as JSON here (verdicts, points, scenes, mistakes)");
  cmd->add_option("--html", opt->run.html_file,
                  "write a self-contained report.html (default: OUT/report.html)")
      ->expected(0, 1);
  cmd->add_option("--junit", opt->run.junit,
                  "write JUnit XML here: a testcase per task and scene, for CI servers");
  cmd->add_option("--classroom", opt->run.classroom,
                  "write GitHub Classroom's runner result here (base64 of JSON), for "
                  "education/autograding-grading-reporter");
  cmd->add_option("--prairielearn", opt->run.prairielearn,
                  "write PrairieLearn's external grader results.json here, with the diff "
                  "images of the first failing scenes");
  cmd->add_flag("--quiet,-q", opt->run.quiet, "print only the tasks' verdicts and the total");
  cmd->add_option("--lang", opt->run.language,
                  "language of task titles, hints and report labels (messages stay English)")
      ->capture_default_str()
      ->check(CLI::IsMember({"en", "de"}));
  cmd->add_option("--images", opt->run.images, "which scenes get diff images")
      ->capture_default_str()
      ->check(CLI::IsMember({"failing", "all", "none"}));
  cmd->add_option("--color", opt->run.color, "colour the output")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->add_flag("--verbose,-v", opt->run.verbose, "also show passing scenes' statistics");
  cmd->add_flag("--baked", opt->baked,
                "compare with the baked reference images even where the solution shaders "
                "are present");
  cmd->add_option("--cache", opt->cache,
                  "folder for cached reference renders (default: OUT/.cache)");
  cmd->add_flag("--no-cache", opt->no_cache, "render the references afresh");
  cmd->add_flag("--conceal-hidden", opt->run.conceal_hidden,
                "name hidden scenes hidden-1, hidden-2, ... without description or images in "
                "the report, results.json and the images (for feedback handed back)");
  cmd->add_option("--task-time-limit", opt->run.task_time_limit,
                  "seconds one whole task may take before the run is stopped (0: no limit)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 36000.0));
  cmd->add_option("--render-time-limit", opt->run.render_time_limit,
                  "seconds one render of the student's shaders may take (at most --time-limit): "
                  "a scene that takes longer holds a loop that does not end")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));

  cmd->add_flag("--watch", opt->watch,
                "check again each task whose shaders are saved, until q and Enter: a compact "
                "summary after each save, the full report on Enter");
  cmd->add_flag("--serve", opt->serve,
                "for `shadergrade grade`: prepare once, then check the students named on "
                "standard input, each in a child process of its own")
      ->group("");  // internal: not in --help
  cmd->add_option("--settled", opt->run.settled,
                  "TASK=VERDICT:DETAIL: a task an earlier process hung or crashed on")
      ->group("");
  cmd->add_flag("--no-relaunch", opt->no_relaunch,
                "end the run when a task hangs or crashes instead of grading the other tasks "
                "in a fresh process")
      ->group("");

  return {cmd, [opt, cmd] {
            opt->run.html = cmd->count("--html") > 0;
            const char* actions = std::getenv("GITHUB_ACTIONS");
            opt->run.github = actions && std::string(actions) == "true";
            return run_check(*opt);
          }};
}

}  // namespace sg::cli
