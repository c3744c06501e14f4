// The OpenGL backend: scenes drawn into an RGBA32F framebuffer object of a
// headless core-profile context and read back as floats. The context comes
// from OSMesa or EGL (gl_context.hpp); everything else is the same GL.
//
// One context per backend, made current on every call (another backend in the
// process may have taken over). What is uploaded is cached by content (XXH64
// of the bytes plus the sizes), never by address, so a freed Mesh or Image
// whose address is reused cannot be mistaken for a new one; hashing costs
// microseconds per draw. Everything a draw sets that could outlive it
// (uniform values, bound textures) is reset, so that an image never depends
// on which scenes were drawn before it.
//
// Environment knobs Mesa reads (the harness sets only the first two):
//   GALLIUM_DRIVER          "llvmpipe" (default) or "softpipe". Read once, when
//                           the first context of the process creates Mesa's
//                           screen (once for OSMesa, once for EGL);
//                           BackendOptions::gallium_driver sets it just
//                           before that, and a later backend asking for another
//                           driver fails rather than silently using the first.
//   LIBGL_ALWAYS_SOFTWARE   set with a Gallium driver for EGL, which would use
//                           a GPU's driver otherwise.
//   LP_NATIVE_VECTOR_WIDTH  llvmpipe's SIMD width in bits (128 or 256); it shows
//                           in renderer() ("256 bits"), which is recorded with
//                           baked images. Users may set it to match a machine.
//   LP_NUM_THREADS          llvmpipe's rasteriser threads (default: one per core).
//   MESA_SHADER_CACHE_DIR / MESA_SHADER_CACHE_DISABLE
//                           Mesa's on-disk cache, which also keeps llvmpipe's
//                           JIT code: the first draw with a program costs about
//                           100 ms of CPU less when the cache is warm.
// No GL call is made here that could wait on anything but the driver; a shader
// that loops forever hangs glFinish, and process isolation above this layer
// deals with that.

#include "render/gl_backend.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <variant>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "render/gl_context.hpp"
#include "render/info_log.hpp"
#include "render/mipmaps.hpp"
#include "shadergrade/text.hpp"

