// Rendering behind one small interface, so that spec, compare and grade are
// tested without a GL context, and OSMesa, EGL (and later others) render
// behind it alike.
//
// Lifecycle: create a backend once per process; build programs; draw any
// number of times; release programs; destroy the backend. A backend is not
// thread-safe: use it from the thread that created it.
#pragma once

#include <glm/glm.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/mesh.hpp"

namespace sg {

// GLSL's float, int (also bool and the samplers' units), vec3, mat3, mat4,
// vec2 and vec4, in this order (the alternatives' indices are kept stable).
using UniformValue = std::variant<float, int, glm::vec3, glm::mat3, glm::mat4, glm::vec2, glm::vec4>;

struct Uniform {
  std::string name;
  UniformValue value;
};

struct TextureBinding {
  int unit = 0;
  const Image* image = nullptr;  // level 0, uploaded as `bits`-bit unsigned normalised RGB
  bool mipmaps = true;           // trilinear filtering with mipmaps (computed unless `levels`)
  bool repeat = true;            // GL_REPEAT, else GL_CLAMP_TO_EDGE
  // 8 uploads GL_RGB8, 16 GL_RGB16: LEAN mapping's second moments need more
  // than 8 bits, and the float Image is converted directly, losing nothing more.
  int bits = 8;
  // GL_SRGB8 instead of GL_RGB8 (8 bits only): the sampler decodes sRGB, as
  // when a data texture is wrongly marked as colour. Off, texels reach the
  // shader as stored.
  bool srgb = false;
  // Mip levels 1..n supplied by the caller (LEAN maps filter their moments,
  // not their colours), used instead of the computed chain when `mipmaps` is
  // set. Each level is max(1, floor(previous / 2)) in each dimension; the
  // chain may stop before 1x1 (GL_TEXTURE_MAX_LEVEL is then n).
  const std::vector<Image>* levels = nullptr;
  // The content hash of the image and `levels`, where the caller took it
  // once (MadeTexture::texel_hash); 0: the backend hashes them on each draw,
  // some milliseconds for a large texture with its mip chain.
  std::uint64_t texel_hash = 0;
};

// The content hash of a texture's texels: the image's values, then each of
// `levels` (may be null) with its size.
std::uint64_t texel_hash(const Image& image, const std::vector<Image>* levels);

// Which of a Vertex's fields feeds an attribute location.
enum class VertexSemantic { position, normal, uv };

struct VertexStream {
  int location = 0;
  VertexSemantic semantic = VertexSemantic::position;
};

// A sampler of a target an earlier pass of the same render drew.
struct TargetSampler {
  int unit = 0;
  std::string target;  // RenderPass::target's name
  enum class Filter { nearest, bilinear, trilinear } filter = Filter::bilinear;
  bool repeat = false;   // else clamped to the edge
  bool compare = false;  // a depth target read by a sampler2DShadow (GL_LEQUAL)
};

struct DrawCall {
  const Mesh* mesh = nullptr;
  // The vertex layout: each stream at its location. Empty: position at 0,
  // normal at 1, uv at 2.
  std::vector<VertexStream> streams;
  std::vector<Uniform> uniforms;  // set where the program declares them, ignored otherwise
  std::vector<TextureBinding> textures;
  std::vector<TargetSampler> targets;  // of the passes drawn before this call
  int width = 512;
  int height = 512;
  glm::vec3 clear_color{0.0f};
  bool cull_back_faces = false;
  // The image comes back rounded to 8-bit levels, as quantize_to_8bit
  // rounds it (what an 8-bit display shows); a backend does it as it reads
  // the pixels back, while each row is in cache, rather than in a pass of
  // its own over the whole image.
  bool to_8bit_levels = false;
};

using ProgramId = int;

// What a render pass draws into, for the draws after it to sample.
struct PassTarget {
  std::string name;
  enum class Kind { colour, depth, cube } kind = Kind::colour;
  // Colour and cube faces; a depth target is GL_DEPTH_COMPONENT24.
  enum class Format { rgba8, rgba16f, rgba32f } format = Format::rgba8;
  int width = 512;
  int height = 512;      // a cube's faces are width x width
  bool mipmaps = false;  // colour and cube: a mip chain made after drawing
};

// One pass before a render's last draw: `program` drawn into `target` once,
// or for a cube once per face, in GL's order +X, -X, +Y, -Y, +Z, -Z. The
// calls' width and height are ignored: the target's are used.
struct RenderPass {
  ProgramId program = 0;
  PassTarget target;
  std::vector<DrawCall> calls;
};

// Locations for variables a shader declares without layout(location): bound
// by name before linking. An explicit layout in the source wins, as GL says.
struct ProgramBindings {
  std::vector<std::pair<std::string, int>> attributes;
  std::vector<std::pair<std::string, int>> fragment_outputs;
};

// What rendered, recorded in every result file and with baked images.
struct BackendInfo {
  std::string name;            // "osmesa" or "egl"
  std::string renderer;        // GL_RENDERER: "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_version;      // GL_VERSION: "4.5 (Core Profile) Mesa 22.3.6"
  std::string driver_version;  // the driver's part of GL_VERSION: "Mesa 22.3.6"
  std::string vendor;          // GL_VENDOR: "Mesa/X.org"
  std::string context;         // the context's API: "EGL 1.5 (Mesa Project), surfaceless platform"

