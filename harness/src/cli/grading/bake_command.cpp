// `shadergrade bake`: renders the reference images (and the known mistakes) once
// and stores them, for a kit without the solutions. Given two OBJ files
// instead, it bakes a normal map from the first (high-poly) mesh onto the
// second's UV layout: both are baking, and the positional files tell which.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/normalbake.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/supervise.hpp"
#include "tools/normal_map_input.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct BakeOptions {
  CommonOptions common;
  std::string out;
  bool mistakes = true;
  // Normal maps: HIGH.obj LOW.obj.
  std::vector<std::string> meshes;
  NormalBakeOptions normals;
  int bits = 8;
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
      auto image = grader.render(*task, *scene, mistake.dir, mistake.textures);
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

bool is_obj(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj";
}

int run_bake_normals(const BakeOptions& opt, const CLI::App& cmd) {
  if (opt.meshes.size() != 2 || !is_obj(opt.meshes[0]) || !is_obj(opt.meshes[1])) {
    std::cerr << "error: bake takes two OBJ files, HIGH.obj LOW.obj, to bake a normal map (or "
                 "none, to bake a sheet's reference images)\n";
    return kExitSetup;
  }
  for (const char* name : {"--sheet", "--driver", "--no-mistakes"})
    if (cmd.count(name) > 0) {
      std::cerr << "error: " << name << " is for baking a sheet's images, not a normal map\n";
      return kExitSetup;
    }
  if (opt.out.empty()) {
    std::cerr << "error: name the normal map to write with -o OUT.png\n";
    return kExitSetup;
  }
  auto high = load_obj(opt.meshes[0]);
  print_diagnostics(high.diagnostics());
  auto low = read_uv_mesh(opt.meshes[1]);
  if (!high || !low) return kExitSetup;
  const NormalBake bake = bake_normals(*high, *low, opt.normals);
  if (bake.covered == 0) {
    std::cerr << opt.meshes[1] << ": error: no triangle covers a texel of the " << opt.normals.size
              << "x" << opt.normals.size
              << " map: are its texture coordinates outside [0, 1] or all on a line?\n";
    return kExitSetup;
  }
  if (bake.missed * 10 > bake.covered) {
    std::cerr << "warning: " << (bake.missed * 100 / bake.covered)
              << "% of the texels found no surface of " << opt.meshes[0] << " within "
              << bake.max_distance
              << " along the low-poly normal and keep the low-poly normal; a larger "
                 "--max-distance may reach it\n";
  }
  if (!write_output_image(bake.map, opt.out, opt.bits)) return kExitSetup;
  std::cout << "baked " << opt.out << " ("
            << (opt.normals.space == BakeSpace::tangent ? "tangent" : "object") << " space, "
            << opt.normals.size << "x" << opt.normals.size << ", " << opt.bits << "-bit) from "
            << opt.meshes[0] << " onto " << opt.meshes[1] << ": " << bake.covered
            << " texels covered, " << bake.missed << " without a hit, max distance "
            << bake.max_distance << "\n";
  return kExitPass;
}

}  // namespace

Command add_bake_command(CLI::App& app) {
  auto opt = std::make_shared<BakeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bake",
      "render the reference images once and store them (for a kit without solutions), or\n"
      "bake a normal map from a high-poly mesh onto a low-poly mesh's UVs\n\n"
      "With HIGH.obj LOW.obj, each texel of LOW's UV layout casts a ray along LOW's\n"
      "interpolated normal, both ways; the nearest surface of HIGH within --max-distance\n"
      "gives the normal (HIGH's interpolated vertex normal), stored in LOW's tangent frame\n"
      "(as `normalmap --to-object` reads it) or in object space. Texels outside the UV\n"
      "islands are filled from the nearest covered texel.\n\n"
      "Examples:\n  shadergrade bake --sheet exercises/sheet1\n"
      "  shadergrade bake rock-high.obj rock-low.obj -o rock-normal.png --size 2048");
  // A positional name may not hold a space (CLI11 2.4 refuses it); the
  // help shows the two files as the type.
  cmd->add_option("meshes", opt->meshes, "bake a normal map from HIGH onto LOW's UV layout instead")
      ->type_name("HIGH.obj LOW.obj");
  add_common(cmd, opt->common);
  cmd->add_option("-o,--out", opt->out,
                  "folder for the images (default: the sheet's), or with two meshes the normal "
                  "map to write");
  cmd->add_flag("!--no-mistakes", opt->mistakes,
                "bake only the references, not the known mistakes");
  const std::map<std::string, BakeSpace> spaces = {{"tangent", BakeSpace::tangent},
                                                   {"object", BakeSpace::object}};
  cmd->add_option("--space", opt->normals.space, "normal map: tangent (default) or object space")
      ->transform(CLI::CheckedTransformer(spaces, CLI::ignore_case))
      ->default_str("tangent");
  cmd->add_option("--size", opt->normals.size, "normal map: width and height in texels")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--max-distance", opt->normals.max_distance,
                  "normal map: how far from LOW a hit counts, each way (default: 5% of LOW's "
                  "bounding box diagonal)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--bits", opt->bits, "normal map: bits per channel of the PNG")
      ->capture_default_str()
      ->check(CLI::IsMember({8, 16}));

  return {cmd, [opt, cmd] {
            if (!opt->meshes.empty()) return run_bake_normals(*opt, *cmd);
            for (const char* name : {"--space", "--size", "--max-distance", "--bits"})
              if (cmd->count(name) > 0) {
                std::cerr << "error: " << name
                          << " is for baking a normal map: give HIGH.obj LOW.obj\n";
                return kExitSetup;
              }
            return run_bake(*opt);
          }};
}

}  // namespace sg::cli
