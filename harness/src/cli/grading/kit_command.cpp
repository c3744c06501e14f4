// `shadergrade kit`: the folder students get. It holds what a student's
// check needs and nothing a student must not see: the harness's source and
// build files, the public sheet with its assets, the templates, the baked
// reference and known-mistake images of the public scenes, the mistakes'
// hints, the CI templates and a README. No solution or mistake shaders, no
// grading files (hidden scenes), no tests (they hold correct solutions).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "shadergrade/batch.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/licence.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/submissions.hpp"
#include "shadergrade/supervise.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct KitOptions {
  std::string sheet = "exercises/sheet1";
  std::string out = "kit";
  bool gradescope = false;
  std::string grading;  // --gradescope: the grading file (default grading/<sheet>.toml)
};

// The repository the sheet belongs to: the nearest folder above it with
// the harness's sources.
std::optional<fs::path> repository_root(const fs::path& sheet_dir) {
  std::error_code ec;
  for (fs::path dir = fs::absolute(sheet_dir, ec); !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / "CMakeLists.txt", ec) && fs::is_directory(dir / "harness", ec)) {
      return dir;
    }
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

class KitWriter {
 public:
  KitWriter(fs::path root, fs::path out) : root_(std::move(root)), out_(std::move(out)) {}

  // Copies a file or a whole folder of the repository to the same place in the kit.
  void copy(const fs::path& absolute, const fs::path& to = {}) {
    const fs::path relative = to.empty() ? fs::relative(absolute, root_) : to;
    std::error_code ec;
    if (fs::is_directory(absolute, ec)) {
      for (const auto& entry : fs::recursive_directory_iterator(absolute, ec)) {
        if (entry.is_regular_file())
          copy_file(entry.path(), relative / fs::relative(entry.path(), absolute));
      }
    } else {
      copy_file(absolute, relative);
    }
  }

  // Writes `text` where the repository's file `absolute` goes in the kit.
  void write(const fs::path& absolute, const std::string& text) {
    const fs::path relative = fs::relative(absolute, root_);
    std::error_code ec;
    fs::create_directories((out_ / relative).parent_path(), ec);
    diagnostics_.append(write_file_atomically(out_ / relative, {text}));
    ++files_;
  }

  int files() const { return files_; }
  Diagnostics& diagnostics() { return diagnostics_; }

 private:
  void copy_file(const fs::path& from, const fs::path& relative) {
    // A folder reached through a link resolves outside the repository; its
    // place in the kit would be outside the kit.
    if (relative.empty() || *relative.begin() == "..") {
      diagnostics_.error(display_path(from), 0,
                         "lies outside the repository (reached through a link?), so it has no "
                         "place in the kit");
      return;
    }
    if (refused(from)) return;
    std::error_code ec;
    fs::create_directories((out_ / relative).parent_path(), ec);
    fs::copy_file(from, out_ / relative, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      diagnostics_.error(display_path(from), 0, "cannot copy into the kit: " + ec.message());
    } else {
      ++files_;
    }
  }

  // A file whose SPDX tag names a licence a kit may not carry is left out,
  // and the kit fails: a ported tutorial shader kept as test data must not
  // reach students because it sits in a folder the kit takes.
  bool refused(const fs::path& from) {
    std::error_code ec;
    if (fs::file_size(from, ec) > kLicenceScanBytes || ec) return false;
    const auto text = read_file(from);
    if (!text) return false;
    const auto licence = spdx_licence(*text);
    if (!licence) return false;
    const auto why = kit_refusal(*licence);
    if (!why) return false;
    diagnostics_.error(display_path(from), 0,
                       "is licensed " + (licence->empty() ? std::string("(empty tag)") : *licence) +
                           ", " + *why +
                           ": such a file may serve as test data but does not go into a student "
                           "kit; move it out of the folders the kit takes");
    return true;
  }

  // Images and meshes are not scanned: tags live in text files of this size.
  static constexpr std::uintmax_t kLicenceScanBytes = 1u << 20;

  fs::path root_, out_;
  Diagnostics diagnostics_;
  int files_ = 0;
};