  // "llvmpipe (LLVM 15.0.6, 256 bits); OpenGL 4.5 (Core Profile) Mesa 22.3.6",
  // the same through either API for the same driver: what renders the same
  // images, and so what keys cached reference images.
  std::string description() const { return renderer + "; OpenGL " + gl_version; }
};

class Backend {
 public:
  virtual ~Backend() = default;

  virtual BackendInfo info() const = 0;

  // info().description(), recorded with baked images.
  std::string renderer() const { return info().description(); }

  // Compiles and links with the driver, binding `bindings` first. Driver
  // messages are re-addressed to the sources' paths and lines.
  virtual Result<ProgramId> build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                          const ProgramBindings& bindings) = 0;

  virtual void release_program(ProgramId program) = 0;

  // Draws the mesh into a floating-point (RGBA32F) target with a depth buffer
  // and returns the colour, row 0 at the top, each channel clamped to [0, 1].
  virtual Result<Image> draw(ProgramId program, const DrawCall& call) = 0;

  // Draws `passes` in order, each into its target, then `call` as draw()
  // does. Each draw may sample the targets of the passes before it; the
  // targets live for this call only.
  virtual Result<Image> draw_passes(const std::vector<RenderPass>& passes, ProgramId program,
                                    const DrawCall& call) = 0;
};

struct BackendOptions {
  // "osmesa", "egl", or "auto": OSMesa where it can create a context (Mesa
  // before 25.1 has it), else EGL.
  std::string backend = "auto";
  // Gallium driver: "" for Mesa's default (llvmpipe, or with EGL a GPU's
  // driver where there is one), or "softpipe", "llvmpipe". Set through
  // GALLIUM_DRIVER before the first context is created.
  std::string gallium_driver;
  int gl_major = 3;  // minimum core-profile version requested
  int gl_minor = 3;
};

// The backends' names, for options and messages: {"auto", "osmesa", "egl"}.
const std::vector<std::string>& backend_names();

// The backend options.backend names. Fails with a clear message when it
// cannot create a core profile context (with "auto", saying why for both).
Result<std::unique_ptr<Backend>> create_backend(const BackendOptions& options = {});

// What a fake backend was asked to do.
struct FakeBackendCounts {
  int programs_built = 0;
  int programs_released = 0;
  int draws = 0;
  int pass_draws = 0;  // render passes drawn before a draw
};

// A backend without GL, for tests of the grader, its caches and the
// diagnosis: its image depends only on the program's sources, the uniforms
// and the textures, so the same shaders on the same scene draw the same
// image and others draw others. It counts its calls into `counts`.
std::unique_ptr<Backend> make_fake_backend(std::shared_ptr<FakeBackendCounts> counts = nullptr);

// A headless OSMesa or EGL core-profile context, whatever options.backend says.
Result<std::unique_ptr<Backend>> create_osmesa_backend(const BackendOptions& options = {});
Result<std::unique_ptr<Backend>> create_egl_backend(const BackendOptions& options = {});

// Opens the library of the backend named ("osmesa" or "egl") without making
// a context: a server that forks a child per check does this once, so that
// no child loads libOSMesa and libLLVM and relocates them again (some 40 ms).
void load_backend_library(const std::string& name);

// Releases the headless EGL context current on this thread, if any: glvnd
// binds a window's GLX context (the viewer's) only while no EGL context is
// current. Does nothing, and loads no EGL, when no EGL context was made.
void release_egl_context();

}  // namespace sg
