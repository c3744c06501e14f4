// `shadergrade bake`: renders the reference images (and the known mistakes) once
// and stores them, for a kit without the solutions.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct BakeOptions {
  CommonOptions common;
  std::string out;
  bool mistakes = true;
};

// Bakes every known mistake on the public scenes of its task, so a kit
// without the mistakes' shaders can still name them. Hidden scenes are left
// out: their images would give them away. Renders are 8-bit, so 8-bit PNGs
// hold them exactly. Returns the number of failures.
int bake_mistakes(Grader& grader, nlohmann::json& manifest) {
  const SheetSpec& spec = grader.sheet();
  print_diagnostics(grader.mistakes_diagnostics());
  if (grader.mistakes_diagnostics().has_errors()) return 1;
  // Images of mistakes no longer in the catalogue must not linger.
  std::error_code ec;
  fs::remove_all(spec.baked_images_dir / "mistakes", ec);
  int failures = 0, baked = 0;
  for (const MistakeSpec& mistake : grader.mistakes()) {
    const TaskSpec* task = spec.find_task(mistake.task);
    if (!task) {
      std::cerr << display_path(spec.mistakes_file) << ":" << mistake.line << ": error: mistake '"
                << mistake.id << "' names task '" << mistake.task
                << "', which the sheet does not have\n";
      ++failures;
      continue;
    }
    for (const SceneSpec* scene : grader.scenes_of(*task)) {
      if (scene->hidden) continue;
      auto image = grader.render(*task, *scene, mistake.dir);
      if (!image) {
        print_diagnostics(image.diagnostics());
        ++failures;
        continue;
      }
      const fs::path path = baked_mistake_path(spec, task->id, mistake.id, scene->id);
      fs::create_directories(path.parent_path(), ec);
      Diagnostics d = write_image(*image, path, 8);
      print_diagnostics(d);
      if (d.has_errors()) {
        ++failures;
        continue;
      }
      auto hash = grader.scene_hash(*scene);
      manifest["images"]["mistakes/" + task->id + "/" + mistake.id + "/" + scene->id] = {
          {"file", fs::relative(path, spec.baked_images_dir).generic_string()},
          {"scene_hash", hash ? *hash : std::string()},
          {"width", image->width},
          {"height", image->height},
          {"hidden", false}};
      ++baked;
    }
  }
  std::cout << "baked " << baked << " images of " << grader.mistakes().size()
            << " known mistakes into " << display_path(spec.baked_images_dir / "mistakes") << "\n";
  return failures;
}

int run_bake(const BakeOptions& opt) {
  auto sheet = load_sheet(opt.common.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return kExitSetup;
  }
  SheetSpec spec = sheet.value();
  if (!opt.out.empty()) spec.baked_images_dir = opt.out;
  if (spec.baked_images_dir.empty()) {
    std::cerr << "error: the sheet names no baked_images folder; pass --out DIR\n";
    return kExitSetup;
  }
  GraderOptions options = grader_options(opt.common);
  options.include_hidden = true;
  Grader grader(spec, options);
  Watchdog watchdog(grader, opt.common.time_limit);
  auto backend = grader.backend_info();
  if (!backend) {
    print_diagnostics(backend.diagnostics());
    return kExitSetup;
  }
  const std::string renderer = backend->description();
  nlohmann::json manifest = {{"sheet", spec.id},
                             {"sheet_version", spec.version},
                             {"renderer", renderer},
                             {"backend", backend_json(*backend)},
                             {"harness_version", SHADERGRADE_VERSION},
                             {"images", nlohmann::json::object()}};
  int failures = 0;
  for (const auto& task : spec.tasks) {
    for (const SceneSpec* scene : grader.scenes_of(task)) {
      auto image = grader.render(task, *scene, spec.reference_dir);
      if (!image) {
        print_diagnostics(image.diagnostics());
        ++failures;
        continue;
      }
      const fs::path path = baked_image_path(spec, task.id, scene->id);
      std::error_code ec;
      fs::create_directories(path.parent_path(), ec);
      Diagnostics d = write_image(*image, path, 16);
      print_diagnostics(d);
      if (d.has_errors()) {
        ++failures;
        continue;
      }
      auto hash = grader.scene_hash(*scene);
      manifest["images"][task.id + "/" + scene->id] = {
          {"file", fs::relative(path, spec.baked_images_dir).generic_string()},
          {"scene_hash", hash ? *hash : std::string()},
          {"width", image->width},
          {"height", image->height},
          {"hidden", scene->hidden}};
      std::cout << "baked " << display_path(path) << "\n";
    }
  }
  if (opt.mistakes) failures += bake_mistakes(grader, manifest);
  const bool written =
      write_output(spec.baked_images_dir / "manifest.json", manifest.dump(2) + "\n");
  std::cout << "renderer: " << renderer << " (" << backend_label(*backend) << ")\n";
  return failures == 0 && written ? kExitPass : kExitSetup;
}

}  // namespace

Command add_bake_command(CLI::App& app) {
  auto opt = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "render the reference images once and store them (for a kit without solutions)"
      "\n\nExample:\n  shadergrade bake --sheet exercises/sheet1");
  add_common(cmd, opt->common);
  cmd->add_option("--out", opt->out, "folder for the images (default: the sheet's)");
  cmd->add_flag("!--no-mistakes", opt->mistakes,
                "bake only the references, not the known mistakes");

  return {cmd, [opt] { return run_bake(*opt); }};
}

}  // namespace sg::cli
