// `shadergrade grade`: a whole course's submissions, each in child
// processes of its own, into a gradebook (see batch.hpp).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "shadergrade/batch.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct GradeOptions {
  CommonOptions common;
  std::string submissions;
  std::string out = "grades";
  int jobs = 2;
  double memory_mib = 3072;
  std::string shard = "1/1";
  std::string id_column = "ID number";
  bool public_only = false;
  std::string diff;  // an earlier run's --out folder
};

// The running binary, so that children grade with exactly this build.
std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("shadergrade") : p.string();
}

// Loads the sheet a batch grades with (a public sheet brings its grading
// file along) and fills in what the batch needs from it.
bool prepare_batch(const CommonOptions& common, bool public_only, BatchOptions& options) {
  fs::path spec = common.sheet;
  auto sheet = load_sheet(spec);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return false;
  }
  // Tutors grade with the hidden scenes: a public sheet brings its grading
  // file along when the course keeps one in grading/<sheet id>.toml.
  std::error_code ec;
  const fs::path grading = fs::path("grading") / (sheet->id + ".toml");
  if (sheet->grading_file.empty() && !public_only && fs::is_regular_file(grading, ec)) {
    auto overlay = load_sheet(grading);
    if (!overlay) {
      print_diagnostics(overlay.diagnostics());
      return false;
    }
    std::cerr << "grading with the hidden scenes of " << grading.generic_string()
              << " (--public-only leaves them out)\n";
    spec = grading;
    sheet = std::move(overlay);
  }
  options.sheet = fs::absolute(spec);
  options.reference_dir = sheet->reference_dir;
  options.title = sheet->title;
  options.program = self_path();
  options.task_time_limit = common.time_limit;
  options.backend = common.backend;
  options.gallium_driver = common.driver;
  for (const auto& t : sheet->tasks) {
    options.task_ids.push_back(t.id);
    options.task_points[t.id] = t.points;
  }
  // The journal's key: the sheet's version and everything that decides a
  // grade (scenes, points, tolerances), so an edited rubric or grading file
  // regrades everyone.
  std::string rubric = std::string(SHADERGRADE_VERSION) + "\n";
  for (const auto& scene : sheet->scenes) rubric += scene.canonical() + "\n";
  for (const auto& t : sheet->tasks) {
    rubric += t.id + " " + std::to_string(t.points) + " " +
              std::to_string(t.tolerance.error_threshold) + " " +
              std::to_string(t.tolerance.max_error_share) + " " +
              std::to_string(t.tolerance.max_mean_error) + " " +
              std::to_string(t.tolerance.mask_color_threshold) + " " +
              std::to_string(t.tolerance.mask_radius);
    for (const auto& id : t.scenes) rubric += " " + id;
    rubric += "\n";
  }
  // What the [submission] rules take off or refuse decides grades too.
  rubric += sheet->submission.canonical() + "\n";
  options.sheet_key = sheet->id + "@" + sheet->version + "#" + hex64(content_hash(rubric));
  return true;
}

