#include "shadergrade/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "edit_merge.hpp"
#include "shadergrade/contract.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/lean.hpp"
#include "shadergrade/mesh.hpp"
#include "shadergrade/text.hpp"
#include "shadergrade/texture.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

// Bumped whenever a change to the harness changes what a render looks like
// (meshes, texture generation, the backend),
// so cached reference images are not reused across such a change.
constexpr const char* kRenderRevision = "2";

class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

// Bytes for a content hash; a file that cannot be read hashes as empty and
// its reader reports it.
std::string file_bytes(const fs::path& path) { return read_file(path).value_or(std::string()); }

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

// The cache stores raw pixels: decoding a PNG costs milliseconds, reading
// the bytes from the page cache a fraction of that. Layout: an 8-byte magic,
// width and height as int32, then width * height * 3 samples: floats for
// textures, bytes for renders (which are quantised to 8 bits anyway, so the
// bytes hold them exactly at a quarter of the size).
constexpr char kFloatMagic[8] = {'S', 'G', 'I', 'M', 'G', '0', '1', '\n'};
constexpr char kByteMagic[8] = {'S', 'G', 'I', 'M', 'G', '0', '8', '\n'};

enum class CacheFormat { floats, bytes };

// Several processes may fill one cache; each writes its own temporary file.
bool write_cached_image(const Image& image, const fs::path& path, CacheFormat format) {
  const std::int32_t size[2] = {image.width, image.height};
  const std::string_view header(reinterpret_cast<const char*>(size), sizeof size);
  if (format == CacheFormat::floats) {
    return write_file_atomically(
               path, {std::string_view(kFloatMagic, sizeof kFloatMagic), header,
                      std::string_view(reinterpret_cast<const char*>(image.pixels.data()),
                                       image.pixels.size() * sizeof(float))})
        .empty();
  }
  std::string bytes(image.pixels.size(), '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const float v = std::clamp(image.pixels[i], 0.0f, 1.0f);
    bytes[i] = static_cast<char>(static_cast<std::uint8_t>(std::lround(v * 255.0f)));
  }
  return write_file_atomically(path,
                               {std::string_view(kByteMagic, sizeof kByteMagic), header, bytes})
      .empty();
}

std::optional<Image> read_cached_image(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[sizeof kFloatMagic];
  std::int32_t size[2];
  if (!in.read(magic, sizeof magic) || !in.read(reinterpret_cast<char*>(size), sizeof size) ||
      size[0] <= 0 || size[1] <= 0 || size[0] > 16384 || size[1] > 16384) {
    return std::nullopt;
  }
  Image image(size[0], size[1]);
  if (std::memcmp(magic, kFloatMagic, sizeof magic) == 0) {
    if (!in.read(reinterpret_cast<char*>(image.pixels.data()),
                 static_cast<std::streamsize>(image.pixels.size() * sizeof(float)))) {
      return std::nullopt;
    }
    return image;
  }
  if (std::memcmp(magic, kByteMagic, sizeof magic) != 0) return std::nullopt;
  std::string bytes(image.pixels.size(), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return std::nullopt;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    image.pixels[i] = static_cast<float>(static_cast<std::uint8_t>(bytes[i])) / 255.0f;
  }
  return image;
}

// Mean absolute difference of two same-sized images over all channels: a
// cheap distance that ranks the known mistakes before FLIP confirms one.
double mean_absolute_difference(const Image& a, const Image& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1e30;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::fabs(a.pixels[i] - b.pixels[i]);
  return sum / static_cast<double>(a.pixels.size());
}

}  // namespace

double task_points(double max_points, int scenes_passed, int scenes_total) {
  if (scenes_total <= 0) return 0.0;
  return max_points * scenes_passed / scenes_total;
}

Verdict task_verdict(int scenes_passed, int scenes_total, bool any_scene_error) {
  if (any_scene_error && scenes_passed == 0) return Verdict::error;
  return scenes_total > 0 && scenes_passed == scenes_total ? Verdict::pass : Verdict::fail;
}

int TaskResult::scenes_passed() const {
  int n = 0;
  for (const auto& s : scenes) n += s.passed ? 1 : 0;
  return n;
}

bool CheckResult::setup_failed() const {
  if (diagnostics.has_errors()) return true;
  for (const auto& t : tasks)
    if (t.reference_missing) return true;
  return false;
}