namespace sg {

std::uint64_t texel_hash(const Image& image, const std::vector<Image>* levels) {
  std::uint64_t hash = content_hash(image.pixels.data(), image.pixels.size() * sizeof(float));
  if (levels == nullptr) return hash;
  for (const Image& level : *levels) {
    const int size[2] = {level.width, level.height};
    hash = content_hash(size, sizeof size, hash);
    hash = content_hash(level.pixels.data(), level.pixels.size() * sizeof(float), hash);
  }
  return hash;
}

namespace render {

namespace {

// Caches are small: a grading run uses a handful of meshes and textures. The
// bound only matters for a long-lived process that sees many.
constexpr std::size_t kMaxCachedMeshes = 64;
constexpr std::size_t kMaxCachedTextures = 64;
constexpr std::size_t kMaxIdlePrograms = 16;  // released, kept for a rebuild

static_assert(sizeof(Vertex) == 8 * sizeof(float), "Vertex is uploaded as 8 packed floats");

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

const char* value_type_name(std::size_t kind) {
  switch (kind) {
    case 0:
      return "float";
    case 1:
      return "int";
    case 2:
      return "vec3";
    case 3:
      return "mat3";
    case 4:
      return "mat4";
    case 5:
      return "vec2";
    case 6:
      return "vec4";
    default:
      return "?";
  }
}

// GLSL names of the types glGetActiveUniform reports, for messages. Returns
// nullptr for the opaque types (samplers, images), which take an int.
const char* numeric_type_name(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return "float";
    case GL_FLOAT_VEC2:
      return "vec2";
    case GL_FLOAT_VEC3:
      return "vec3";
    case GL_FLOAT_VEC4:
      return "vec4";
    case GL_INT:
      return "int";
    case GL_INT_VEC2:
      return "ivec2";
    case GL_INT_VEC3:
      return "ivec3";
    case GL_INT_VEC4:
      return "ivec4";
    case GL_UNSIGNED_INT:
      return "uint";
    case GL_UNSIGNED_INT_VEC2:
      return "uvec2";
    case GL_UNSIGNED_INT_VEC3:
      return "uvec3";
    case GL_UNSIGNED_INT_VEC4:
      return "uvec4";
    case GL_BOOL:
      return "bool";
    case GL_BOOL_VEC2:
      return "bvec2";
    case GL_BOOL_VEC3:
      return "bvec3";
    case GL_BOOL_VEC4:
      return "bvec4";
    case GL_FLOAT_MAT2:
      return "mat2";
    case GL_FLOAT_MAT3:
      return "mat3";
    case GL_FLOAT_MAT4:
      return "mat4";
    case GL_FLOAT_MAT2x3:
      return "mat2x3";
    case GL_FLOAT_MAT2x4:
      return "mat2x4";
    case GL_FLOAT_MAT3x2:
      return "mat3x2";
    case GL_FLOAT_MAT3x4:
      return "mat3x4";
    case GL_FLOAT_MAT4x2:
      return "mat4x2";
    case GL_FLOAT_MAT4x3:
      return "mat4x3";
    case GL_DOUBLE:
      return "double";
    default:
      return nullptr;
  }
}

// Whether glUniform* for a value of this alternative may set a uniform of
// this type (GL rejects the rest with GL_INVALID_OPERATION; checking first
// gives a message that names the uniform).
bool accepts(GLenum type, std::size_t kind) {
  const bool opaque = numeric_type_name(type) == nullptr;
  switch (kind) {
    case 0:
      return type == GL_FLOAT || type == GL_BOOL;
    case 1:
      return type == GL_INT || type == GL_BOOL || opaque;
    case 2:
      return type == GL_FLOAT_VEC3 || type == GL_BOOL_VEC3;
    case 3:
      return type == GL_FLOAT_MAT3;
    case 4:
      return type == GL_FLOAT_MAT4;
    case 5:
      return type == GL_FLOAT_VEC2 || type == GL_BOOL_VEC2;
    case 6:
      return type == GL_FLOAT_VEC4 || type == GL_BOOL_VEC4;
    default:
      return false;
  }
}

// One channel of a float image to 8 bits, rounded to nearest, done here
// rather than by the driver so that every machine gets the same texels.
unsigned char to_unorm8(float value) {
  if (!(value > 0.0f)) return 0;  // also NaN
  if (value >= 1.0f) return 255;
  return static_cast<unsigned char>(value * 255.0f + 0.5f);
}

unsigned short to_unorm16(float value) {
  if (!(value > 0.0f)) return 0;
  if (value >= 1.0f) return 65535;
  return static_cast<unsigned short>(value * 65535.0f + 0.5f);
}

// The cache key of a texture: its texels and everything else that changes
// what the GL texture holds (format, supplied levels). A hash the caller
// took covers all levels, used or not: at worst a texture is uploaded twice.
std::uint64_t texture_hash(const TextureBinding& binding) {
  const bool supplied = binding.mipmaps && binding.levels != nullptr;
  const int format[3] = {binding.bits, binding.srgb ? 1 : 0, supplied ? 1 : 0};
  const std::uint64_t texels =
      binding.texel_hash != 0 ? binding.texel_hash
                              : texel_hash(*binding.image, supplied ? binding.levels : nullptr);
  return content_hash(format, sizeof format, texels);
}

// What is wrong with a binding's format or supplied levels, empty when
// nothing is.
std::string texture_format_problem(const TextureBinding& binding) {
  const std::string unit = "the texture on unit " + std::to_string(binding.unit);
  if (binding.bits != 8 && binding.bits != 16) {
    return unit + " has " + std::to_string(binding.bits) + " bits per channel; 8 or 16 are offered";
  }
  if (binding.srgb && binding.bits != 8) {
    return unit + " is sRGB with " + std::to_string(binding.bits) +
           " bits per channel; sRGB textures have 8";
  }
  if (!binding.mipmaps || binding.levels == nullptr) return {};
  int width = binding.image->width, height = binding.image->height;
  int number = 1;
  for (const Image& level : *binding.levels) {
    if (width == 1 && height == 1) {
      return unit + " has " + std::to_string(binding.levels->size()) +
             " mip levels below level 0, more than its " + std::to_string(number - 1) +
             " down to 1x1";
    }
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    if (level.width != width || level.height != height ||
        level.pixels.size() != static_cast<std::size_t>(width) * height * 3) {
      return unit + "'s mip level " + std::to_string(number) + " is " +
             std::to_string(level.width) + "x" + std::to_string(level.height) + "; it must be " +
             std::to_string(width) + "x" + std::to_string(height) + ", half of level " +
             std::to_string(number - 1) + " rounded down";
    }
    ++number;
  }
  return {};
}

// Mesa's shader cache answers a build it has seen before without running the
// compiler or linker, so their warnings come only with a cold cache. A report
// must not depend on that: only errors (never cached) are passed on; the
// glslang validation before the build gives warnings that do not vary.
Diagnostics errors_only(const Diagnostics& all) {
  Diagnostics errors;
  for (const Diagnostic& d : all)
    if (d.severity == Severity::error) errors.add(d);
  return errors;
}

template <class Entry>
void evict_least_recent(std::vector<Entry>& entries, std::size_t max_entries,
                        void (*release)(const gl::Functions&, Entry&), const gl::Functions& gl) {
  while (entries.size() >= max_entries) {
    auto oldest =
        std::min_element(entries.begin(), entries.end(),
                         [](const Entry& a, const Entry& b) { return a.last_used < b.last_used; });
    release(gl, *oldest);
    entries.erase(oldest);
  }
}

}  // namespace

Result<std::unique_ptr<GlBackend>> GlBackend::create(const BackendOptions& options,
                                                     ContextFactory create_context) {
  Diagnostics notes;
  ContextRequest request;
  request.gl_major = options.gl_major;
  request.gl_minor = options.gl_minor;
  request.gallium_driver = options.gallium_driver;
  if (request.gl_major < 3 || (request.gl_major == 3 && request.gl_minor < 3)) {
    // Core profiles start at 3.2 and the sheets are written for 3.3.
    notes.note({}, 0,
               "OpenGL " + std::to_string(request.gl_major) + "." +
                   std::to_string(request.gl_minor) +
                   " requested; using 3.3, the lowest version the harness supports");
    request.gl_major = 3;
    request.gl_minor = 3;
  }
  auto context = create_context(request);
  if (!context.ok()) return std::move(context.diagnostics());

  std::unique_ptr<GlBackend> backend(new GlBackend());
  backend->context_ = std::move(context.value());
  const std::string wanted = "OpenGL " + std::to_string(request.gl_major) + "." +
                             std::to_string(request.gl_minor) + " core profile context";
  const std::string missing = backend->gl_.load(
      [](const char* name, void* user) {
        return static_cast<GlContext*>(user)->get_proc_address(name);
      },
      backend->context_.get());
  if (!missing.empty()) {
    return single_error(
        {}, 0, "the OpenGL driver does not provide " + missing + "; an " + wanted + " needs them");
  }

  const gl::Functions& gl = backend->gl_;
  auto text = [&gl](GLenum name, const char* otherwise) {
    const auto* value = reinterpret_cast<const char*>(gl.GetString(name));
    return std::string(value ? value : otherwise);
  };
  BackendInfo& info = backend->info_;
  info.name = backend->context_->api();
  info.context = backend->context_->description();
  info.renderer = text(GL_RENDERER, "unknown renderer");
  info.gl_version = text(GL_VERSION, "unknown version");
  info.vendor = text(GL_VENDOR, "unknown vendor");
  // "4.5 (Core Profile) Mesa 22.3.6": the driver's own version follows the
  // GL version and its profile.
  const std::size_t mesa = info.gl_version.find("Mesa ");
  info.driver_version = mesa != std::string::npos ? info.gl_version.substr(mesa) : info.gl_version;
  if (!options.gallium_driver.empty() &&
      info.renderer.find(options.gallium_driver) == std::string::npos) {
    return single_error({}, 0,
                        "GALLIUM_DRIVER=" + options.gallium_driver + " was requested but the " +
                            info.name + " context uses '" + info.description() +
                            "': Mesa reads GALLIUM_DRIVER only once per process, before its " +
                            "first context, so use one driver per process");
  }

  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &backend->max_renderbuffer_size_);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, backend->max_viewport_);
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &backend->max_texture_size_);
  gl.GetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &backend->max_texture_units_);
  gl.GetIntegerv(GL_MAX_VERTEX_ATTRIBS, &backend->max_vertex_attribs_);

  gl.GenFramebuffers(1, &backend->framebuffer_);
  gl.GenRenderbuffers(1, &backend->color_buffer_);
  gl.GenRenderbuffers(1, &backend->depth_buffer_);
  gl.GenSamplers(4, backend->samplers_);
  for (int mipmaps = 0; mipmaps < 2; ++mipmaps) {
    for (int repeat = 0; repeat < 2; ++repeat) {
      const GLuint sampler = backend->samplers_[mipmaps * 2 + repeat];
      gl.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER,
                           mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
      gl.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      const GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
      gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_S, wrap);
      gl.SamplerParameteri(sampler, GL_TEXTURE_WRAP_T, wrap);
    }
  }
  // Fixed state, set once: no draw changes it.
  gl.Disable(GL_DITHER);
  gl.DepthFunc(GL_LESS);
  gl.FrontFace(GL_CCW);
  gl.CullFace(GL_BACK);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // RGB8 rows are not 4-byte multiples
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  // A cube map pass's faces filtered across their edges, as GPUs do today.
  gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

  Diagnostics errors = backend->drain_errors("setting up the context");
  if (errors.has_errors()) return errors;
  return Result<std::unique_ptr<GlBackend>>(std::move(backend), std::move(notes));
}

