// The Grader: scenes prepared once, the draws every render takes, and the
// task loop that grades a student's folder. The reference store is in
// references.cpp, the diagnosis in diagnose.cpp, the scoring in results.cpp.
#include "shadergrade/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <thread>

#include "shadergrade/contract.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/lean.hpp"
#include "shadergrade/mesh.hpp"
#include "shadergrade/task_files.hpp"
#include "shadergrade/text.hpp"
#include "shadergrade/texture.hpp"

#include "image_cache.hpp"
#include "stopwatch.hpp"

namespace sg {

namespace fs = std::filesystem;
using cache::CacheFormat;
using cache::file_bytes;
using cache::kRenderRevision;
using cache::read_cached_image;
using cache::write_cached_image;

namespace {

// A 1x1 texture bound where a scene has none, so a shader that samples a map
// the scene lacks gets a defined value: a flat normal, a white albedo.
Image solid_texture(float r, float g, float b) {
  Image image(1, 1);
  image.pixel(0, 0)[0] = r;
  image.pixel(0, 0)[1] = g;
  image.pixel(0, 0)[2] = b;
  return image;
}

// A scene's entry before (or without) rendering it.
SceneResult unrendered(const SceneSpec& scene) {
  SceneResult s;
  s.scene_id = scene.id;
  s.description = scene.description;
  s.description_translations = scene.description_translations;
  s.hidden = scene.hidden;
  return s;
}

ProgramBindings contract_bindings(const ShaderInterface& interface) {
  ProgramBindings out;
  for (const auto& a : interface.attributes)
    if (a.location >= 0) out.attributes.emplace_back(a.name, a.location);
  for (const auto& o : interface.outputs)
    if (o.location >= 0) out.fragment_outputs.emplace_back(o.name, o.location);
  return out;
}

}  // namespace

std::string display_path(const fs::path& path) {
  std::error_code ec;
  // A batch's children work in temporary folders; their messages should
  // name files as the tutor, in the batch's folder, sees them.
  const char* base = std::getenv("SHADERGRADE_DISPLAY_BASE");
  const fs::path cwd = base && *base ? fs::path(base) : fs::current_path(ec);
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  if (!ec) {
    const fs::path relative = absolute.lexically_relative(cwd);
    if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
  }
  return path.generic_string();
}

fs::path baked_image_path(const SheetSpec& sheet, const std::string& task_id,
                          const std::string& scene_id) {
  return sheet.baked_images_dir / task_id / (scene_id + ".png");
}

fs::path baked_mistake_path(const SheetSpec& sheet, const std::string& task_id,
                            const std::string& mistake_id, const std::string& scene_id) {
  return sheet.baked_images_dir / "mistakes" / task_id / mistake_id / (scene_id + ".png");
}

Result<ShaderSource> read_shader(const fs::path& path, ShaderStage stage, const fs::path& root) {
  const std::string shown = display_path(path);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) {
    return single_error(shown, 0, "file not found: the task needs this shader");
  }
  if (!root.empty()) {
    // A submission is graded on its own files: a link out of it could read
    // the reference solution, or anything else the grader may read.
    const fs::path real = fs::weakly_canonical(path, ec);
    const fs::path real_root = fs::weakly_canonical(root, ec);
    const fs::path inside = real.lexically_relative(real_root);
    if (ec || inside.empty() || *inside.begin() == "..") {
      return single_error(shown, 0,
                          "a symbolic link to " + real.generic_string() +
                              ", outside the submission's folder: submit the shader itself");
    }
  }
  if (!fs::exists(path, ec)) {
    return single_error(shown, 0, "a symbolic link to a file that does not exist");
  }
  if (!fs::is_regular_file(path, ec)) {
    return single_error(shown, 0,
                        fs::is_directory(path, ec)
                            ? "a folder, not a shader file"
                            : "not a regular file (a device, a named pipe or a socket)");
  }
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxShaderSourceBytes) {
    return single_error(shown, 0,
                        "the file is " + std::to_string(size >> 20) +
                            " MiB; the harness accepts shaders of at most " +
                            std::to_string(kMaxShaderSourceBytes >> 20) +
                            " MiB: is this really the shader source?");
  }
  auto text = read_file(path);
  if (!text) return single_error(shown, 0, "cannot be read");
  return ShaderSource{stage, shown, std::move(*text)};
}