double CheckResult::score() const {
  double total = 0;
  for (const auto& t : tasks) total += t.points;
  return total;
}

double CheckResult::max_score() const {
  double total = 0;
  for (const auto& t : tasks) total += t.max_points;
  return total;
}

bool CheckResult::all_passed() const {
  if (diagnostics.has_errors() || tasks.empty()) return false;
  for (const auto& t : tasks)
    if (t.verdict != Verdict::pass) return false;
  return true;
}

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
  // By TextureSettings::canonical(); made on first use.
  mutable std::map<std::string, std::unique_ptr<DerivedTextures>> derived;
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

void Grader::set_activity(std::string what) {
  std::lock_guard<std::mutex> lock(activity_mutex_);
  activity_.what = std::move(what);
  activity_.since = std::chrono::steady_clock::now();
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
    for (const SceneSpec* scene : scenes_of(task)) (void)reference(task, *scene);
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

// What a scene's mesh and images are made from, by path: the key of what
// prepare() loads. Two scenes that differ only in camera, light or material
// (the viewer's every move) share it.
std::string asset_key(const SceneSpec& scene, const Contract& contract) {
  std::string key = scene.mesh.canonical() + '\n' + scene.mesh.obj.string() + '\n';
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

  set_activity("compiling the shaders of task '" + task.id + "' in " + display_path(dir));
  {
    Stopwatch watch(times_.validate);
    ValidationResult validation =
        validate_program(*vertex, *fragment, sheet_.interface, sheet_.validation);
    diagnostics.append(validation.diagnostics);
    if (!validation.ok()) return diagnostics;
  }

  auto b = backend();
  if (!b) return b.diagnostics();
  Stopwatch watch(times_.compile);
  auto program = (*b)->build_program(*vertex, *fragment, contract_bindings(sheet_.interface));
  diagnostics.append(program.diagnostics());
  return program;
}

const Grader::DerivedTextures& Grader::derived(const PreparedScene& scene,
                                               const TextureSettings& settings) {
  auto& slot = scene.derived[settings.canonical()];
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
    call.textures = texture_bindings(textures, made.textures);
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
    const bool cube = spec->target == "cube";
    for (int face = cube ? 0 : -1; face < (cube ? 6 : 0); ++face) {
      auto call = call_for(pass_scene(sheet_.contract, *spec, scene, face), spec->fullscreen);
      if (!call) return call.diagnostics();
      pass.calls.push_back(std::move(call.value()));
    }
    views[name] = pass_view(pass_scene(sheet_.contract, *spec, scene));
    drawn.push_back(name);
    passes.push_back(std::move(pass));
  }
  auto call = call_for(scene, task.fullscreen);
  if (!call) return call.diagnostics();
  auto image = passes.empty() ? (*b)->draw(program, *call)
                              : (*b)->draw_passes(passes, program, *call);
  // What an 8-bit display shows: the written PNGs then hold exactly what was
  // compared, so `shadergrade compare` on them reproduces the verdict.
  if (image) quantize_to_8bit(*image);
  return image;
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
  const bool memoize = solution.memoize && sheet_scene;
  if (memoize) {
    if (auto it = images_.find(solution.memo); it != images_.end()) return it->second;
  }
  auto remember = [&](ReferenceImage image) {
    if (memoize) images_[solution.memo] = image;
    return image;
  };

  std::error_code ec;
  const bool have_shaders = !solution.shader_dir.empty() &&
                            fs::is_regular_file(solution.shader_dir / task.vertex_file, ec) &&
                            fs::is_regular_file(solution.shader_dir / task.fragment_file, ec);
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

  fs::path cached;
  if (!options_.cache_dir.empty() && sheet_scene) {
    cached = options_.cache_dir /
             (render_key(task, scene, solution.shader_dir, solution.textures) + ".img");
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

Result<ReferenceImage> Grader::reference(const TaskSpec& task, const SceneSpec& scene) {
  Stopwatch watch(times_.reference);
  return solution_image(task, scene,
                        {"reference/" + task.id + "/" + scene.id, "the reference solution",
                         sheet_.reference_dir, baked_image_path(sheet_, task.id, scene.id),
                         task.id + "/" + scene.id, /*memoize=*/true, sheet_.textures});
}

const std::vector<MistakeSpec>& Grader::mistakes() {
  if (!mistakes_) {
    mistakes_.emplace();
    if (!sheet_.mistakes_file.empty()) {
      auto loaded = load_mistakes(sheet_.mistakes_file, sheet_.textures);
      if (loaded) {
        *mistakes_ = std::move(loaded.value());
      } else {
        mistakes_diagnostics_ = loaded.diagnostics();
      }
    }
  }
  return *mistakes_;
}

const Diagnostics& Grader::mistakes_diagnostics() {
  mistakes();
  return mistakes_diagnostics_;
}

Result<ReferenceImage> Grader::mistake_image(const TaskSpec& task, const MistakeSpec& mistake,
                                             const SceneSpec& scene) {
  const std::string entry = "mistakes/" + task.id + "/" + mistake.id + "/" + scene.id;
  return solution_image(task, scene,
                        {entry, "known mistake '" + mistake.id + "'", mistake.dir,
                         baked_mistake_path(sheet_, task.id, mistake.id, scene.id), entry,
                         /*memoize=*/false, mistake.textures.value_or(sheet_.textures)});
}

fs::path pair_shader_dir(const fs::path& cache_dir, const std::string& task_id,
                         const std::string& first, const std::string& second) {
  return cache_dir / "mistake-pairs" / task_id / (first + "+" + second);
}

// The text without its line comments (GLSL has no strings to hide a "//")
// and without the blanks that ended its lines.
std::string without_line_comments(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    if (const std::size_t comment = line.find("//"); comment != std::string::npos)
      line.resize(comment);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
      line.pop_back();
    out += line;
    if (end < text.size()) out += '\n';
    at = end + 1;
  }
  return out;
}

// The shader of a pair: the reference's file with both mistakes' edits.
// Comments do not draw; without them, two mistakes' notes on one line (or
// their headers) cannot conflict.
std::optional<std::string> merged_shader(const fs::path& reference, const fs::path& first,
                                         const fs::path& second) {
  auto base = read_file(reference), a = read_file(first), b = read_file(second);
  if (!base || !a || !b) return std::nullopt;
  return merge_edits(without_line_comments(*base), without_line_comments(*a),
                     without_line_comments(*b));
}

Result<ReferenceImage> Grader::mistake_pair_image(const TaskSpec& task, const MistakeSpec& first,
                                                  const MistakeSpec& second,
                                                  const SceneSpec& scene) {
  const std::string id = first.id + "+" + second.id;
  const std::string entry = "mistakes/" + task.id + "/" + id + "/" + scene.id;
  fs::path dir;
  // A mistake in the textures draws the reference's shaders; pairs are of
  // mistakes in the shaders, whose edits can be merged.
  if (!options_.cache_dir.empty() && !first.textures && !second.textures) {
    dir = pair_shader_dir(options_.cache_dir, task.id, first.id, second.id);
    std::error_code ec;
    if (!fs::is_regular_file(dir / task.fragment_file, ec)) {
      auto vertex = merged_shader(sheet_.reference_dir / task.vertex_file,
                                  first.dir / task.vertex_file, second.dir / task.vertex_file);
      auto fragment = merged_shader(sheet_.reference_dir / task.fragment_file,
                                    first.dir / task.fragment_file,
                                    second.dir / task.fragment_file);
      // The fragment shader last: its presence says the pair is complete,
      // also to another process grading beside this one.
      if (vertex && fragment) {
        if (write_file_atomically(dir / task.vertex_file, {*vertex}).has_errors() ||
            write_file_atomically(dir / task.fragment_file, {*fragment}).has_errors()) {
          dir.clear();
        }
      } else {
        dir.clear();  // the edits conflict, or a file is missing
      }
    }
  }
  return solution_image(task, scene,
                        {entry, "known mistakes '" + first.id + "' and '" + second.id + "'", dir,
                         baked_mistake_path(sheet_, task.id, id, scene.id), entry,
                         /*memoize=*/false, sheet_.textures});
}

namespace {

// The probes: the distance to the light, over 64 so that it stays within
// the [0, 1] a render keeps; blue marks the pixels the mesh covers. One
// measures it at each pixel, the other at the vertices and interpolates it,
// as lighting per vertex does. They are written in the sheet's own names,
// so they pass its validation; a contract without a position stream, the
// model, view and projection matrices or the light's position has none.
constexpr float kProbeDistanceScale = 64.0f;

struct ProbeSources {
  std::string vertex, fragment;
};

std::optional<ProbeSources> light_distance_probe(const SheetSpec& sheet, bool per_vertex) {
  const Contract& contract = sheet.contract;
  const ContractAttribute* position = nullptr;
  for (const auto& a : contract.attributes)
    if (a.semantic == "position" && a.type == "vec3") position = &a;
  const ContractUniform* model = contract.uniform_from("model");
  const ContractUniform* view = contract.uniform_from("view");
  const ContractUniform* projection = contract.uniform_from("projection");
  const ContractUniform* light = contract.uniform_from("light.position");
  if (!position || !model || !view || !projection || !light || light->type != "vec3" ||
      sheet.interface.outputs.size() != 1 || sheet.interface.outputs[0].type != "vec4") {
    return std::nullopt;
  }
  const std::string output = sheet.interface.outputs[0].name;
  ProbeSources probe;
  probe.vertex = "#version 330 core\n"
                 "layout(location = " + std::to_string(position->location) + ") in vec3 " +
                 position->name + ";\n"
                 "uniform mat4 " + model->name + ";\n"
                 "uniform mat4 " + view->name + ";\n"
                 "uniform mat4 " + projection->name + ";\n"
                 "uniform vec3 " + light->name + ";\n"
                 "out vec3 vWorld;\n"
                 "out float vDistance;\n"
                 "void main() {\n"
                 "    vec4 world = " + model->name + " * vec4(" + position->name + ", 1.0);\n"
                 "    vWorld = world.xyz;\n"
                 "    vDistance = length(" + light->name + " - world.xyz);\n"
                 "    gl_Position = " + projection->name + " * " + view->name + " * world;\n"
                 "}\n";
  const std::string distance =
      per_vertex ? std::string("vDistance") : "length(" + light->name + " - vWorld)";
  probe.fragment = "#version 330 core\n"
                   "in vec3 vWorld;\n"
                   "in float vDistance;\n" +
                   (per_vertex ? std::string() : "uniform vec3 " + light->name + ";\n") +
                   "layout(location = 0) out vec4 " + output + ";\n"
                   "void main() {\n"
                   "    " + output + " = vec4(" + distance + " / 64.0, 0.0, 1.0, 1.0);\n"
                   "}\n";
  return probe;
}

}  // namespace

Result<std::vector<float>> Grader::light_distance(const TaskSpec& task, const SceneSpec& scene,
                                                  bool per_vertex) {
  if (options_.cache_dir.empty()) {
    return single_error("", 0, "the light-distance probe needs a cache folder");
  }
  const auto sources = light_distance_probe(sheet_, per_vertex);
  if (!sources) return single_error("", 0, "the contract has no light position to probe");
  const std::string name = per_vertex ? "light-distance-per-vertex" : "light-distance";
  // Named by content: a sheet whose names change gets probes of its own.
  const fs::path dir = options_.cache_dir / "probes" / task.id /
                       (name + "-" + hex64(content_hash(sources->vertex + sources->fragment)));
  std::error_code ec;
  if (!fs::is_regular_file(dir / task.fragment_file, ec)) {
    Diagnostics written = write_file_atomically(dir / task.vertex_file, {sources->vertex});
    written.append(write_file_atomically(dir / task.fragment_file, {sources->fragment}));
    if (written.has_errors()) return written;
  }
  const std::string entry = "probes/" + task.id + "/" + name + "/" + scene.id;
  auto image = solution_image(task, scene,
                              {entry, "the light-distance probe", dir, fs::path(), entry,
                               /*memoize=*/true, sheet_.textures});
  if (!image) return image.diagnostics();
  const Image& probe = *image->image;
  std::vector<float> distance(static_cast<std::size_t>(probe.width) * probe.height, -1.0f);
  for (std::size_t i = 0; i < distance.size(); ++i) {
    const float* p = &probe.pixels[3 * i];
    if (p[2] > 0.99f && p[1] < 0.01f) distance[i] = p[0] * kProbeDistanceScale;
  }
  return distance;
}

namespace {

const char* const kCountWords[] = {"", "one", "two", "three"};
const char* const kCountWordsDe[] = {"", "einem", "zwei", "drei"};

// The match of one catalogued mistake, or of several at once (their ids
// joined by '+'), by the comparison of the student's render with theirs.
MistakeMatch combined_match(const std::vector<const MistakeSpec*>& parts, const Comparison& c) {
  MistakeMatch m;
  m.mean_error = c.stats.mean;
  m.differing_share = c.differing_share;
  for (const MistakeSpec* part : parts) {
    m.id.append(m.id.empty() ? "" : "+").append(part->id);
    m.parts.push_back(part->id);
  }
  if (parts.size() == 1) {
    m.title = parts[0]->title;
    m.hint = parts[0]->hint;
    m.hint_de = parts[0]->hint_de;
    return m;
  }
  const std::size_t n = parts.size();
  const std::string count = n < 4 ? kCountWords[n] : std::to_string(n);
  const std::string count_de = n < 4 ? kCountWordsDe[n] : std::to_string(n);
  std::string titles, hints, hints_de;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const MistakeSpec& part = *parts[i];
    std::string number = " (";
    number.append(std::to_string(i + 1)).append(") ");
    titles.append(i == 0 ? "" : "; and ").append(part.title);
    hints.append(number).append(part.hint);
    hints_de.append(number).append(part.hint_de.empty() ? part.hint : part.hint_de);
  }
  m.title = count + " known mistakes: " + titles;
  m.hint = "Your image matches a render with " + count + " known mistakes at once: " + titles +
           "." + hints;
  std::string titles_de;
  for (std::size_t i = 0; i < parts.size(); ++i)
    titles_de.append(i == 0 ? "" : "; und ").append(parts[i]->title);
  m.hint_de = "Ihr Bild entspricht einem Rendering mit " + count_de +
              " bekannten Fehlern zugleich: " + titles_de + "." + hints_de;
  return m;
}

// Two matches whose renders the student's is equally near: on this scene
// their mistakes draw the same, and only the other scenes can tell them
// apart (settle_equal_matches).
bool equally_near(const MistakeMatch& a, const MistakeMatch& b) {
  return std::abs(a.mean_error - b.mean_error) <= 1e-4 + 0.05 * std::max(a.mean_error, b.mean_error);
}

}  // namespace