// The baked images a kit needs: each public scene's reference, and each
// known mistake's image of it; the manifest with their entries only.
void copy_baked_images(const SheetSpec& sheet, const std::vector<MistakeSpec>& mistakes,
                       KitWriter& kit) {
  std::error_code ec;
  nlohmann::json manifest;
  if (auto text = read_file(sheet.baked_images_dir / "manifest.json")) {
    manifest = nlohmann::json::parse(*text, nullptr, false);
  }
  nlohmann::json kept = nlohmann::json::object();
  auto take = [&](const fs::path& image, const std::string& entry) {
    if (!fs::is_regular_file(image, ec)) return;
    kit.copy(fs::absolute(image));
    if (manifest.is_object() && manifest.contains("images") && manifest["images"].contains(entry)) {
      kept[entry] = manifest["images"][entry];
    }
  };
  for (const TaskSpec& task : sheet.tasks) {
    for (const std::string& id : task.scenes) {
      const SceneSpec* scene = sheet.find_scene(id);
      if (!scene || scene->hidden) continue;
      take(baked_image_path(sheet, task.id, id), task.id + "/" + id);
      for (const MistakeSpec& mistake : mistakes) {
        if (mistake.task != task.id) continue;
        take(baked_mistake_path(sheet, task.id, mistake.id, id),
             "mistakes/" + task.id + "/" + mistake.id + "/" + id);
      }
    }
  }
  if (manifest.is_object()) {
    manifest["images"] = kept;
    kit.write(fs::absolute(sheet.baked_images_dir / "manifest.json"), manifest.dump(2) + "\n");
  }
}

// What Gradescope runs: setup.sh once when it builds the autograder's
// image, run_autograder for every submission (its specification's names and
// folders: /autograder/source, /autograder/submission, /autograder/results).
std::string gradescope_setup_script() {
  return R"sh(#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder: it
# installs the packages shadergrade needs and builds it from the sources here.
set -euo pipefail
cd /autograder/source
export DEBIAN_FRONTEND=noninteractive
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSHADERGRADE_BUILD_TESTS=OFF \
  -DSHADERGRADE_BUILD_BENCHMARKS=OFF
cmake --build build -j "$(nproc)"
build/bin/shadergrade --version
)sh";
}