// What the texture settings make of a scene's images.
struct Grader::DerivedTextures {
  std::map<std::string, MadeTexture> textures;  // by sampler
};

// Everything a scene needs on the GPU side, loaded once per process.
struct Grader::PreparedScene {
  Mesh mesh;
  std::map<std::string, Image> images;  // every image slot of the contract
  // Of every asset's bytes, the contract and the texture recipes; a scene's
  // content hash adds its own text (content_hash_of).
  std::uint64_t asset_hash = 0;
  // Which images these are (images_key): scenes that differ only in their
  // mesh share the textures made of them (Grader::derived).
  std::string images_key;
};

Grader::Grader(SheetSpec sheet, GraderOptions options)
    : sheet_(std::move(sheet)), options_(std::move(options)) {}

Grader::~Grader() {
  if (backend_) {
    for (const auto& [key, program] : solution_programs_) backend_->release_program(program);
    for (const auto& [name, program] : pass_programs_) backend_->release_program(program);
  }
}

void Grader::use_backend(std::unique_ptr<Backend> backend) {
  backend_ = std::move(backend);
  backend_tried_ = true;
}

Result<Backend*> Grader::backend() {
  if (!backend_tried_) {
    backend_tried_ = true;
    Stopwatch watch(times_.backend_setup);
    auto created = create_backend(options_.backend);
    if (created.ok()) {
      backend_ = std::move(created.value());
    } else {
      backend_error_ = created.diagnostics();
    }
  }
  if (!backend_) return backend_error_;
  return backend_.get();
}

Grader::Activity Grader::activity() const {
  std::lock_guard<std::mutex> lock(activity_mutex_);
  return activity_;
}

void Grader::set_activity(std::string what, bool student_render) {
  std::lock_guard<std::mutex> lock(activity_mutex_);
  activity_.what = std::move(what);
  activity_.since = std::chrono::steady_clock::now();
  activity_.student_render = student_render;
}

