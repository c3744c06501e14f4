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
#include "shadergrade/files.hpp"
#include "shadergrade/spec.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct KitOptions {
  std::string sheet = "exercises/sheet1";
  std::string out = "kit";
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
    std::error_code ec;
    fs::create_directories((out_ / relative).parent_path(), ec);
    fs::copy_file(from, out_ / relative, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      diagnostics_.error(display_path(from), 0, "cannot copy into the kit: " + ec.message());
    } else {
      ++files_;
    }
  }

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
  if (!sheet->mistakes_file.empty()) kit.copy(fs::absolute(sheet->mistakes_file));
  copy_baked_images(*sheet, mistakes, kit);
  // CI for the student's repository, and the student's README.
  kit.copy(*root / "grading/ci/github-workflow.yml", ".github/workflows/shadergrade.yml");
  kit.copy(*root / "grading/ci/gitlab-ci.yml", ".gitlab-ci.yml");
  // The student's README names Sheet 1's folders; a kit of another sheet
  // gets its own names there.
  if (auto readme = read_file(*root / "grading/kit/README.md")) {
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
  return {cmd, [opt] { return run_kit(*opt); }};
}

}  // namespace sg::cli
