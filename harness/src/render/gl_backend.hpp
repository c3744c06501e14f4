// The OpenGL backend behind sg::Backend, on an OSMesa or EGL context (see
// gl_context.hpp). Declared here, rather than only in the .cpp, so that the
// tests can check what it caches through stats().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/gl_context.hpp"
#include "render/gl_loader.hpp"
#include "shadergrade/render.hpp"

namespace sg::render {

class GlBackend final : public Backend {
 public:
  // What the backend did, counted since creation: the tests use these to see
  // that caches hit and miss when they should.
  struct Stats {
    int mesh_uploads = 0;
    int texture_uploads = 0;
    int mipmap_generations = 0;  // mip chains computed and uploaded
    int target_allocations = 0;  // colour and depth storage (re)allocated
    int draws = 0;
    int pass_draws = 0;      // calls of render passes, each cube face one
    int program_links = 0;   // programs compiled and linked by the driver
    int program_reuses = 0;  // builds answered with an already linked program
  };

  using ContextFactory = Result<std::unique_ptr<GlContext>> (*)(const ContextRequest&);

  // A backend on a context that `create_context` makes (create_osmesa_context
  // or create_egl_context); options.backend is not looked at.
  static Result<std::unique_ptr<GlBackend>> create(const BackendOptions& options,
                                                   ContextFactory create_context);

  GlBackend(const GlBackend&) = delete;
  GlBackend& operator=(const GlBackend&) = delete;
  ~GlBackend() override;

  BackendInfo info() const override { return info_; }
  Result<ProgramId> build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                  const ProgramBindings& bindings) override;
  void release_program(ProgramId program) override;
  Result<Image> draw(ProgramId program, const DrawCall& call) override;
  Result<Image> draw_passes(const std::vector<RenderPass>& passes, ProgramId program,
                            const DrawCall& call) override;

  const Stats& stats() const { return stats_; }

 private:
  struct UniformInfo {
    GLenum type = 0;
    GLint size = 0;
  };
  // A uniform's value before the first draw set it (the link-time default),
  // restored before every draw so that one scene's values never leak into
  // the next: a result must not depend on the order scenes are drawn in.
  struct SavedUniform {
    std::size_t kind = 0;  // UniformValue's alternative
    float floats[16] = {};
    GLint integer = 0;
  };
  struct Program {
    GLuint id = 0;
    // Paths, sources and attribute bindings: a build with the same key gets
    // this program again, with llvmpipe's compiled code (JIT costs about 100 ms
    // of CPU per program at the first draw).
    std::string key;
    std::uint64_t key_hash = 0;
    int handles = 0;                                      // ProgramIds not yet released
    std::uint64_t idle_since = 0;                         // tick of the last release, for eviction
    std::unordered_map<std::string, UniformInfo> active;  // from glGetActiveUniform
    std::unordered_map<std::string, GLint> locations;     // looked up so far
    std::vector<std::pair<GLint, SavedUniform>> saved;
  };
  struct MeshEntry {
    std::uint64_t hash = 0;
    std::size_t vertex_count = 0;
    std::size_t index_count = 0;
    GLuint vao = 0, vertex_buffer = 0, index_buffer = 0;
    std::uint64_t last_used = 0;
  };
  struct TextureEntry {
    std::uint64_t hash = 0;  // of the texels, the format and any supplied levels
    int width = 0, height = 0;
    int bits = 8;
    GLuint texture = 0;
    bool has_mipmaps = false;
    std::uint64_t last_used = 0;
  };

  // A render pass's target while its render lasts (gl_passes.cpp).
  struct LiveTarget {
    std::string name;
    PassTarget::Kind kind = PassTarget::Kind::colour;
    GLuint texture = 0;
    GLuint framebuffer = 0;
    GLuint depth_buffer = 0;  // colour and cube targets: the depth they test against
  };

  GlBackend() = default;

  bool make_current();
  Diagnostics drain_errors(const std::string& what);
  Diagnostics ensure_target(int width, int height);
  Diagnostics check_size(int width, int height) const;
  Program* program_of(ProgramId id, Diagnostics& diagnostics);
  // Sets up and issues one call into the bound framebuffer, which the caller
  // has cleared; `targets` are what the call's target samplers may read.
  Diagnostics draw_call(Program& program, const DrawCall& call,
                        const std::vector<LiveTarget>& targets);
  // Render passes (gl_passes.cpp): checked before anything is drawn, then
  // each drawn into a new target appended to `targets`.
  Diagnostics check_pass(const RenderPass& pass) const;
  Diagnostics draw_pass(const RenderPass& pass, std::vector<LiveTarget>& targets);
  Diagnostics create_target(const PassTarget& target, LiveTarget& out);
  void delete_target(LiveTarget& target);
  void configure_target_sampler(GLuint sampler, const TargetSampler& how);
  static GLenum target_binding(const LiveTarget& target);
  MeshEntry* upload_mesh(const Mesh& mesh, const std::vector<VertexStream>& streams,
                         Diagnostics& diagnostics);
  // Level 0 is uploaded once per content and format; the mipmap levels
  // (computed on the CPU, see mipmaps.hpp) when a binding first asks for them,
  // or the binding's own levels with level 0.
  TextureEntry* upload_texture(const TextureBinding& binding, Diagnostics& diagnostics);
  // Into texels_ (8 bits) or texels16_ (16 bits), as RGB rows bottom-up.
  void convert_texels(const Image& image, int bits);
  // glTexImage2D of texels_ or texels16_ as `level` of the bound texture.
  void upload_level(GLint level, int width, int height, int bits, bool srgb);
  void upload_mipmaps(TextureEntry& entry, bool srgb);  // computed from level 0's texels
  GLint uniform_location(Program& program, const std::string& name);
  const UniformInfo* uniform_info(const Program& program, const std::string& name) const;
  void set_uniform(GLint location, std::size_t kind, const float* floats, GLint integer);
  void set_uniform(Program& program, GLint location, const UniformValue& value);

  gl::Functions gl_;
  BackendInfo info_;

  GLint max_renderbuffer_size_ = 0;
  GLint max_viewport_[2] = {0, 0};
  GLint max_texture_size_ = 0;
  GLint max_texture_units_ = 0;
  GLint max_vertex_attribs_ = 16;

  GLuint framebuffer_ = 0, color_buffer_ = 0, depth_buffer_ = 0;
  int target_width_ = 0, target_height_ = 0;
  GLuint samplers_[4] = {0, 0, 0, 0};  // [mipmaps * 2 + repeat]

  std::vector<std::unique_ptr<Program>> programs_;  // built, in use or idle
  std::unordered_map<ProgramId, Program*> handles_;
  ProgramId next_program_ = 1;
  std::vector<MeshEntry> meshes_;
  std::vector<TextureEntry> textures_;
  std::uint64_t tick_ = 0;  // for least-recently-used eviction

  // What glReadPixels fills, 4 MiB a 512x512 render: on huge pages and
  // never zeroed (ReadPixels writes all of it), as a fresh process's first
  // render would otherwise fault in a thousand small pages.
  FloatBuffer readback_;
  std::vector<unsigned char> texels_;
  std::vector<std::uint16_t> texels16_;
  Stats stats_;
  // Last, so that the GL objects above are deleted (by the destructor) while
  // the context still exists.
  std::unique_ptr<GlContext> context_;
};

}  // namespace sg::render