std::string gradescope_run_script(const std::string& sheet_id, const std::string& grading) {
  std::string script = R"sh(#!/usr/bin/env bash
# Gradescope runs this for every submission. Students upload the shaders at
# the top, in a folder, or a whole repository: the folder graded is found by
# descending while there is one folder and nothing else, then student/SHEET
# when there is one. The hidden scenes are graded under neutral names, and
# Gradescope shows their results once the grades are published.
set -uo pipefail
cd /autograder/source
submission=/autograder/submission
while :; do
  mapfile -t entries < <(find "$submission" -mindepth 1 -maxdepth 1 ! -name '.*' ! -name __MACOSX)
  if [[ ${#entries[@]} -eq 1 && -d ${entries[0]} ]]; then
    submission=${entries[0]}
  else
    break
  fi
done
if [[ -d $submission/student/SHEET ]]; then submission=$submission/student/SHEET; fi
mkdir -p /autograder/results
results=/autograder/results/results.json
rm -f "$results"
build/bin/shadergrade check --sheet GRADING --baked --conceal-hidden --student "$submission"   --out /tmp/shadergrade-out --images none --color never --json "$results"
status=$?
# 0: every task passes, 1: some do not; both are grades. Anything else left
# no results, and Gradescope is told why instead of showing a blank.
if [[ ! -s $results ]]; then
  printf '{"score": 0, "output": "shadergrade could not grade this submission (exit code %d); the log above says why.", "visibility": "visible", "stdout_visibility": "visible"}\n' "$status" > "$results"
fi
exit 0
)sh";
  for (auto [from, to] : {std::pair<std::string, std::string>{"SHEET", sheet_id},
                          std::pair<std::string, std::string>{"GRADING", grading}}) {
    for (auto at = script.find(from); at != std::string::npos; at = script.find(from, at + 1)) {
      script.replace(at, from.size(), to);
    }
  }
  return script;
}

// The grading file as the autograder reads it: the same text with its
// baked images in `baked` (relative to the file).
std::string with_baked_images(std::string toml, const std::string& baked) {
  const std::string line = "baked_images = \"" + baked + "\"";
  // The table's header on a line of its own, not its mention in a comment.
  const auto header = toml.starts_with("[grading]") ? 0 : toml.find("\n[grading]");
  if (header == std::string::npos) return toml;
  const auto end_of_header = toml.find('\n', header + 1);
  // An existing setting is commented out; ours follows the header.
  for (auto at = toml.find("\nbaked_images", header); at != std::string::npos;
       at = toml.find("\nbaked_images", at + 1)) {
    toml.insert(at + 1, "# ");
  }
  toml.insert(end_of_header == std::string::npos ? toml.size() : end_of_header + 1, line + "\n");
  return toml;
}

int write_gradescope_kit(const KitOptions& opt, const SheetSpec& sheet, const fs::path& root) {
  const fs::path grading =
      opt.grading.empty() ? root / "grading" / (sheet.id + ".toml") : fs::path(opt.grading);
  auto loaded = load_sheet(grading.string());
  if (!loaded) {
    print_diagnostics(loaded.diagnostics());
    return kExitSetup;
  }
  if (loaded->grading_file.empty()) {
    std::cerr << display_path(grading)
              << ": error: not a grading file (no [grading] table): --grading names the file "
                 "with the hidden scenes\n";
    return kExitSetup;
  }
  const fs::path out = opt.out;
  const fs::path staging = out / "autograder";
  KitWriter kit(root, staging);
  std::error_code ec;
  for (const char* part :
       {"CMakeLists.txt", "Makefile", ".gitignore", ".clang-format", "scripts", "harness"}) {
    if (fs::exists(root / part, ec)) kit.copy(root / part);
  }
  kit.copy(fs::absolute(sheet.dir));
  if (!sheet.mistakes_file.empty()) {
    kit.copy(fs::absolute(sheet.mistakes_file));
    for (const fs::path& t : translations_of(sheet.mistakes_file)) kit.copy(fs::absolute(t));
  }
  // The grading file, its baked images beside it: every scene, hidden ones
  // included, rendered here from the solutions, which stay here.
  const fs::path grading_in_kit = fs::relative(fs::absolute(grading), root);
  const std::string baked = sheet.id + "-images";
  auto text = read_file(grading);
  if (!text) {
    std::cerr << display_path(grading) << ": error: cannot be read\n";
    return kExitSetup;
  }
  kit.write(root / grading_in_kit, with_baked_images(*text, baked));
  for (const fs::path& t : translations_of(grading)) kit.copy(fs::absolute(t));
  const fs::path images = fs::absolute(staging / grading_in_kit.parent_path() / baked);
  ChildLimits limits;
  limits.wall_seconds = 3600;
  limits.output_bytes = 1 << 20;
  const ChildOutcome bake =
      run_child({fs::read_symlink("/proc/self/exe", ec).string(), "bake", "--sheet",
                 fs::absolute(grading).string(), "--out", images.string()},
                limits);
  if (bake.exit_code != 0) {
    std::cerr << bake.output << "error: baking the grading file's images failed\n";
    return kExitSetup;
  }
  kit.write(root / "setup.sh", gradescope_setup_script());
  kit.write(root / "run_autograder", gradescope_run_script(sheet.id, grading_in_kit.string()));
  fs::permissions(staging / "setup.sh", fs::perms::owner_exec | fs::perms::group_exec |
                                            fs::perms::others_exec,
                  fs::perm_options::add, ec);
  fs::permissions(staging / "run_autograder",
                  fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  print_diagnostics(kit.diagnostics());
  if (kit.diagnostics().has_errors()) return kExitSetup;
  for (const auto& entry : fs::recursive_directory_iterator(staging / "reference", ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".vert" || ext == ".frag")) {
      std::cerr << display_path(entry.path())
                << ": error: a solution or mistake shader ended up in the autograder; not "
                   "writing it\n";
      fs::remove_all(out, ec);
      return kExitSetup;
    }
  }
  const Diagnostics zipped = write_zip(staging, out / "autograder.zip");
  print_diagnostics(zipped);
  if (zipped.has_errors()) return kExitSetup;
  std::cout << "gradescope: " << display_path(out / "autograder.zip") << " (" << kit.files()
            << " files and the baked images; no solutions). Upload it as the assignment's "
               "autograder; the folder "
            << display_path(staging) << " is what it holds\n";
  return kExitPass;
}

int run_kit(const KitOptions& opt) {
  auto sheet = load_sheet(opt.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return kExitSetup;
  }
  if (!sheet->grading_file.empty()) {
    std::cerr << display_path(sheet->grading_file)
              << ": error: this is a grading file; a kit is made from the public sheet, which "
                 "has no hidden scenes (for example --sheet exercises/"
              << sheet->id << ")\n";
    return kExitSetup;
  }
  const auto root = repository_root(sheet->dir);
  if (!root) {
    std::cerr << display_path(sheet->dir)
              << ": error: not inside a shadergrade repository (no CMakeLists.txt and harness/ "
                 "above it), so there is no source to put in the kit\n";
    return kExitSetup;
  }
  const fs::path out = opt.out;
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_empty(out, ec)) {
    std::cerr << display_path(out) << ": error: not empty; a kit is written into a new folder\n";
    return kExitSetup;
  }
  if (opt.gradescope) return write_gradescope_kit(opt, *sheet, *root);
  std::vector<MistakeSpec> mistakes;
  if (!sheet->mistakes_file.empty()) {
    auto loaded = load_mistakes(sheet->mistakes_file, sheet->textures);
    if (!loaded) {
      print_diagnostics(loaded.diagnostics());
      return kExitSetup;
    }
    mistakes = std::move(loaded.value());
  }

  KitWriter kit(*root, out);
  // The harness, to build the check command.
  for (const char* part :
       {"CMakeLists.txt", "Makefile", ".gitignore", ".clang-format", "scripts", "harness"}) {
    if (fs::exists(*root / part, ec)) kit.copy(*root / part);
  }
  // The sheet: spec, contract, assets; the templates; the mistakes' hints.
  kit.copy(fs::absolute(sheet->dir));
  if (!sheet->default_student_dir.empty()) kit.copy(fs::absolute(sheet->default_student_dir));
  if (!sheet->mistakes_file.empty()) {
    kit.copy(fs::absolute(sheet->mistakes_file));
    for (const fs::path& t : translations_of(sheet->mistakes_file)) kit.copy(fs::absolute(t));
  }
  copy_baked_images(*sheet, mistakes, kit);
  // CI for the student's repository, and the student's README. A kit made
  // from a kit (as `make package` does in one) has neither: its own
  // workflow files are already where the student's repository wants them.
  const bool from_kit = !fs::exists(*root / "grading", ec);
  if (!from_kit) {
    kit.copy(*root / "grading/ci/github-workflow.yml", ".github/workflows/shadergrade.yml");
    kit.copy(*root / "grading/ci/gitlab-ci.yml", ".gitlab-ci.yml");
  }
  // The student's README names Sheet 1's folders; a kit of another sheet
  // gets its own names there. (A kit's README is its own already.)
  if (from_kit) {
    if (fs::exists(*root / "README.md", ec)) kit.copy(*root / "README.md");
  } else if (auto readme = read_file(*root / "grading/kit/README.md")) {
    const std::string written = "sheet1";
    if (sheet->id != written) {
      for (auto at = readme->find(written); at != std::string::npos;
           at = readme->find(written, at + sheet->id.size())) {
        readme->replace(at, written.size(), sheet->id);
      }
    }
    kit.write(*root / "README.md", *readme);
  } else {
    kit.diagnostics().error(display_path(*root / "grading/kit/README.md"), 0, "cannot be read");
  }
  print_diagnostics(kit.diagnostics());
  if (kit.diagnostics().has_errors()) return kExitSetup;

  // What must never be in a kit, checked on what was written.
  for (const auto& entry : fs::recursive_directory_iterator(out / "reference", ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".vert" || ext == ".frag")) {
      std::cerr
          << display_path(entry.path())
          << ": error: a solution or mistake shader ended up in the kit; not handing it out\n";
      fs::remove_all(out, ec);
      return kExitSetup;
    }
  }
  std::cout << "kit: " << kit.files() << " files in " << display_path(out)
            << " (no solutions, no hidden scenes); students run `make check` there\n";
  return kExitPass;
}

}  // namespace

Command add_kit_command(CLI::App& app) {
  auto opt = std::make_shared<KitOptions>();
  CLI::App* cmd = app.add_subcommand(
      "kit",
      "write the folder students get: harness, public sheet, templates, baked images, CI "
      "templates\n\nExamples:\n  shadergrade kit --sheet exercises/sheet1 --out kit/\n"
      "  cd kit && git init && git add . && git commit -m 'Sheet 1'");
  cmd->add_option("--sheet", opt->sheet, "the public sheet folder")->capture_default_str();
  cmd->add_option("--out", opt->out, "a new (or empty) folder for the kit")->capture_default_str();
  cmd->add_flag("--gradescope", opt->gradescope,
                "write OUT/autograder.zip for Gradescope instead: the harness, the sheet, the "
                "grading file and every scene's baked images (no solutions), setup.sh and "
                "run_autograder");
  cmd->add_option("--grading", opt->grading,
                  "with --gradescope: the grading file (default grading/<sheet>.toml)");
  return {cmd, [opt] { return run_kit(*opt); }};
}

}  // namespace sg::cli