void Grader::set_task(const std::string& task_id) {
  int index = -1;
  for (std::size_t i = 0; i < sheet_.tasks.size(); ++i) {
    if (sheet_.tasks[i].id == task_id) index = static_cast<int>(i);
  }
  task_index_.store(index, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(activity_mutex_);
  activity_.task = task_id;
  activity_.task_since = std::chrono::steady_clock::now();
  activity_.endless_loop.clear();
}

Result<std::string> Grader::renderer() {
  auto info = backend_info();
  if (!info) return info.diagnostics();
  return info->description();
}

Result<BackendInfo> Grader::backend_info() {
  if (assumed_backend_) return *assumed_backend_;
  auto b = backend();
  if (!b) return b.diagnostics();
  return (*b)->info();
}

void Grader::assume_backend(BackendInfo info) { assumed_backend_ = std::move(info); }

void Grader::preload_references() {
  offline_ = true;
  for (const TaskSpec& task : sheet_.tasks) {
    for (const SceneSpec* scene : scenes_of(task)) {
      (void)reference(task, *scene);
      // The textures a student's render binds, made (mip levels and all)
      // once here rather than in every child.
      if (auto prepared = prepare(*scene)) (void)derived(**prepared, sheet_.textures);
    }
  }
  (void)mistakes();
  offline_ = false;
  times_ = PhaseTimes{};  // the children's times are their own
}

std::vector<const SceneSpec*> Grader::scenes_of(const TaskSpec& task) const {
  std::vector<const SceneSpec*> out;
  for (const auto& id : task.scenes) {
    const SceneSpec* scene = sheet_.find_scene(id);
    if (scene && (!scene->hidden || options_.include_hidden)) out.push_back(scene);
  }
  return out;
}

namespace {

// What a scene's images are made from, by path.
std::string images_key(const SceneSpec& scene, const Contract& contract) {
  std::string key;
  for (const ImageSlot& slot : contract.images) {
    auto given = scene.images.find(slot.id);
    key += slot.id + '=' +
           (given == scene.images.end() ? std::string("missing")
                                        : given->second.canonical() + ' ' +
                                              given->second.file.string()) +
           '\n';
  }
  return key;
}

// What a scene's mesh and images are made from, by path: the key of what
// prepare() loads. Two scenes that differ only in camera, light or material
// (the viewer's every move) share it.
std::string asset_key(const SceneSpec& scene, const Contract& contract) {
  return scene.mesh.canonical() + '\n' + scene.mesh.obj.string() + '\n' +
         images_key(scene, contract);
}

}  // namespace

Result<const Grader::PreparedScene*> Grader::prepare(const SceneSpec& scene) {
  const std::string key = asset_key(scene, sheet_.contract);
  if (auto it = scenes_.find(key); it != scenes_.end()) return it->second.get();

  auto prepared = std::make_unique<PreparedScene>();
  // The bytes of every asset file, hashed below with the scene's text.
  std::string hash_input;

  switch (scene.mesh.kind) {
    case MeshSpec::Kind::sphere:
      prepared->mesh = make_sphere(scene.mesh.segments, scene.mesh.rings, scene.mesh.mirror_u);
      break;
    case MeshSpec::Kind::torus:
      prepared->mesh = make_torus(scene.mesh.major_radius, scene.mesh.minor_radius,
                                  scene.mesh.segments, scene.mesh.sides);
      break;
    case MeshSpec::Kind::plane:
      prepared->mesh = make_plane(scene.mesh.size, scene.mesh.subdivisions, scene.mesh.uv_scale);
      break;
    case MeshSpec::Kind::cube:
      prepared->mesh = make_cube(scene.mesh.size);
      break;
    case MeshSpec::Kind::obj: {
      auto mesh = load_obj(scene.mesh.obj);
      if (!mesh) return mesh.diagnostics();
      prepared->mesh = std::move(mesh.value());
      hash_input += file_bytes(scene.mesh.obj);
      break;
    }
  }

  auto load_texture = [&](const TextureSpec& spec, Image& out) -> Diagnostics {
    const std::string bytes = file_bytes(spec.file);
    hash_input += bytes;
    // Decoded textures are cached like reference renders, so a warm check
    // never needs the image library to read anything.
    fs::path cached;
    if (!options_.cache_dir.empty()) {
      cached =
          options_.cache_dir /
          ("texture-" +
           hex64(content_hash(spec.canonical() + '\n' + bytes, content_hash(kRenderRevision))) +
           ".f32");
      if (auto image = read_cached_image(cached)) {
        out = std::move(*image);
        return {};
      }
    }
    auto image = read_image(spec.file);
    if (!image) return image.diagnostics();
    out = spec.from_height ? normal_map_from_height(height_from_image(*image), spec.strength)
                           : std::move(image.value());
    if (!cached.empty()) {
      std::error_code ec;
      fs::create_directories(options_.cache_dir, ec);
      (void)write_cached_image(out, cached, CacheFormat::floats);
    }
    return {};
  };
  for (const ImageSlot& slot : sheet_.contract.images) {
    Image& image = prepared->images[slot.id];
    if (auto given = scene.images.find(slot.id); given != scene.images.end()) {
      if (auto d = load_texture(given->second, image); d.has_errors()) return d;
    } else {
      image = solid_texture(slot.missing.r, slot.missing.g, slot.missing.b);
    }
  }
  // The contract and the textures it makes decide what a render shows.
  hash_input += '\n' + sheet_.contract.canonical() + sheet_.textures.canonical();
  for (const PassSpec& pass : sheet_.contract.passes)
    hash_input += file_bytes(pass.vertex_file) + '\n' + file_bytes(pass.fragment_file);
  prepared->asset_hash = content_hash(hash_input);
  prepared->images_key = images_key(scene, sheet_.contract);
  const PreparedScene* result = prepared.get();
  scenes_[key] = std::move(prepared);
  return result;
}

std::string Grader::content_hash_of(const SceneSpec& scene, const PreparedScene& prepared) const {
  return hex64(content_hash(scene.canonical(), prepared.asset_hash));
}

bool Grader::of_the_sheet(const SceneSpec& scene) const {
  const SceneSpec* own = sheet_.find_scene(scene.id);
  return own != nullptr && (own == &scene || own->canonical() == scene.canonical());
}

Result<ProgramId> Grader::build(const TaskSpec& task, const fs::path& dir,
                                Diagnostics& diagnostics) {
  auto vertex = read_shader(dir / task.vertex_file, ShaderStage::vertex, dir);
  auto fragment = read_shader(dir / task.fragment_file, ShaderStage::fragment, dir);
  diagnostics.append(vertex.diagnostics());
  diagnostics.append(fragment.diagnostics());
  if (!vertex || !fragment) return diagnostics;
  return build_sources(task, *vertex, *fragment, dir, diagnostics);
}

Result<ProgramId> Grader::build_sources(const TaskSpec& task, const ShaderSource& vertex,
                                        const ShaderSource& fragment, const fs::path& dir,
                                        Diagnostics& diagnostics) {
  set_activity("compiling the shaders of task '" + task.id + "' in " + display_path(dir));
  {
    Stopwatch watch(times_.validate);
    ValidationResult validation =
        validate_program(vertex, fragment, sheet_.interface, sheet_.validation);
    diagnostics.append(validation.diagnostics);
    if (!validation.ok()) return diagnostics;
  }

  auto b = backend();
  if (!b) return b.diagnostics();
  Stopwatch watch(times_.compile);
  auto program = (*b)->build_program(vertex, fragment, contract_bindings(sheet_.interface));
  diagnostics.append(program.diagnostics());
  return program;
}

const Grader::DerivedTextures& Grader::derived(const PreparedScene& scene,
                                               const TextureSettings& settings) {
  auto& slot = derived_[settings.canonical() + '\n' + scene.images_key];
  if (slot) return *slot;
  slot = std::make_unique<DerivedTextures>();
  slot->textures = make_textures(settings, scene.images);
  return *slot;
}

Diagnostics Grader::build_passes(const TaskSpec& task) {
  Diagnostics diagnostics;
  for (const std::string& name : task.passes) {
    if (const PassSpec* pass = sheet_.contract.find_pass(name)) {
      auto program = pass_program(*pass);
      if (!program) diagnostics.append(program.diagnostics());
    }
  }
  return diagnostics;
}

Result<ProgramId> Grader::pass_program(const PassSpec& pass) {
  if (auto it = pass_programs_.find(pass.name); it != pass_programs_.end()) return it->second;
  if (auto it = pass_failures_.find(pass.name); it != pass_failures_.end()) return it->second;
  auto b = backend();
  if (!b) return b.diagnostics();
  Diagnostics diagnostics;
  auto vertex = read_shader(pass.vertex_file, ShaderStage::vertex, {});
  auto fragment = read_shader(pass.fragment_file, ShaderStage::fragment, {});
  diagnostics.append(vertex.diagnostics());
  diagnostics.append(fragment.diagnostics());
  if (vertex && fragment) {
    auto program = (*b)->build_program(*vertex, *fragment, contract_bindings(sheet_.interface));
    if (program) {
      pass_programs_[pass.name] = *program;
      return program;
    }
    diagnostics.append(program.diagnostics());
  }
  // The sheet's own shaders: no student can mend them.
  Diagnostics out;
  out.error(display_path(sheet_.file), pass.line,
            "the sheet's pass '" + pass.name + "' does not build:");
  out.append(diagnostics);
  pass_failures_[pass.name] = out;
  return out;
}

Result<Image> Grader::draw(const TaskSpec& task, ProgramId program, const SceneSpec& scene,
                           const TextureSettings& textures) {
  auto prepared = prepare(scene);
  if (!prepared) return prepared.diagnostics();
  auto b = backend();
  if (!b) return b.diagnostics();
  const DerivedTextures& made = derived(**prepared, textures);
  const std::vector<VertexStream> streams = vertex_streams(sheet_.contract);
  const std::vector<TextureBinding> bound = texture_bindings(textures, made.textures);
  // One draw of the sheet's contract: the scene's mesh, or a full-screen
  // triangle, seen as `view` says.
  PassViews views;
  std::vector<std::string> drawn;
  auto call_for = [&](const SceneSpec& view, bool fullscreen) -> Result<DrawCall> {
    auto uniforms = contract_uniforms(sheet_.contract, textures, view, made.textures, views);
    if (!uniforms) return uniforms.diagnostics();
    DrawCall call;
    call.mesh = fullscreen ? &fullscreen_triangle() : &(*prepared)->mesh;
    call.streams = streams;
    call.uniforms = std::move(uniforms.value());
    call.textures = bound;
    call.targets = target_samplers(textures, drawn);
    call.width = view.width;
    call.height = view.height;
    call.clear_color = view.background;
    return call;
  };
  std::vector<RenderPass> passes;
  for (const std::string& name : task.passes) {
    const PassSpec* spec = sheet_.contract.find_pass(name);
    if (!spec) continue;  // the loader refuses such a task
    auto pass_program_id = pass_program(*spec);
    if (!pass_program_id) return pass_program_id.diagnostics();
    RenderPass pass;
    pass.program = *pass_program_id;
    pass.target = pass_target(*spec, textures);
    // The scene from the pass's camera; a cube is drawn once per face.
    const SceneSpec seen = pass_scene(sheet_.contract, *spec, scene);
    const int faces = spec->target == "cube" ? 6 : 1;
    for (int face = 0; face < faces; ++face) {
      auto call = faces == 1
                      ? call_for(seen, spec->fullscreen)
                      : call_for(pass_scene(sheet_.contract, *spec, scene, face), spec->fullscreen);
      if (!call) return call.diagnostics();
      pass.calls.push_back(std::move(call.value()));
    }
    views[name] = pass_view(seen);
    drawn.push_back(name);
    passes.push_back(std::move(pass));
  }
  auto call = call_for(scene, task.fullscreen);
  if (!call) return call.diagnostics();
  // What an 8-bit display shows: the written PNGs then hold exactly what was
  // compared, so `shadergrade compare` on them reproduces the verdict.
  call->to_8bit_levels = true;
  return passes.empty() ? (*b)->draw(program, *call) : (*b)->draw_passes(passes, program, *call);
}

Result<Image> Grader::render(const TaskSpec& task, const SceneSpec& scene,
                             const fs::path& shader_dir,
                             const std::optional<TextureSettings>& textures) {
  Diagnostics diagnostics;
  auto program = build(task, shader_dir, diagnostics);
  if (!program) return diagnostics;
  set_activity("rendering scene '" + scene.id + "' of task '" + task.id + "'");
  Result<Image> image = [&] {
    Stopwatch watch(times_.render);
    return draw(task, *program, scene, textures.value_or(sheet_.textures));
  }();
  (*backend())->release_program(*program);
  return image;
}

namespace {

// The backend's warnings about a render that worked (NaN or infinite
// colours), addressed to the student's shader with the usual causes.
void tell_render_warnings(const Diagnostics& warnings, const SceneSpec& scene,
                          const std::string& fragment_file, Diagnostics& out) {
  for (const Diagnostic& d : warnings) {
    out.warning(fragment_file, 0,
                "in scene '" + scene.id + "', " + d.message +
                    ": look for a division by zero, normalize() of a zero vector, or sqrt(), "
                    "log() or pow() of a negative number");
  }
}

}  // namespace

TaskResult Grader::run_task(const TaskSpec& task, const fs::path& student_dir) {
  set_task(task.id);
  struct TaskDone {
    Grader* grader;
    ~TaskDone() { grader->set_task(""); }
  } done{this};
  TaskResult result;
  result.task_id = task.id;
  result.title = task.title;
  result.max_points = task.points;

  const auto scenes = scenes_of(task);
  // The sheet's passes first: a pass that does not build is the sheet's
  // fault, said once, not once per scene, and no student's.
  if (Diagnostics passes = build_passes(task); passes.has_errors()) {
    result.diagnostics.append(passes);
    result.reference_missing = true;
    result.verdict = Verdict::error;
    for (const SceneSpec* scene : scenes) result.scenes.push_back(unrendered(*scene));
    return result;
  }
  auto sources = student_sources(task, student_dir, result);
  auto program = sources ? build_sources(task, sources->vertex, sources->fragment,
                                         sources->folder, result.diagnostics)
                         : Result<ProgramId>(result.diagnostics);
  if (!program) {
    result.verdict = Verdict::error;
    for (const SceneSpec* scene : scenes) result.scenes.push_back(unrendered(*scene));
    return result;
  }
  // A loop the validation found endless names the watchdog's verdict if a
  // render of these shaders does not end.
  for (const Diagnostic& d : result.diagnostics) {
    if (d.key == "glsl.runaway_loop" || d.key == "glsl.endless_loop") {
      std::lock_guard<std::mutex> lock(activity_mutex_);
      activity_.endless_loop = fs::path(d.file).filename().string() + ":" + std::to_string(d.line);
      break;
    }
  }

  FlipOptions flip;
  flip.pixels_per_degree = sheet_.pixels_per_degree;
  flip.threads = options_.flip_threads;
  bool told_render_warnings = false;  // once per task: every scene would say the same
  bool any_error = false;
  for (const SceneSpec* scene : scenes) {
    SceneResult s = unrendered(*scene);
    set_activity("rendering scene '" + scene->id + "' of task '" + task.id + "'",
                 /*student_render=*/true);
    Result<Image> image = [&] {
      Stopwatch watch(times_.render);
      return draw(task, *program, *scene, sheet_.textures);
    }();
    auto reference_image = reference(task, *scene);
    set_activity("comparing scene '" + scene->id + "' of task '" + task.id + "'");
    if (!image) {
      result.diagnostics.append(image.diagnostics());
      s.diagnostics = image.diagnostics();
      any_error = true;
    } else if (!reference_image) {
      result.diagnostics.append(reference_image.diagnostics());
      s.diagnostics = reference_image.diagnostics();
      result.reference_missing = true;
      any_error = true;
    } else {
      result.diagnostics.append(reference_image->warnings);
      s.rendered = true;
      s.student = std::move(image.value());
      if (!told_render_warnings && !image.diagnostics().empty()) {
        tell_render_warnings(image.diagnostics(), *scene, sources->fragment.path,
                             result.diagnostics);
        told_render_warnings = true;
      }
      s.reference = reference_image->image;
      s.reference_origin = reference_image->origin;
      {
        Stopwatch watch(times_.compare);
        s.comparison = compare_images(
            *s.reference, s.student, task.tolerance, flip,
            options_.keep_passing_images ? MapsKept::always : MapsKept::when_failing);
      }
      s.passed = s.comparison.passed();
      if (s.passed && !options_.keep_passing_images) {
        s.student = Image();
        s.reference.reset();
      }
    }
    result.scenes.push_back(std::move(s));
  }
  (*backend())->release_program(*program);
  if (options_.diagnose) diagnose_failing_scenes(task, result);

  const int total = static_cast<int>(result.scenes.size());
  const int passed = result.scenes_passed();
  result.points = std::max(0.0, task_points(task.points, passed, total) - result.deducted);
  result.verdict = task_verdict(passed, total, any_error);
  return result;
}

void Grader::warm_up_validation(const fs::path& dir,
                                const std::vector<std::string>& task_ids) const {
  for (const auto& task : sheet_.tasks) {
    if (!task_ids.empty() &&
        std::find(task_ids.begin(), task_ids.end(), task.id) == task_ids.end()) {
      continue;
    }
    // The files the task will grade, as it finds them; read_shader's checks
    // apply: no link out of the folder, no huge file.
    const auto places = find_task_files(dir, task.vertex_file, task.fragment_file, sheet_.id);
    if (places.empty() || !places.front().complete()) continue;
    for (const auto& [file, stage] :
         {std::pair{places.front().vertex->path, ShaderStage::vertex},
          std::pair{places.front().fragment->path, ShaderStage::fragment}}) {
      if (auto source = read_shader(file, stage, dir)) {
        normalise_editor_habits(source->text);
        sg::warm_up_validation(source->text);
      }
    }
  }
}

CheckResult Grader::check(const fs::path& student_dir, const std::vector<std::string>& task_ids,
                          const std::map<std::string, Settled>& settled) {
  CheckResult result;
  result.sheet_id = sheet_.id;
  result.sheet_version = sheet_.version;
  result.student_dir = display_path(student_dir);
  std::error_code ec;
  if (!fs::is_directory(student_dir, ec)) {
    result.diagnostics.error(display_path(student_dir), 0, "the student folder does not exist");
  }
  for (const auto& id : task_ids) {
    if (!sheet_.find_task(id)) {
      std::vector<std::string> known;
      for (const auto& t : sheet_.tasks) known.push_back(t.id);
      result.diagnostics.error(display_path(sheet_.file), 0,
                               "there is no task '" + id + "'; the tasks are " + join_names(known));
    }
  }
  if (result.diagnostics.has_errors()) return result;
  tell_skipped_entries(student_dir, result);

  {
    // The first validation would wait some 40 ms for glslang's built-in
    // declarations; they are made while the GL context is.
    std::vector<std::string> to_run;
    for (const auto& task : sheet_.tasks) {
      const bool wanted = task_ids.empty() || std::find(task_ids.begin(), task_ids.end(),
                                                        task.id) != task_ids.end();
      if (wanted && settled.count(task.id) == 0) to_run.push_back(task.id);
    }
    std::jthread warm_up([&] { warm_up_validation(student_dir, to_run); });
    if (auto info = backend_info(); info) {
      result.backend = *info;
      result.renderer = info->description();
    } else {
      result.diagnostics.append(info.diagnostics());
      return result;
    }
  }
  for (const auto& task : sheet_.tasks) {
    if (!task_ids.empty() &&
        std::find(task_ids.begin(), task_ids.end(), task.id) == task_ids.end()) {
      continue;
    }
    if (auto known = settled.find(task.id); known != settled.end()) {
      TaskResult t;
      t.task_id = task.id;
      t.title = task.title;
      t.verdict = known->second.verdict;
      t.max_points = task.points;
      t.diagnostics.error(display_path(student_dir), 0, known->second.message);
      result.tasks.push_back(std::move(t));
      continue;
    }
    result.tasks.push_back(run_task(task, student_dir));
  }
  if (options_.diagnose) warn_of_broken_catalogue(result);
  return result;
}

void Grader::diagnose_failing_scenes(const TaskSpec& task, TaskResult& result) {
  for (SceneResult& s : result.scenes) {
    if (s.passed || !s.rendered || s.mistake) continue;
    const SceneSpec* scene = sheet_.find_scene(s.scene_id);
    if (scene == nullptr) continue;
    s.mistake = diagnose(task, *scene, s.student, s.comparison);
  }
  settle_equal_matches(result.scenes);
}

// (A translation's slip is the tutor's to see, in bake or validate: the
// diagnosis goes on.)
void Grader::warn_of_broken_catalogue(CheckResult& result) {
  if (result.all_passed() || !mistakes_diagnostics().has_errors()) return;
  for (const Diagnostic& d : mistakes_diagnostics()) {
    result.diagnostics.warning(d.file, d.line,
                               "known-mistakes catalogue: " + d.message +
                                   " (failing scenes are not matched against known mistakes)",
                               d.column);
  }
}

}  // namespace sg