GlBackend::~GlBackend() {
  if (context_ == nullptr) return;
  if (make_current() && gl_.DeleteProgram != nullptr) {
    for (const auto& program : programs_) gl_.DeleteProgram(program->id);
    for (MeshEntry& entry : meshes_) {
      gl_.DeleteVertexArrays(1, &entry.vao);
      gl_.DeleteBuffers(1, &entry.vertex_buffer);
      gl_.DeleteBuffers(1, &entry.index_buffer);
    }
    for (TextureEntry& entry : textures_) gl_.DeleteTextures(1, &entry.texture);
    gl_.DeleteSamplers(4, samplers_);
    gl_.DeleteFramebuffers(1, &framebuffer_);
    gl_.DeleteRenderbuffers(1, &color_buffer_);
    gl_.DeleteRenderbuffers(1, &depth_buffer_);
  }
  // context_ is destroyed after this, as the last member.
}

bool GlBackend::make_current() { return context_->make_current(); }

Diagnostics GlBackend::drain_errors(const std::string& what) {
  Diagnostics diagnostics;
  // GL keeps one flag per error kind: a few calls empty the queue.
  for (int i = 0; i < 8; ++i) {
    const GLenum error = gl_.GetError();
    if (error == GL_NO_ERROR) break;
    diagnostics.error({}, 0, "OpenGL reported " + gl::error_name(error) + " while " + what);
  }
  return diagnostics;
}