std::optional<MistakeMatch> Grader::diagnose(const TaskSpec& task, const SceneSpec& scene,
                                             const Image& student,
                                             const Comparison& against_reference) {
  Stopwatch watch(times_.diagnose);
  set_activity("matching scene '" + scene.id + "' of task '" + task.id +
               "' against the known mistakes");
  auto reference_image = reference(task, scene);
  if (!reference_image) return std::nullopt;
  const double to_reference = mean_absolute_difference(student, *reference_image->image);

  // Rank by the cheap distance; only the nearest few are worth a FLIP.
  struct Candidate {
    std::vector<const MistakeSpec*> parts;
    std::shared_ptr<const Image> image;
    double distance;
  };
  auto nearest_first = [](std::vector<Candidate>& candidates) {
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  };
  FlipOptions flip;
  flip.pixels_per_degree = sheet_.pixels_per_degree;
  flip.threads = options_.flip_threads;
  // The nearest two get a FLIP, and any about as near as the nearest (two
  // mistakes that draw the same here), so that a tie is seen as one.
  auto confirm = [&](std::vector<Candidate> candidates) -> std::optional<MistakeMatch> {
    nearest_first(candidates);
    constexpr std::size_t kConfirmed = 2, kMostConfirmed = 6;
    std::vector<MistakeMatch> matches;
    for (std::size_t i = 0; i < candidates.size() && i < kMostConfirmed; ++i) {
      const Candidate& c = candidates[i];
      if (i >= kConfirmed && c.distance > 1.02 * candidates[0].distance + 1e-6) break;
      const Comparison to_mistake = compare_images(*c.image, student, task.tolerance, flip);
      if (!to_mistake.passed() || to_mistake.stats.mean >= against_reference.stats.mean) continue;
      matches.push_back(combined_match(c.parts, to_mistake));
    }
    if (matches.empty()) return std::nullopt;
    std::stable_sort(matches.begin(), matches.end(), [](const MistakeMatch& a, const MistakeMatch& b) {
      return a.mean_error < b.mean_error;
    });
    MistakeMatch best = matches.front();
    for (std::size_t i = 1; i < matches.size(); ++i)
      if (equally_near(best, matches[i])) best.drawn_the_same.push_back(matches[i]);
    return best;
  };
  // A render that matches a mistake is much nearer to it than to the
  // reference; one about as far from both (a flat-colour template) is not
  // worth a FLIP.
  auto near_enough = [&](double distance) { return distance < 0.5 * to_reference; };
  auto near_ones = [&](const std::vector<Candidate>& all) {
    std::vector<Candidate> out;
    for (const Candidate& c : all)
      if (near_enough(c.distance)) out.push_back(c);
    return out;
  };

  std::vector<const MistakeSpec*> of_task, signed_mistakes;
  std::vector<Candidate> singles;
  for (const MistakeSpec& mistake : mistakes()) {
    if (mistake.task != task.id) continue;
    of_task.push_back(&mistake);
    if (!mistake.signature.empty()) signed_mistakes.push_back(&mistake);
    // A mistake without an image here (no shaders, not baked) cannot be
    // matched; that is the sheet's gap, not the student's problem.
    auto image = mistake_image(task, mistake, scene);
    if (!image) continue;
    singles.push_back({{&mistake}, image->image, mean_absolute_difference(student, *image->image)});
  }
  std::stable_partition(signed_mistakes.begin(), signed_mistakes.end(),
                        [](const MistakeSpec* m) { return m->signature == kLightDistanceFalloff; });
  nearest_first(singles);
  if (auto single = confirm(near_ones(singles))) return single;
  // A combination is named in the catalogue's order, whichever way it was
  // found, so that one set of mistakes has one id.
  auto in_catalogue_order = [&](std::vector<const MistakeSpec*> parts) {
    auto position = [&](const MistakeSpec* m) {
      for (std::size_t i = 0; i < of_task.size(); ++i)
        if (of_task[i]->id == m->id) return i;
      return of_task.size();
    };
    std::stable_sort(parts.begin(), parts.end(), [&](const MistakeSpec* a, const MistakeSpec* b) {
      return position(a) < position(b);
    });
    return parts;
  };

  // Mistakes whose constants vary from one shader to the next are
  // recognised by their effect: the student's render is the reference, or
  // a known mistake's render, darkened by some falloff 1 / (a + b d + c d^2)
  // with the distance to the light (attenuation), or with the light's part
  // scaled by one factor (a light power). A falloff is tried first: over a
  // scene's distances a falloff can look like a gain, not the reverse; a
  // gain only after the pairs, whose renders match more closely than a fit.

  // The distance at the pixel, then the one interpolated from the vertices
  // (attenuation computed per vertex); empty where no probe could draw it
  // (no cache, or a contract without the light).
  std::optional<std::vector<float>> distance_maps[2];
  auto distance_map = [&](int per_vertex) -> const std::vector<float>& {
    if (!distance_maps[per_vertex]) {
      auto distance = light_distance(task, scene, per_vertex == 1);
      distance_maps[per_vertex] = distance ? std::move(distance.value()) : std::vector<float>();
    }
    return *distance_maps[per_vertex];
  };
  auto signature_over = [&](const std::vector<Candidate>& bases,
                            const char* signature) -> std::optional<MistakeMatch> {
    for (const MistakeSpec* signed_mistake : signed_mistakes) {
      if (signature != nullptr && signed_mistake->signature != signature) continue;
      const bool falloff = signed_mistake->signature == kLightDistanceFalloff;
      if (falloff && distance_map(0).empty()) continue;
      const Candidate* best = nullptr;
      double best_rms = 0, gain = 1;
      for (const Candidate& base : bases) {
        // Not on top of a render of a mistake known by a signature (its own
        // included): a gain on a falloff is just another falloff.
        if (std::any_of(base.parts.begin(), base.parts.end(),
                        [](const MistakeSpec* part) { return !part->signature.empty(); }))
          continue;
        double rms = 0, fitted_gain = 1;
        bool explains = false;
        if (falloff) {
          for (int per_vertex = 0; per_vertex < 2 && !explains; ++per_vertex) {
            if (distance_map(per_vertex).empty()) continue;
            const FalloffFit fit = fit_falloff(*base.image, student, distance_map(per_vertex));
            explains = fit.explains, rms = fit.relative_rms;
          }
        } else {
          const GainFit fit = fit_light_gain(*base.image, student);
          explains = fit.explains, rms = fit.rms, fitted_gain = fit.gain;
        }
        // The fewest other mistakes that let it explain the render, then the
        // closest fit: a gain on the reference is not a gain on "ambient
        // missing" that fits a little better.
        const bool better = !best || base.parts.size() < best->parts.size() ||
                            (base.parts.size() == best->parts.size() && rms < best_rms);
        if (explains && better) best = &base, best_rms = rms, gain = fitted_gain;
      }
      if (!best) continue;
      // Its title says what was seen, beside the other parts'.
      MistakeSpec seen = *signed_mistake;
      if (falloff) {
        seen.title += " (recognised by how it dims the light with distance)";
      } else {
        std::ostringstream factor;
        factor.precision(2);
        factor << gain;
        seen.title += " (about ×" + factor.str() + ")";
        std::string german = factor.str();
        std::replace(german.begin(), german.end(), '.', ',');
        seen.hint += " Here the light is about ×" + factor.str() + " of the sheet's.";
        seen.hint_de += " Hier ist das Licht etwa ×" + german + " des Lichts des Blatts.";
      }
      std::vector<const MistakeSpec*> parts = best->parts;
      parts.push_back(&seen);
      return combined_match(in_catalogue_order(parts), against_reference);
    }
    return std::nullopt;
  };
  std::vector<Candidate> reference_and_singles{{{}, reference_image->image, to_reference}};
  reference_and_singles.insert(reference_and_singles.end(), singles.begin(), singles.end());
  if (auto attenuated = signature_over(reference_and_singles, kLightDistanceFalloff))
    return attenuated;

  // Pairs of the mistakes nearest to the student's render: a render with
  // two mistakes lies nearer to each of them than to the others, so the
  // nearest few hold both (and 15 renders of a pair per scene are cheap
  // beside all pairs of a catalogue).
  constexpr std::size_t kPairedSingles = 6;
  std::vector<Candidate> pairs;
  for (std::size_t i = 0; i < singles.size() && i < kPairedSingles; ++i) {
    for (std::size_t j = i + 1; j < singles.size() && j < kPairedSingles; ++j) {
      const MistakeSpec& a = *singles[i].parts[0];
      const MistakeSpec& b = *singles[j].parts[0];
      // Two mistakes known by a signature stand for any constants: their
      // renders together are one arbitrary choice of two.
      if (!a.signature.empty() && !b.signature.empty()) continue;
      // The catalogue's order names a pair, so that its render is cached once.
      const bool in_order = std::find(of_task.begin(), of_task.end(), &a) <
                            std::find(of_task.begin(), of_task.end(), &b);
      const MistakeSpec& first = in_order ? a : b;
      const MistakeSpec& second = in_order ? b : a;
      auto image = mistake_pair_image(task, first, second, scene);
      if (!image) continue;
      pairs.push_back({{&first, &second}, image->image,
                       mean_absolute_difference(student, *image->image)});
    }
  }
  if (auto pair = confirm(near_ones(pairs))) return pair;
  if (auto scaled = signature_over(reference_and_singles, kLightGain)) return scaled;
  nearest_first(pairs);
  if (pairs.size() > kPairedSingles) pairs.resize(kPairedSingles);
  return signature_over(pairs, nullptr);
}