int run_grade(const GradeOptions& opt) {
  BatchOptions options;
  if (!prepare_batch(opt.common, opt.public_only, options)) return kExitSetup;
  options.submissions = opt.submissions;
  options.out = opt.out;
  options.jobs = opt.jobs;
  options.memory_limit = static_cast<std::size_t>(opt.memory_mib * 1024 * 1024);
  options.id_column = opt.id_column;
  int index = 0, count = 0;
  if (std::sscanf(opt.shard.c_str(), "%d/%d", &index, &count) != 2 || count < 1 || index < 1 ||
      index > count) {
    std::cerr << "error: --shard wants I/N with 1 <= I <= N, e.g. 2/4\n";
    return kExitSetup;
  }
  options.shard_index = index - 1;
  options.shard_count = count;

  const bool terminal = isatty(STDERR_FILENO) != 0;
  BatchResult result = grade_batch(options, [&](const BatchProgress& p) {
    const double rate = p.elapsed_seconds > 0 ? (p.done - p.from_journal) / p.elapsed_seconds : 0;
    const double left = rate > 0 ? (p.total - p.done) / rate : 0;
    char line[200];
    std::snprintf(line, sizeof line, "graded %d/%d (%.1f per s, %.0f s left) %s", p.done, p.total,
                  rate, left, p.last_id.c_str());
    if (terminal) {
      std::fprintf(stderr, "\r\033[K%s", line);
      if (p.done == p.total) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
  });
  print_diagnostics(result.diagnostics);
  if (!opt.diff.empty()) {
    const fs::path old_journal = fs::path(opt.diff) / "journal.jsonl";
    std::error_code ec;
    if (!fs::is_regular_file(old_journal, ec)) {
      std::cerr << "error: " << display_path(old_journal)
                << ": no journal here to compare with (--diff wants an earlier --out folder)\n";
      return kExitSetup;
    }
    const std::string diff = grade_diff(read_journal(old_journal), result.grades);
    std::cout << "compared with " << display_path(opt.diff) << ": " << diff;
    (void)write_output(fs::path(opt.out) / "diff.txt", diff);
  }
  std::cout << "isolation: each check in a temporary folder with resource limits, "
            << (result.isolation.network_namespace ? "in a " + result.isolation.how
                                                   : result.isolation.how)
            << "\n";
  std::cout << "graded " << result.graded << " submissions";
  if (result.from_journal > 0) std::cout << ", " << result.from_journal << " from the journal";
  std::cout << "; gradebook " << display_path(fs::path(opt.out) / "gradebook.csv") << "\n";
  return result.diagnostics.has_errors() ? kExitSetup : kExitPass;
}

struct MergeOptions {
  CommonOptions common;
  std::vector<std::string> shards;
  std::string out = "grades";
  std::string id_column = "ID number";
  bool public_only = false;
};

int run_merge(const MergeOptions& opt) {
  BatchOptions options;
  if (!prepare_batch(opt.common, opt.public_only, options)) return kExitSetup;
  options.out = opt.out;
  options.id_column = opt.id_column;
  std::vector<fs::path> shards(opt.shards.begin(), opt.shards.end());
  BatchResult result = merge_batches(shards, options);
  print_diagnostics(result.diagnostics);
  std::cout << "merged " << result.grades.size() << " students from " << shards.size()
            << " shards; gradebook " << display_path(fs::path(opt.out) / "gradebook.csv") << "\n";
  return result.diagnostics.has_errors() ? kExitSetup : kExitPass;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto opt = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "combine the outputs of `grade --shard I/N` runs into one gradebook\n\nExample:\n"
      "  shadergrade merge grades-1 grades-2 grades-3 --out grades");
  add_common(cmd, opt->common);
  cmd->add_option("SHARDS", opt->shards, "the --out folders of the shards")->required();
  cmd->add_option("--out", opt->out, "folder for the merged gradebook")->capture_default_str();
  cmd->add_option("--id-column", opt->id_column, "header of the gradebook's identifier column")
      ->capture_default_str();
  cmd->add_flag("--public-only", opt->public_only, "the shards were graded with --public-only");
  return {cmd, [opt] { return run_merge(*opt); }};
}

Command add_grade_command(CLI::App& app) {
  auto opt = std::make_shared<GradeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "grade",
      "grade every submission in a folder, each in its own child processes, into a gradebook"
      "\n\nExample:\n  shadergrade grade submissions/ --sheet grading/sheet1.toml --jobs 2 "
      "--out grades/");
  add_common(cmd, opt->common);
  cmd->add_option("SUBMISSIONS", opt->submissions,
                  "folder with one folder, .zip or .tar.gz per student")
      ->required();
  cmd->add_option("--out", opt->out, "folder for the gradebook and the students' feedback")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", opt->jobs, "submissions graded at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--memory-limit", opt->memory_mib, "MiB of address space per child")
      ->capture_default_str()
      ->check(CLI::Range(256.0, 1e6));
  cmd->add_option("--shard", opt->shard, "grade only slice I of N (I/N), for many machines")
      ->capture_default_str();
  cmd->add_option("--id-column", opt->id_column, "header of the gradebook's identifier column")
      ->capture_default_str();
  cmd->add_flag("--public-only", opt->public_only,
                "grade with the public scenes only, not those of grading/<sheet>.toml");
  cmd->add_option("--diff", opt->diff,
                  "an earlier run's --out folder: list the students whose grade changed, and "
                  "why (also written to OUT/diff.txt)");
  return {cmd, [opt] { return run_grade(*opt); }};
}

}  // namespace sg::cli
