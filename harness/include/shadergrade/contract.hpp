// What a sheet's contract binds for one draw: the uniforms' values, the
// textures made from a scene's images, and the vertex streams, all by the
// sheet's own names (spec.hpp, Contract). The harness spells none of them.
#pragma once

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

// Every uniform's value for `scene`. Samplers get their texture's unit.
// Fails only for a scene the loader did not check (a value missing or of
// the wrong size), naming the uniform.
Result<std::vector<Uniform>> contract_uniforms(const Contract& contract,
                                               const TextureSettings& settings,
                                               const SceneSpec& scene,
                                               const std::map<std::string, MadeTexture>& made);

// The attributes' vertex streams.
std::vector<VertexStream> vertex_streams(const Contract& contract);

// The scene's matrices, as the derived sources give them.
glm::mat4 view_matrix(const SceneSpec& scene);
glm::mat4 projection_matrix(const SceneSpec& scene);

}  // namespace sg