Result<ProgramId> GlBackend::build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                           const ProgramBindings& bindings) {
  if (!make_current())
    return single_error({}, 0, "making the " + info_.name + " context current failed");
  drain_errors("an earlier call");  // already reported there

  std::string key;
  for (const ShaderSource* source : {&vertex, &fragment}) {
    key += source->path;
    key += '\0';
    key += source->text;
    key += '\0';
  }
  for (const auto& [name, location] : bindings.attributes) {
    key += name + '=' + std::to_string(location) + '\0';
  }
  for (const auto& [name, location] : bindings.fragment_outputs) {
    key += "out " + name + '=' + std::to_string(location) + '\0';
  }
  const std::uint64_t key_hash = content_hash(key.data(), key.size());
  for (const auto& cached : programs_) {
    if (cached->key_hash == key_hash && cached->key == key) {
      ++cached->handles;
      ++stats_.program_reuses;
      const ProgramId handle = next_program_++;
      handles_.emplace(handle, cached.get());
      return handle;
    }
  }

  Diagnostics diagnostics;
  auto compile = [&](const ShaderSource& source, GLenum stage) -> GLuint {
    const GLuint shader = gl_.CreateShader(stage);
    const GLchar* text = source.text.c_str();
    const auto length = static_cast<GLint>(source.text.size());
    gl_.ShaderSource(shader, 1, &text, &length);
    gl_.CompileShader(shader);
    GLint status = GL_FALSE, log_length = 0;
    gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &status);
    gl_.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
    std::string log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
    gl_.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    diagnostics.append(errors_only(parse_compile_log(log, source, status != GL_TRUE)));
    if (status != GL_TRUE) {
      gl_.DeleteShader(shader);
      return 0;
    }
    return shader;
  };
  // Both stages are compiled even when the first fails: a student sees every
  // error at once.
  const GLuint vs = compile(vertex, GL_VERTEX_SHADER);
  const GLuint fs = compile(fragment, GL_FRAGMENT_SHADER);
  if (vs == 0 || fs == 0) {
    if (vs != 0) gl_.DeleteShader(vs);
    if (fs != 0) gl_.DeleteShader(fs);
    return diagnostics;
  }

  const GLuint id = gl_.CreateProgram();
  gl_.AttachShader(id, vs);
  gl_.AttachShader(id, fs);
  // Explicit layout(location) in the source wins over these, as GL specifies.
  for (const auto& [name, location] : bindings.attributes) {
    gl_.BindAttribLocation(id, static_cast<GLuint>(location), name.c_str());
  }
  for (const auto& [name, location] : bindings.fragment_outputs) {
    gl_.BindFragDataLocation(id, static_cast<GLuint>(location), name.c_str());
  }
  gl_.LinkProgram(id);
  gl_.DetachShader(id, vs);
  gl_.DetachShader(id, fs);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);

  GLint status = GL_FALSE, log_length = 0;
  gl_.GetProgramiv(id, GL_LINK_STATUS, &status);
  gl_.GetProgramiv(id, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
  gl_.GetProgramInfoLog(id, static_cast<GLsizei>(log.size()), nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  diagnostics.append(errors_only(parse_link_log(log, vertex, fragment, status != GL_TRUE)));
  Diagnostics errors = drain_errors("building the program");
  diagnostics.append(errors);
  if (status != GL_TRUE || diagnostics.has_errors()) {
    gl_.DeleteProgram(id);
    return diagnostics;
  }

  ++stats_.program_links;
  auto owned = std::make_unique<Program>();
  Program& program = *owned;
  program.id = id;
  program.key = std::move(key);
  program.key_hash = key_hash;
  program.handles = 1;
  GLint count = 0, max_length = 0;
  gl_.GetProgramiv(id, GL_ACTIVE_UNIFORMS, &count);
  gl_.GetProgramiv(id, GL_ACTIVE_UNIFORM_MAX_LENGTH, &max_length);
  std::vector<GLchar> name(static_cast<std::size_t>(std::max(max_length, 1)) + 1);
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    UniformInfo info;
    gl_.GetActiveUniform(id, static_cast<GLuint>(i), static_cast<GLsizei>(name.size()), &length,
                         &info.size, &info.type, name.data());
    std::string full(name.data(), static_cast<std::size_t>(length));
    program.active[full] = info;
    // An array is listed as "a[0]" and may be set by "a" as well.
    if (full.size() > 3 && full.ends_with("[0]"))
      program.active[full.substr(0, full.size() - 3)] = info;
  }

  // Idle programs beyond a few are deleted, the longest idle first.
  std::size_t idle = 0;
  for (const auto& p : programs_) idle += p->handles == 0 ? 1 : 0;
  while (idle >= kMaxIdlePrograms) {
    auto oldest = programs_.end();
    for (auto it = programs_.begin(); it != programs_.end(); ++it) {
      if ((*it)->handles == 0 &&
          (oldest == programs_.end() || (*it)->idle_since < (*oldest)->idle_since))
        oldest = it;
    }
    gl_.DeleteProgram((*oldest)->id);
    programs_.erase(oldest);
    --idle;
  }
  const ProgramId handle = next_program_++;
  handles_.emplace(handle, owned.get());
  programs_.push_back(std::move(owned));
  return handle;
}

// The program stays linked while idle: building the same sources again (the
// pipeline builds a task's program per run) then costs nothing.
void GlBackend::release_program(ProgramId program) {
  auto it = handles_.find(program);
  if (it == handles_.end()) return;
  Program* released = it->second;
  handles_.erase(it);
  if (--released->handles == 0) released->idle_since = ++tick_;
}

Diagnostics GlBackend::ensure_target(int width, int height) {
  Diagnostics diagnostics;
  if (width == target_width_ && height == target_height_) return diagnostics;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, color_buffer_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);
  if (stats_.target_allocations == 0) {
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                color_buffer_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                depth_buffer_);
  }
  ++stats_.target_allocations;
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  diagnostics.append(drain_errors("allocating a " + std::to_string(width) + "x" +
                                  std::to_string(height) + " RGBA32F target"));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", status);
    diagnostics.error(
        {}, 0,
        "the RGBA32F + DEPTH24 framebuffer is incomplete (status " + std::string(text) + ")");
  }
  if (diagnostics.has_errors()) {
    target_width_ = target_height_ = 0;  // try again next time
  } else {
    target_width_ = width;
    target_height_ = height;
  }
  return diagnostics;
}

