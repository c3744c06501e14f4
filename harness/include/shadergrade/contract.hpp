// What a sheet's contract binds for one draw: the uniforms' values, the
// textures made from a scene's images, and the vertex streams, all by the
// sheet's own names (spec.hpp, Contract). The harness spells none of them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/render.hpp"
#include "shadergrade/spec.hpp"

namespace sg {

// A texture as the backend takes it: level 0, and the levels below it where
// the recipe makes them (empty: the backend averages level 0 itself), with
// the values the recipe gives ("scale" of the LEAN textures).
struct MadeTexture {
  Image base;
  std::vector<Image> levels;
  std::map<std::string, float> values;
  // The content hash of base and levels, taken once when made: a render's
  // backend keys its uploaded textures by it (TextureBinding::texel_hash).
  std::uint64_t texel_hash = 0;
};

// The textures of `settings` made from a scene's images (by image id; an
// image the scene lacks must have been filled in with the slot's `missing`
// texel). Keyed by sampler name.
std::map<std::string, MadeTexture> make_textures(const TextureSettings& settings,
                                                 const std::map<std::string, Image>& images);

// The bindings of those textures, each on its recipe's unit. The pointers
// point into `made`.
std::vector<TextureBinding> texture_bindings(const TextureSettings& settings,
                                             const std::map<std::string, MadeTexture>& made);

// What uniforms may take of a render pass's camera (pass.<name>.<value>).
struct PassView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
};
using PassViews = std::map<std::string, PassView>;  // by pass name

// Every uniform's value for `scene`. Samplers get their texture's unit; the
// values of passes not in `passes` are identities and zeros. Fails only for
// a scene the loader did not check (a value missing or of the wrong size),
// naming the uniform.
Result<std::vector<Uniform>> contract_uniforms(const Contract& contract,
                                               const TextureSettings& settings,
                                               const SceneSpec& scene,
                                               const std::map<std::string, MadeTexture>& made,
                                               const PassViews& passes = {});

// The scene as render pass `pass` draws it: the pass's camera (its eye and
// target taken from the scene's values where it names them), its target's
// size and clear colour. A cube's `face` (0 to 5) turns the camera to look
// along +X, -X, +Y, -Y, +Z or -Z, 90 degrees wide, as GL's cube faces lie.
SceneSpec pass_scene(const Contract& contract, const PassSpec& pass, const SceneSpec& scene,
                     int face = -1);
PassView pass_view(const SceneSpec& pass_scene);

// The target `pass` draws into; with a mip chain where a sampler of
// `settings` reads it trilinearly.
PassTarget pass_target(const PassSpec& pass, const TextureSettings& settings);

// The samplers of `settings` that read the targets of the passes `drawn`.
std::vector<TargetSampler> target_samplers(const TextureSettings& settings,
                                           const std::vector<std::string>& drawn);

// One triangle that covers the clip-space square, uv 0 to 1 across it: what
// a full-screen pass draws.
const Mesh& fullscreen_triangle();

// The attributes' vertex streams.
std::vector<VertexStream> vertex_streams(const Contract& contract);

// The scene's matrices, as the derived sources give them.
glm::mat4 view_matrix(const SceneSpec& scene);
glm::mat4 projection_matrix(const SceneSpec& scene);

}  // namespace sg
