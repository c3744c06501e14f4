// The reference store: where the image of a task's solution (the reference
// or a known mistake) comes from, the render cache keyed by content, or the
// baked images a kit holds, or a render of the solution's shaders.
#include <nlohmann/json.hpp>

#include "image_cache.hpp"
#include "shadergrade/contract.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/text.hpp"
#include "stopwatch.hpp"

namespace sg {

namespace fs = std::filesystem;
using cache::CacheFormat;
using cache::file_bytes;
using cache::kRenderRevision;
using cache::read_cached_image;
using cache::write_cached_image;

std::string Grader::render_key(const TaskSpec& task, const SceneSpec& scene,
                               const fs::path& shader_dir, const TextureSettings& textures) {
  auto prepared = prepare(scene);
  auto vertex = file_bytes(shader_dir / task.vertex_file);
  auto fragment = file_bytes(shader_dir / task.fragment_file);
  // The API too: OSMesa and EGL on one driver should draw the same, but a
  // cached image must not be what makes them look alike.
  auto info = backend_info();
  const std::string renderer = info ? info->name + '\n' + info->description() : std::string();
  std::string key = std::string(kRenderRevision) + '\n' + renderer + '\n' + vertex + '\n' +
                    fragment + '\n' + (prepared ? content_hash_of(scene, **prepared) : std::string());
  // A known mistake in the textures draws the same shaders differently.
  if (!(textures == sheet_.textures)) key += '\n' + textures.canonical();
  // So do other passes before them, or a full-screen draw.
  if (!task.passes.empty() || task.fullscreen) {
    key += "\npasses";
    for (const std::string& pass : task.passes) key += ' ' + pass;
    if (task.fullscreen) key += " fullscreen";
  }
  return task.id + "-" + scene.id + "-" + hex64(content_hash(key));
}

Result<std::string> Grader::scene_hash(const SceneSpec& scene) {
  auto prepared = prepare(scene);
  if (!prepared) return prepared.diagnostics();
  return content_hash_of(scene, **prepared);
}

Result<ReferenceImage> Grader::baked_image(const TaskSpec& task, const SceneSpec& scene,
                                           const Solution& solution) {
  const fs::path& path = solution.baked_path;
  if (!baked_manifest_) {
    // Read once; a missing or broken manifest only costs the staleness check.
    baked_manifest_ = nlohmann::json::object();
    if (auto text = read_file(sheet_.baked_images_dir / "manifest.json")) {
      auto parsed = nlohmann::json::parse(*text, nullptr, false);
      if (!parsed.is_discarded() && parsed.is_object()) baked_manifest_ = std::move(parsed);
    }
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    return single_error(display_path(path), 0,
                        "no image of " + solution.name + " for task '" + task.id + "', scene '" +
                            scene.id + "': its shaders are not in " +
                            display_path(solution.shader_dir) +
                            " and no baked image is here (a tutor makes them with "
                            "`shadergrade bake`)");
  }
  // Decoded once into the cache: a kit's check reads every known mistake's
  // image of a failing scene, and decoding a PNG costs far more than the bytes.
  Result<Image> image = [&]() -> Result<Image> {
    fs::path cached;
    if (!options_.cache_dir.empty()) {
      cached = options_.cache_dir / ("baked-" + hex64(content_hash(file_bytes(path))) + ".img");
      if (auto hit = read_cached_image(cached)) return std::move(*hit);
    }
    auto decoded = read_image(path);
    if (decoded && !cached.empty()) {
      fs::create_directories(options_.cache_dir, ec);
      (void)write_cached_image(*decoded, cached, CacheFormat::bytes);
    }
    return decoded;
  }();
  if (!image) return image.diagnostics();
  if (image->width != scene.width || image->height != scene.height) {
    return single_error(display_path(path), 0,
                        "baked image is " + std::to_string(image->width) + "x" +
                            std::to_string(image->height) + " but the scene renders at " +
                            std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                            "; bake the references again");
  }
  ReferenceImage baked{std::make_shared<const Image>(std::move(image.value())), "baked", {}};
  const auto& entries = (*baked_manifest_)["images"];
  auto hash = scene_hash(scene);
  if (hash && entries.is_object() && entries.contains(solution.manifest_entry) &&
      entries[solution.manifest_entry].value("scene_hash", std::string()) != *hash) {
    baked.warnings.warning(display_path(path), 0,
                           "this baked image was made for an earlier version of scene '" +
                               scene.id + "'; a tutor should run `shadergrade bake` again");
  }
  return baked;
}

Result<ReferenceImage> Grader::solution_image(const TaskSpec& task, const SceneSpec& scene,
                                              const Solution& solution) {
  // A scene the sheet does not hold (the viewer's moved camera) is drawn
  // afresh every time: neither kept in memory nor on disk, so orbiting
  // costs no memory, and never answered by a baked image of another view.
  const bool sheet_scene = of_the_sheet(scene);
  // Without a cache folder a forgotten image would be drawn (or decoded) again.
  const bool memoize = solution.memoize && sheet_scene &&
                       (options_.remember_references || options_.cache_dir.empty());
  if (memoize) {
    if (auto it = images_.find(solution.memo); it != images_.end()) return it->second;
  }
  auto remember = [&](ReferenceImage image) {
    if (memoize) images_[solution.memo] = image;
    return image;
  };

  std::error_code ec;
  const bool have_shaders = has_shaders(task, solution);
  if (!have_shaders && !sheet_scene) {
    return single_error(display_path(solution.shader_dir), 0,
                        "no image of " + solution.name + " for this view of scene '" + scene.id +
                            "': baked images show the sheet's own views, and its shaders are "
                            "not here");
  }
  if (!have_shaders || (options_.prefer_baked && sheet_scene)) {
    auto baked = baked_image(task, scene, solution);
    if (baked) return remember(*baked);
    if (!have_shaders) return baked;
  }

  // (cache_file_read_first below follows the order of the steps above.)
  fs::path cached = render_cache_file(task, scene, solution).value_or(fs::path());
  if (!cached.empty()) {
    if (auto image = read_cached_image(cached)) {
      return remember({std::make_shared<const Image>(std::move(*image)), "cached", {}});
    }
  }

  if (offline_) return single_error(display_path(cached), 0, "not rendered while preloading");

  // Solution programs are kept for the whole run: every scene of a task uses one.
  const std::string program_key = task.id + "\n" + solution.shader_dir.string();
  ProgramId program = 0;
  if (auto it = solution_programs_.find(program_key); it != solution_programs_.end()) {
    program = it->second;
  } else {
    Diagnostics diagnostics;
    auto built = build(task, solution.shader_dir, diagnostics);
    if (!built) {
      Diagnostics out;
      out.error(display_path(solution.shader_dir), 0,
                solution.name + " of task '" + task.id + "' does not build:");
      out.append(diagnostics);
      return out;
    }
    program = *built;
    solution_programs_[program_key] = program;
  }
  set_activity("rendering " + solution.name + " of task '" + task.id + "', scene '" + scene.id +
               "'");
  auto image = draw(task, program, scene, solution.textures);
  if (!image) return image.diagnostics();
  if (!cached.empty()) {
    fs::create_directories(options_.cache_dir, ec);
    // A cache that cannot be written only costs time; the render is still good.
    (void)write_cached_image(*image, cached, CacheFormat::bytes);
  }
  return remember({std::make_shared<const Image>(std::move(image.value())), "rendered", {}});
}

bool Grader::has_shaders(const TaskSpec& task, const Solution& solution) const {
  std::error_code ec;
  return !solution.shader_dir.empty() &&
         fs::is_regular_file(solution.shader_dir / task.vertex_file, ec) &&
         fs::is_regular_file(solution.shader_dir / task.fragment_file, ec);
}

std::optional<fs::path> Grader::render_cache_file(const TaskSpec& task, const SceneSpec& scene,
                                                  const Solution& solution) {
  if (options_.cache_dir.empty() || !of_the_sheet(scene)) return std::nullopt;
  return options_.cache_dir /
         (render_key(task, scene, solution.shader_dir, solution.textures) + ".img");
}

std::optional<fs::path> Grader::cache_file_read_first(const TaskSpec& task, const SceneSpec& scene,
                                                      const Solution& solution) {
  const bool sheet_scene = of_the_sheet(scene);
  if (solution.memoize && sheet_scene && images_.count(solution.memo) > 0) return std::nullopt;
  if (!has_shaders(task, solution) || (options_.prefer_baked && sheet_scene)) return std::nullopt;
  return render_cache_file(task, scene, solution);
}

Result<ReferenceImage> Grader::reference(const TaskSpec& task, const SceneSpec& scene) {
  Stopwatch watch(times_.reference);
  return solution_image(task, scene,
                        {"reference/" + task.id + "/" + scene.id, "the reference solution",
                         sheet_.reference_dir, baked_image_path(sheet_, task.id, scene.id),
                         task.id + "/" + scene.id, /*memoize=*/true, sheet_.textures});
}

}  // namespace sg