GlBackend::MeshEntry* GlBackend::upload_mesh(const Mesh& mesh,
                                             const std::vector<VertexStream>& requested,
                                             Diagnostics& diagnostics) {
  static const std::vector<VertexStream> kClassicLayout = {
      {0, VertexSemantic::position}, {1, VertexSemantic::normal}, {2, VertexSemantic::uv}};
  const std::vector<VertexStream>& streams = requested.empty() ? kClassicLayout : requested;
  for (const VertexStream& stream : streams) {
    if (stream.location < 0 || stream.location >= max_vertex_attribs_) {
      diagnostics.error({}, 0,
                        "vertex attribute location " + std::to_string(stream.location) +
                            " is outside 0 to " + std::to_string(max_vertex_attribs_ - 1));
      return nullptr;
    }
  }
  // Keyed by content, not by address: a scene's Mesh may be freed and another
  // allocated in its place. Hashing a 64x32 sphere takes microseconds, far
  // less than uploading it again.
  const std::size_t vertex_bytes = mesh.vertices.size() * sizeof(Vertex);
  const std::size_t index_bytes = mesh.indices.size() * sizeof(std::uint32_t);
  // The layout is recorded in the VAO, so it is part of the key.
  std::vector<int> layout;
  for (const VertexStream& stream : streams) {
    layout.push_back(stream.location);
    layout.push_back(static_cast<int>(stream.semantic));
  }
  const std::uint64_t hash =
      content_hash(layout.data(), layout.size() * sizeof(int),
                   content_hash(mesh.indices.data(), index_bytes,
                                content_hash(mesh.vertices.data(), vertex_bytes)));
  for (MeshEntry& entry : meshes_) {
    if (entry.hash == hash && entry.vertex_count == mesh.vertices.size() &&
        entry.index_count == mesh.indices.size()) {
      entry.last_used = tick_;
      return &entry;
    }
  }

  // An index past the end would make the driver read outside the buffer.
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size()) {
      diagnostics.error({}, 0,
                        "mesh index " + std::to_string(i) + " refers to vertex " +
                            std::to_string(mesh.indices[i]) + " of " +
                            std::to_string(mesh.vertices.size()));
      return nullptr;
    }
  }

  evict_least_recent<MeshEntry>(
      meshes_, kMaxCachedMeshes,
      [](const gl::Functions& gl, MeshEntry& e) {
        gl.DeleteVertexArrays(1, &e.vao);
        gl.DeleteBuffers(1, &e.vertex_buffer);
        gl.DeleteBuffers(1, &e.index_buffer);
      },
      gl_);

  MeshEntry entry;
  entry.hash = hash;
  entry.vertex_count = mesh.vertices.size();
  entry.index_count = mesh.indices.size();
  entry.last_used = tick_;
  gl_.GenVertexArrays(1, &entry.vao);
  gl_.GenBuffers(1, &entry.vertex_buffer);
  gl_.GenBuffers(1, &entry.index_buffer);
  gl_.BindVertexArray(entry.vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, entry.vertex_buffer);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_bytes), mesh.vertices.data(),
                 GL_STATIC_DRAW);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, entry.index_buffer);  // recorded in the VAO
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_bytes), mesh.indices.data(),
                 GL_STATIC_DRAW);
  constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
  for (const VertexStream& stream : streams) {
    const auto location = static_cast<GLuint>(stream.location);
    GLint components = 3;
    std::size_t offset = offsetof(Vertex, position);
    if (stream.semantic == VertexSemantic::normal) offset = offsetof(Vertex, normal);
    if (stream.semantic == VertexSemantic::uv) {
      components = 2;
      offset = offsetof(Vertex, uv);
    }
    gl_.EnableVertexAttribArray(location);
    gl_.VertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(offset));
  }
  gl_.BindVertexArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
  ++stats_.mesh_uploads;

  Diagnostics errors = drain_errors("uploading a mesh");
  if (errors.has_errors()) {
    diagnostics.append(errors);
    gl_.DeleteVertexArrays(1, &entry.vao);
    gl_.DeleteBuffers(1, &entry.vertex_buffer);
    gl_.DeleteBuffers(1, &entry.index_buffer);
    return nullptr;
  }
  meshes_.push_back(entry);
  return &meshes_.back();
}

void GlBackend::convert_texels(const Image& image, int bits) {
  // Row 0 of an Image is its top; GL's first row is t = 0. Flipping puts the
  // image's bottom at v = 0, the convention of OBJ files and of OpenGL.
  const auto w = static_cast<std::size_t>(image.width);
  const auto h = static_cast<std::size_t>(image.height);
  if (bits == 16) {
    texels16_.resize(w * h * 3);
    for (std::size_t row = 0; row < h; ++row) {
      const float* src = image.pixels.data() + (h - 1 - row) * w * 3;
      std::uint16_t* dst = texels16_.data() + row * w * 3;
      for (std::size_t i = 0; i < w * 3; ++i) dst[i] = to_unorm16(src[i]);
    }
    return;
  }
  texels_.resize(w * h * 3);
  for (std::size_t row = 0; row < h; ++row) {
    const float* src = image.pixels.data() + (h - 1 - row) * w * 3;
    unsigned char* dst = texels_.data() + row * w * 3;
    for (std::size_t i = 0; i < w * 3; ++i) dst[i] = to_unorm8(src[i]);
  }
}

void GlBackend::upload_level(GLint level, int width, int height, int bits, bool srgb) {
  if (bits == 16) {
    gl_.TexImage2D(GL_TEXTURE_2D, level, GL_RGB16, width, height, 0, GL_RGB, GL_UNSIGNED_SHORT,
                   texels16_.data());
  } else {
    gl_.TexImage2D(GL_TEXTURE_2D, level, srgb ? GL_SRGB8 : GL_RGB8, width, height, 0, GL_RGB,
                   GL_UNSIGNED_BYTE, texels_.data());
  }
}

void GlBackend::upload_mipmaps(TextureEntry& entry, bool srgb) {
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, entry.texture);
  GLint level_number = 1;
  if (entry.bits == 16) {
    for (const MipLevel16& level : build_mip_chain(texels16_.data(), entry.width, entry.height)) {
      gl_.TexImage2D(GL_TEXTURE_2D, level_number++, GL_RGB16, level.width, level.height, 0, GL_RGB,
                     GL_UNSIGNED_SHORT, level.texels.data());
    }
  } else {
    // An sRGB texture's levels are filtered as stored, like its level 0 is
    // uploaded: the mistake it models is in the format, not in the data.
    for (const MipLevel& level : build_mip_chain(texels_.data(), entry.width, entry.height)) {
      gl_.TexImage2D(GL_TEXTURE_2D, level_number++, srgb ? GL_SRGB8 : GL_RGB8, level.width,
                     level.height, 0, GL_RGB, GL_UNSIGNED_BYTE, level.texels.data());
    }
  }
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  entry.has_mipmaps = true;
  ++stats_.mipmap_generations;
}