// Where a scene's match has others that draw the same there, the one the
// task's other scenes also show is meant: a highlight that is missing
// because the specular term is and one missing because the view vector
// points away look alike on one scene, not on all.
void settle_equal_matches(std::vector<SceneResult>& scenes) {
  // How often the match's mistakes appear in the other scenes' matches (or
  // in what draws the same there): each part once per scene.
  auto shown_elsewhere = [&](const MistakeMatch& m, const SceneResult& here) {
    int count = 0;
    for (const SceneResult& other : scenes) {
      if (&other == &here || !other.mistake) continue;
      for (const std::string& id : m.parts) {
        auto holds = [&](const MistakeMatch& o) {
          return std::count(o.parts.begin(), o.parts.end(), id) > 0;
        };
        const MistakeMatch& o = *other.mistake;
        if (holds(o) || std::any_of(o.drawn_the_same.begin(), o.drawn_the_same.end(), holds))
          ++count;
      }
    }
    return count;
  };
  for (SceneResult& scene : scenes) {
    if (!scene.mistake || scene.mistake->drawn_the_same.empty()) continue;
    std::vector<MistakeMatch> all{*scene.mistake};
    all.front().drawn_the_same.clear();
    all.insert(all.end(), scene.mistake->drawn_the_same.begin(),
               scene.mistake->drawn_the_same.end());
    std::size_t best = 0;
    int best_count = shown_elsewhere(all[0], scene);
    for (std::size_t i = 1; i < all.size(); ++i) {
      const int count = shown_elsewhere(all[i], scene);
      if (count > best_count) best = i, best_count = count;
    }
    MistakeMatch chosen = all[best];
    std::string others;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (i == best) continue;
      chosen.drawn_the_same.push_back(all[i]);
      others.append(others.empty() ? "" : "; or ").append(all[i].title);
    }
    // The student is told that the image alone cannot decide here.
    chosen.hint.append(" On this scene a render with another mistake looks the same: ")
        .append(others)
        .append(".");
    chosen.hint_de.append(" In dieser Szene sieht ein Rendering mit einem anderen Fehler gleich aus: ")
        .append(others)
        .append(".");
    scene.mistake = std::move(chosen);
  }
}