GlBackend::TextureEntry* GlBackend::upload_texture(const TextureBinding& binding,
                                                   Diagnostics& diagnostics) {
  const Image& image = *binding.image;
  const bool supplied = binding.mipmaps && binding.levels != nullptr;
  const std::string what = "uploading a " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + " texture";
  const std::uint64_t hash = texture_hash(binding);
  for (TextureEntry& entry : textures_) {
    if (entry.hash == hash && entry.width == image.width && entry.height == image.height) {
      entry.last_used = tick_;
      if (binding.mipmaps && !entry.has_mipmaps) {
        convert_texels(image, binding.bits);
        upload_mipmaps(entry, binding.srgb);
        diagnostics.append(drain_errors(what + "'s mipmaps"));
        if (diagnostics.has_errors()) return nullptr;
      }
      return &entry;
    }
  }

  evict_least_recent<TextureEntry>(
      textures_, kMaxCachedTextures,
      [](const gl::Functions& gl, TextureEntry& e) { gl.DeleteTextures(1, &e.texture); }, gl_);

  TextureEntry entry;
  entry.hash = hash;
  entry.width = image.width;
  entry.height = image.height;
  entry.bits = binding.bits;
  entry.last_used = tick_;
  gl_.GenTextures(1, &entry.texture);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, entry.texture);
  convert_texels(image, binding.bits);
  upload_level(0, image.width, image.height, binding.bits, binding.srgb);
  if (supplied) {
    GLint level_number = 1;
    for (const Image& level : *binding.levels) {
      convert_texels(level, binding.bits);
      upload_level(level_number++, level.width, level.height, binding.bits, binding.srgb);
    }
    // A chain that stops before 1x1 is complete only up to its last level.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL,
                      static_cast<GLint>(binding.levels->size()));
    entry.has_mipmaps = true;
  }
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  ++stats_.texture_uploads;
  if (binding.mipmaps && !supplied) upload_mipmaps(entry, binding.srgb);  // from level 0's texels

  Diagnostics errors = drain_errors(what);
  if (errors.has_errors()) {
    diagnostics.append(errors);
    gl_.DeleteTextures(1, &entry.texture);
    return nullptr;
  }
  textures_.push_back(entry);
  return &textures_.back();
}

GLint GlBackend::uniform_location(Program& program, const std::string& name) {
  auto it = program.locations.find(name);
  if (it != program.locations.end()) return it->second;
  const GLint location = gl_.GetUniformLocation(program.id, name.c_str());
  program.locations.emplace(name, location);
  return location;
}

const GlBackend::UniformInfo* GlBackend::uniform_info(const Program& program,
                                                      const std::string& name) const {
  auto it = program.active.find(name);
  if (it != program.active.end()) return &it->second;
  // "a[2]" has the type listed for "a[0]".
  if (name.ends_with(']')) {
    const std::size_t open = name.rfind('[');
    if (open != std::string::npos) {
      it = program.active.find(name.substr(0, open) + "[0]");
      if (it != program.active.end()) return &it->second;
    }
  }
  return nullptr;
}

void GlBackend::set_uniform(GLint location, std::size_t kind, const float* f, GLint integer) {
  switch (kind) {
    case 0:
      gl_.Uniform1f(location, f[0]);
      break;
    case 1:
      gl_.Uniform1i(location, integer);
      break;
    case 2:
      gl_.Uniform3fv(location, 1, f);
      break;
    case 3:
      gl_.UniformMatrix3fv(location, 1, GL_FALSE, f);
      break;
    case 4:
      gl_.UniformMatrix4fv(location, 1, GL_FALSE, f);
      break;
    case 5:
      gl_.Uniform2fv(location, 1, f);
      break;
    case 6:
      gl_.Uniform4fv(location, 1, f);
      break;
    default:
      break;
  }
}

void GlBackend::set_uniform(Program& program, GLint location, const UniformValue& value) {
  const bool saved = std::any_of(program.saved.begin(), program.saved.end(),
                                 [&](const auto& s) { return s.first == location; });
  if (!saved) {
    // Never set before, so it still holds its link-time value.
    SavedUniform original;
    original.kind = value.index();
    if (original.kind == 1) {
      gl_.GetUniformiv(program.id, location, &original.integer);
    } else {
      gl_.GetUniformfv(program.id, location, original.floats);
    }
    program.saved.emplace_back(location, original);
  }
  std::visit(Overloaded{
                 [&](float v) { set_uniform(location, 0, &v, 0); },
                 [&](int v) { set_uniform(location, 1, nullptr, v); },
                 [&](const glm::vec3& v) { set_uniform(location, 2, glm::value_ptr(v), 0); },
                 [&](const glm::mat3& v) { set_uniform(location, 3, glm::value_ptr(v), 0); },
                 [&](const glm::mat4& v) { set_uniform(location, 4, glm::value_ptr(v), 0); },
                 [&](const glm::vec2& v) { set_uniform(location, 5, glm::value_ptr(v), 0); },
                 [&](const glm::vec4& v) { set_uniform(location, 6, glm::value_ptr(v), 0); },
             },
             value);
}

Result<Image> GlBackend::draw(ProgramId program, const DrawCall& call) {
  return draw_passes({}, program, call);
}

GlBackend::Program* GlBackend::program_of(ProgramId id, Diagnostics& diagnostics) {
  auto handle = handles_.find(id);
  if (handle != handles_.end()) return handle->second;
  diagnostics.error(
      {}, 0,
      "draw with program " + std::to_string(id) + ", which was not built or was " + "released");
  return nullptr;
}

Diagnostics GlBackend::check_size(int width, int height) const {
  const int max_width = std::min(max_renderbuffer_size_, max_viewport_[0]);
  const int max_height = std::min(max_renderbuffer_size_, max_viewport_[1]);
  if (width >= 1 && height >= 1 && width <= max_width && height <= max_height) return {};
  Diagnostics diagnostics;
  diagnostics.error({}, 0,
                    "cannot draw " + std::to_string(width) + "x" + std::to_string(height) +
                        " pixels: the size must be 1x1 to " + std::to_string(max_width) + "x" +
                        std::to_string(max_height));
  return diagnostics;
}

Diagnostics GlBackend::draw_call(Program& program, const DrawCall& call,
                                 const std::vector<LiveTarget>& targets) {
  Diagnostics diagnostics;
  // Everything that can be refused is checked before any state changes.
  if (call.mesh == nullptr) {
    diagnostics.error({}, 0, "draw without a mesh");
    return diagnostics;
  }
  struct Resolved {
    GLint location;
    const Uniform* uniform;
  };
  std::vector<Resolved> uniforms;
  uniforms.reserve(call.uniforms.size());
  for (const Uniform& uniform : call.uniforms) {
    const GLint location = uniform_location(program, uniform.name);
    if (location == -1) continue;  // not declared, or optimised away: ignored
    const UniformInfo* info = uniform_info(program, uniform.name);
    if (info != nullptr && !accepts(info->type, uniform.value.index())) {
      const char* declared = numeric_type_name(info->type);
      diagnostics.error({}, 0,
                        "uniform `" + uniform.name + "' is declared " +
                            (declared ? std::string(declared) : std::string("as a sampler")) +
                            " in the program, but the scene gives it a " +
                            value_type_name(uniform.value.index()));
      continue;
    }
    uniforms.push_back({location, &uniform});
  }
  for (const TextureBinding& binding : call.textures) {
    if (binding.unit < 0 || binding.unit >= max_texture_units_) {
      diagnostics.error({}, 0,
                        "texture unit " + std::to_string(binding.unit) + " is outside 0 to " +
                            std::to_string(max_texture_units_ - 1));
    } else if (binding.image == nullptr || binding.image->empty() ||
               binding.image->pixels.size() !=
                   static_cast<std::size_t>(binding.image->width) * binding.image->height * 3) {
      diagnostics.error({}, 0, "texture unit " + std::to_string(binding.unit) + " has no image");
    } else if (binding.image->width > max_texture_size_ ||
               binding.image->height > max_texture_size_) {
      diagnostics.error({}, 0,
                        "the texture on unit " + std::to_string(binding.unit) + " is larger than " +
                            std::to_string(max_texture_size_) + " pixels");
    } else if (const std::string problem = texture_format_problem(binding); !problem.empty()) {
      diagnostics.error({}, 0, problem);
    }
  }
  std::vector<const LiveTarget*> sampled;
  for (const TargetSampler& sampler : call.targets) {
    auto it = std::find_if(targets.begin(), targets.end(),
                           [&](const LiveTarget& t) { return t.name == sampler.target; });
    if (sampler.unit < 0 || sampler.unit >= max_texture_units_) {
      diagnostics.error({}, 0,
                        "texture unit " + std::to_string(sampler.unit) + " is outside 0 to " +
                            std::to_string(max_texture_units_ - 1));
    } else if (it == targets.end()) {
      diagnostics.error({}, 0,
                        "unit " + std::to_string(sampler.unit) + " samples target '" +
                            sampler.target + "', which no earlier pass of this render drew");
    } else if (sampler.compare && it->kind != PassTarget::Kind::depth) {
      diagnostics.error({}, 0, "target '" + sampler.target + "' holds no depth to compare with");
    }
    sampled.push_back(it == targets.end() ? nullptr : &*it);
  }
  if (diagnostics.has_errors()) return diagnostics;

  MeshEntry* mesh = upload_mesh(*call.mesh, call.streams, diagnostics);
  if (mesh == nullptr) return diagnostics;
  // Only the GL names are kept: the next upload may move the entries.
  std::vector<GLuint> texture_names;
  for (const TextureBinding& binding : call.textures) {
    TextureEntry* texture = upload_texture(binding, diagnostics);
    if (texture == nullptr) return diagnostics;
    texture_names.push_back(texture->texture);
  }

  gl_.Enable(GL_DEPTH_TEST);
  if (call.cull_back_faces) {
    gl_.Enable(GL_CULL_FACE);
  } else {
    gl_.Disable(GL_CULL_FACE);
  }
  gl_.UseProgram(program.id);
  for (const auto& [location, original] : program.saved)
    set_uniform(location, original.kind, original.floats, original.integer);
  diagnostics.append(drain_errors("restoring uniform defaults"));
  for (const Resolved& resolved : uniforms) {
    set_uniform(program, resolved.location, resolved.uniform->value);
    const GLenum error = gl_.GetError();
    if (error != GL_NO_ERROR) {
      diagnostics.error({}, 0,
                        "OpenGL reported " + gl::error_name(error) + " setting uniform `" +
                            resolved.uniform->name + "'");
    }
  }
  for (std::size_t i = 0; i < call.textures.size(); ++i) {
    const TextureBinding& binding = call.textures[i];
    const auto unit = static_cast<GLuint>(binding.unit);
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D, texture_names[i]);
    gl_.BindSampler(unit, samplers_[(binding.mipmaps ? 2 : 0) + (binding.repeat ? 1 : 0)]);
  }
  std::vector<GLuint> target_samplers(call.targets.size(), 0);
  if (!target_samplers.empty()) {
    gl_.GenSamplers(static_cast<GLsizei>(target_samplers.size()), target_samplers.data());
  }
  for (std::size_t i = 0; i < call.targets.size(); ++i) {
    const TargetSampler& sampler = call.targets[i];
    const auto unit = static_cast<GLuint>(sampler.unit);
    configure_target_sampler(target_samplers[i], sampler);
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(target_binding(*sampled[i]), sampled[i]->texture);
    gl_.BindSampler(unit, target_samplers[i]);
  }

  // A uniform that could not be set would make a wrong image: none is drawn.
  if (!diagnostics.has_errors() && mesh->index_count > 0) {
    gl_.BindVertexArray(mesh->vao);
    gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh->index_count), GL_UNSIGNED_INT,
                     nullptr);
    gl_.BindVertexArray(0);
  }

  // Units left bound would be sampled by the next scene's unset samplers.
  for (const TextureBinding& binding : call.textures) {
    const auto unit = static_cast<GLuint>(binding.unit);
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    gl_.BindSampler(unit, 0);
  }
  for (std::size_t i = 0; i < call.targets.size(); ++i) {
    const auto unit = static_cast<GLuint>(call.targets[i].unit);
    gl_.ActiveTexture(GL_TEXTURE0 + unit);
    gl_.BindTexture(target_binding(*sampled[i]), 0);
    gl_.BindSampler(unit, 0);
  }
  if (!target_samplers.empty()) {
    gl_.DeleteSamplers(static_cast<GLsizei>(target_samplers.size()), target_samplers.data());
  }
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.UseProgram(0);
  return diagnostics;
}