namespace {

// The backend's warnings about a render that worked (NaN or infinite
// colours), addressed to the student's shader with the usual causes.
void tell_render_warnings(const Diagnostics& warnings, const SceneSpec& scene, const TaskSpec& task,
                          const fs::path& student_dir, Diagnostics& out) {
  for (const Diagnostic& d : warnings) {
    out.warning(display_path(student_dir / task.fragment_file), 0,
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
  auto program = build(task, student_dir, result.diagnostics);
  if (!program) {
    result.verdict = Verdict::error;
    for (const SceneSpec* scene : scenes) result.scenes.push_back(unrendered(*scene));
    return result;
  }

  FlipOptions flip;
  flip.pixels_per_degree = sheet_.pixels_per_degree;
  flip.threads = options_.flip_threads;
  bool told_render_warnings = false;  // once per task: every scene would say the same
  bool any_error = false;
  for (const SceneSpec* scene : scenes) {
    SceneResult s = unrendered(*scene);
    set_activity("rendering scene '" + scene->id + "' of task '" + task.id + "'");
    Result<Image> image = [&] {
      Stopwatch watch(times_.render);
      return draw(task, *program, *scene, sheet_.textures);
    }();
    auto reference_image = reference(task, *scene);
    set_activity("comparing scene '" + scene->id + "' of task '" + task.id + "'");
    if (!image) {
      result.diagnostics.append(image.diagnostics());
      any_error = true;
    } else if (!reference_image) {
      result.diagnostics.append(reference_image.diagnostics());
      result.reference_missing = true;
      any_error = true;
    } else {
      result.diagnostics.append(reference_image->warnings);
      s.rendered = true;
      s.student = std::move(image.value());
      if (!told_render_warnings && !image.diagnostics().empty()) {
        tell_render_warnings(image.diagnostics(), *scene, task, student_dir, result.diagnostics);
        told_render_warnings = true;
      }
      s.reference = reference_image->image;
      s.reference_origin = reference_image->origin;
      {
        Stopwatch watch(times_.compare);
        s.comparison = compare_images(*s.reference, s.student, task.tolerance, flip);
      }
      s.passed = s.comparison.passed();
      if (!s.passed && options_.diagnose)
        s.mistake = diagnose(task, *scene, s.student, s.comparison);
      if (s.passed && !options_.keep_passing_images) {
        s.student = Image();
        s.reference.reset();
        s.comparison.flip = FloatMap();
        s.comparison.excused = {};
      }
    }
    result.scenes.push_back(std::move(s));
  }
  (*backend())->release_program(*program);
  settle_equal_matches(result.scenes);

  const int total = static_cast<int>(result.scenes.size());
  const int passed = result.scenes_passed();
  result.points = task_points(task.points, passed, total);
  result.verdict = task_verdict(passed, total, any_error);
  return result;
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

  if (auto info = backend_info(); info) {
    result.backend = *info;
    result.renderer = info->description();
  } else {
    result.diagnostics.append(info.diagnostics());
    return result;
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
  // A broken catalogue costs the diagnosis, not the grade: say so as a warning.
  if (options_.diagnose && !result.all_passed()) {
    for (const Diagnostic& d : mistakes_diagnostics()) {
      result.diagnostics.warning(d.file, d.line,
                                 "known-mistakes catalogue: " + d.message +
                                     " (failing scenes are not matched against known mistakes)",
                                 d.column);
    }
  }
  return result;
}

}  // namespace sg