Result<Image> GlBackend::draw_passes(const std::vector<RenderPass>& passes, ProgramId program_id,
                                     const DrawCall& call) {
  if (!make_current())
    return single_error({}, 0, "making the " + info_.name + " context current failed");
  drain_errors("an earlier call");  // already reported there
  ++tick_;

  Diagnostics diagnostics;
  Program* program = program_of(program_id, diagnostics);
  diagnostics.append(check_size(call.width, call.height));
  for (const RenderPass& pass : passes) {
    program_of(pass.program, diagnostics);
    diagnostics.append(check_pass(pass));
  }
  if (diagnostics.has_errors()) return diagnostics;

  // The targets live for this render only; deleted however it ends.
  std::vector<LiveTarget> targets;
  struct Release {
    GlBackend& backend;
    std::vector<LiveTarget>& targets;
    ~Release() {
      for (LiveTarget& t : targets) backend.delete_target(t);
    }
  } release{*this, targets};

  for (const RenderPass& pass : passes) {
    diagnostics.append(draw_pass(pass, targets));
    if (diagnostics.has_errors()) return diagnostics;
  }

  diagnostics.append(ensure_target(call.width, call.height));
  if (diagnostics.has_errors()) return diagnostics;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.Viewport(0, 0, call.width, call.height);
  gl_.ClearColor(call.clear_color.r, call.clear_color.g, call.clear_color.b, 1.0f);
  gl_.ClearDepth(1.0);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  diagnostics.append(draw_call(*program, call, targets));
  const bool drawn = !diagnostics.has_errors();
  if (drawn) {
    gl_.Finish();
    readback_.resize(static_cast<std::size_t>(call.width) * call.height * 4);
    gl_.ReadPixels(0, 0, call.width, call.height, GL_RGBA, GL_FLOAT, readback_.data());
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  diagnostics.append(drain_errors("drawing"));
  if (diagnostics.has_errors()) return diagnostics;
  ++stats_.draws;

  // GL's row 0 is the bottom; an Image's is the top. Every pixel is written
  // below, so none is zeroed first.
  Image image(call.width, call.height, Image::Unfilled{});
  const auto w = static_cast<std::size_t>(call.width);
  const auto h = static_cast<std::size_t>(call.height);
  // Clamped below like a display would, NaN to 0; but a shader that computes
  // them has a bug the picture alone does not name.
  // One pass over the read-back floats does both, counting and converting:
  // it runs for every render of a check.
  std::size_t non_finite = 0;
  for (std::size_t y = 0; y < h; ++y) {
    const float* src = readback_.data() + (h - 1 - y) * w * 4;
    float* dst = image.pixels.data() + y * w * 3;
    std::size_t x = 0;
#if defined(__SSE2__)
    // A pixel at a time, its four channels at once (GCC leaves the scalar
    // loop's NaN-exact clamp as branches). Each store writes a fourth float,
    // alpha, where the next pixel's red goes: the row's last pixel is left
    // to the scalar loop, so no store reaches past the row.
    const __m128i exponent = _mm_set1_epi32(0x7f800000);
    const __m128i colour_lanes = _mm_set_epi32(0, -1, -1, -1);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    __m128i bad = _mm_setzero_si128();  // per lane, minus the count of non-finite values
    for (; x + 1 < w; ++x) {
      const __m128 p = _mm_loadu_ps(src + 4 * x);
      // Infinite or NaN: every exponent bit set.
      const __m128i e = _mm_and_si128(_mm_castps_si128(p), exponent);
      bad = _mm_add_epi32(bad, _mm_and_si128(_mm_cmpeq_epi32(e, exponent), colour_lanes));
      // max(p, 0) gives its second operand, 0, where p is NaN: as display_value.
      _mm_storeu_ps(dst + 3 * x, _mm_min_ps(_mm_max_ps(p, zero), one));
    }
    alignas(16) std::int32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), bad);
    non_finite += static_cast<std::size_t>(-(lanes[0] + lanes[1] + lanes[2]));
#endif
    for (; x < w; ++x) {
      for (std::size_t c = 0; c < 3; ++c) {
        const float v = src[4 * x + c];
        non_finite += std::isfinite(v) ? 0 : 1;
        dst[3 * x + c] = display_value(v);
      }
    }
    if (call.to_8bit_levels) quantize_to_8bit(dst, w * 3);
  }
  if (non_finite > 0) {
    diagnostics.warning({}, 0,
                        std::to_string(non_finite) +
                            " colour values the shaders computed are NaN or infinite (drawn as " +
                            "black or white)");
  }
  if (diagnostics.empty()) return image;
  return Result<Image>(std::move(image), std::move(diagnostics));
}

}  // namespace render
}  // namespace sg
