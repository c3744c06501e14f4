#include "shadergrade/contract.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <utility>

#include "shadergrade/lean.hpp"

namespace sg {

namespace {

MadeTexture of_chain(std::vector<Image> chain) {
  MadeTexture out;
  out.base = std::move(chain.front());
  out.levels.assign(std::make_move_iterator(chain.begin() + 1),
                    std::make_move_iterator(chain.end()));
  return out;
}

UniformValue value_of(const std::string& type, const std::vector<double>& n) {
  auto f = [&](std::size_t i) { return static_cast<float>(n[i]); };
  if (type == "int" || type == "bool") return static_cast<int>(std::lround(n[0]));
  if (type == "vec2") return glm::vec2(f(0), f(1));
  if (type == "vec3") return glm::vec3(f(0), f(1), f(2));
  if (type == "vec4") return glm::vec4(f(0), f(1), f(2), f(3));
  if (type == "mat3" || type == "mat4") {
    const int side = type == "mat3" ? 3 : 4;
    glm::mat4 m(1.0f);
    for (int c = 0; c < side; ++c)
      for (int r = 0; r < side; ++r) m[c][r] = f(static_cast<std::size_t>(c * side + r));
    if (side == 3) return glm::mat3(m);
    return m;
  }
  return f(0);
}

// The scene's matrices, made once for all the uniforms of a draw.
struct SceneMatrices {
  glm::mat4 model, view, projection;
  explicit SceneMatrices(const SceneSpec& scene)
      : model(scene.model.matrix()), view(view_matrix(scene)), projection(projection_matrix(scene)) {}
};

UniformValue derived_value(const std::string& path, const SceneSpec& scene,
                           const SceneMatrices& matrices) {
  const glm::mat4& model = matrices.model;
  const glm::mat4& view = matrices.view;
  const glm::mat4& projection = matrices.projection;
  if (path == "model") return model;
  if (path == "view") return view;
  if (path == "projection") return projection;
  if (path == "model_view") return view * model;
  if (path == "view_projection") return projection * view;
  if (path == "model_view_projection") return projection * view * model;
  if (path == "inverse_view") return glm::inverse(view);
  if (path == "normal_matrix") return glm::transpose(glm::inverse(glm::mat3(model)));
  if (path == "view_normal_matrix") return glm::transpose(glm::inverse(glm::mat3(view * model)));
  if (path == "camera.position") return scene.camera.eye;
  if (path == "camera.target") return scene.camera.target;
  if (path == "camera.direction") return glm::normalize(scene.camera.target - scene.camera.eye);
  if (path == "viewport") {
    return glm::vec2(static_cast<float>(scene.width), static_cast<float>(scene.height));
  }
  return 0.0f;  // the loader accepts only the sources above
}

}  // namespace

glm::mat4 view_matrix(const SceneSpec& scene) {
  return glm::lookAt(scene.camera.eye, scene.camera.target, scene.camera.up);
}

glm::mat4 projection_matrix(const SceneSpec& scene) {
  const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
  if (scene.camera.ortho_height > 0.0f) {
    const float h = scene.camera.ortho_height / 2.0f;
    return glm::ortho(-h * aspect, h * aspect, -h, h, scene.camera.near_plane,
                      scene.camera.far_plane);
  }
  return glm::perspective(glm::radians(scene.camera.fov_degrees), aspect, scene.camera.near_plane,
                          scene.camera.far_plane);
}

std::map<std::string, MadeTexture> make_textures(const TextureSettings& settings,
                                                 const std::map<std::string, Image>& images) {
  std::map<std::string, MadeTexture> made;
  // The two LEAN textures come from one computation; it is kept for the
  // second of a pair made with the same options.
  std::map<std::string, LeanTextures> lean_by_options;
  for (const TextureRecipe& recipe : settings.recipes) {
    auto image = images.find(recipe.image);
    if (image == images.end()) continue;
    const Image& source = image->second;
    if (recipe.make == "averaged-normals") {
      made[recipe.sampler] = of_chain(averaged_normal_chain(source, recipe.bits));
    } else if (recipe.make == "lean-first" || recipe.make == "lean-second") {
      const std::string key = recipe.image + '/' + std::to_string(recipe.bits) + '/' +
                              std::to_string(recipe.from_averaged_normals);
      auto it = lean_by_options.find(key);
      if (it == lean_by_options.end()) {
        LeanOptions options;
        options.bits = recipe.bits;
        options.average_normals = recipe.from_averaged_normals;
        it = lean_by_options.emplace(key, make_lean_textures(source, options)).first;
      }
      MadeTexture texture =
          of_chain(recipe.make == "lean-first" ? it->second.first : it->second.second);
      texture.values["scale"] = it->second.scale;
      made[recipe.sampler] = std::move(texture);
    } else {
      MadeTexture texture;
      texture.base = source;
      made[recipe.sampler] = std::move(texture);
    }
  }
  for (auto& [sampler, texture] : made)
    texture.texel_hash = texel_hash(texture.base, &texture.levels);
  return made;
}

std::vector<TextureBinding> texture_bindings(const TextureSettings& settings,
                                             const std::map<std::string, MadeTexture>& made) {
  std::vector<TextureBinding> bindings;
  for (const TextureRecipe& recipe : settings.recipes) {
    auto it = made.find(recipe.sampler);
    if (it == made.end()) continue;
    TextureBinding binding;
    binding.unit = recipe.unit;
    binding.image = &it->second.base;
    binding.mipmaps = recipe.mipmaps;
    binding.repeat = recipe.repeat;
    binding.bits = recipe.bits;
    binding.srgb = recipe.srgb;
    binding.texel_hash = it->second.texel_hash;
    if (recipe.make != "image") binding.levels = &it->second.levels;
    bindings.push_back(binding);
  }
  return bindings;
}

Result<std::vector<Uniform>> contract_uniforms(const Contract& contract,
                                               const TextureSettings& settings,
                                               const SceneSpec& scene,
                                               const std::map<std::string, MadeTexture>& made,
                                               const PassViews& passes) {
  std::vector<Uniform> out;
  Diagnostics diagnostics;
  const SceneMatrices matrices(scene);
  for (const ContractUniform& u : contract.uniforms) {
    const UniformSource& source = u.source;
    switch (source.kind) {
      case UniformSource::Kind::derived:
        out.push_back({u.name, derived_value(source.path, scene, matrices)});
        break;
      case UniformSource::Kind::constant:
        out.push_back({u.name, value_of(u.type, source.numbers)});
        break;
      case UniformSource::Kind::scene: {
        auto it = scene.values.find(source.path);
        const std::vector<double>* numbers =
            it != scene.values.end() ? &it->second.numbers
                                     : (source.has_default ? &source.numbers : nullptr);
        if (!numbers || numbers->empty()) {
          diagnostics.error({}, 0,
                            "scene '" + scene.id + "' gives no '" + source.path +
                                "' for uniform '" + u.name + "'");
          break;
        }
        out.push_back({u.name, value_of(u.type, *numbers)});
        break;
      }
      case UniformSource::Kind::texture: {
        const TextureRecipe* recipe = settings.find(u.name);
        out.push_back({u.name, recipe ? recipe->unit : 0});
        break;
      }
      case UniformSource::Kind::pass_value: {
        auto it = passes.find(source.texture);
        const PassView view = it != passes.end() ? it->second : PassView{};
        if (source.path == "view") out.push_back({u.name, view.view});
        if (source.path == "projection") out.push_back({u.name, view.projection});
        if (source.path == "view_projection") out.push_back({u.name, view.projection * view.view});
        if (source.path == "eye") out.push_back({u.name, view.eye});
        break;
      }
      case UniformSource::Kind::texture_value: {
        auto texture = made.find(source.texture);
        float value = 1.0f;
        if (texture != made.end()) {
          auto v = texture->second.values.find(source.path);
          if (v != texture->second.values.end()) value = v->second;
        }
        out.push_back({u.name, value});
        break;
      }
    }
  }
  if (diagnostics.has_errors()) return diagnostics;
  return out;
}

namespace {

// A pass camera's point: a scene value (or its uniform's default), the
// scene camera's, or the fixed one.
glm::vec3 point_of(const Contract& contract, const SceneSpec& scene, const std::string& path,
                   glm::vec3 fixed) {
  if (path.empty()) return fixed;
  if (path == "camera.position") return scene.camera.eye;
  if (path == "camera.target") return scene.camera.target;
  glm::vec3 fallback = fixed;
  if (const ContractUniform* u = contract.uniform_from(path);
      u && u->source.has_default && u->source.numbers.size() == 3) {
    const auto& n = u->source.numbers;
    fallback = glm::vec3(static_cast<float>(n[0]), static_cast<float>(n[1]),
                         static_cast<float>(n[2]));
  }
  return scene.vec3_value(path, fallback);
}

}  // namespace

SceneSpec pass_scene(const Contract& contract, const PassSpec& pass, const SceneSpec& scene,
                     int face) {
  SceneSpec out = scene;
  out.width = pass.width;
  out.height = pass.target == "cube" ? pass.width : pass.height;
  out.background = pass.clear_color;
  if (!pass.own_camera) return out;
  const PassCamera& c = pass.camera;
  CameraSpec& camera = out.camera;
  camera.eye = point_of(contract, scene, c.eye_path, c.eye);
  camera.target = point_of(contract, scene, c.target_path, c.target);
  camera.up = c.up;
  camera.fov_degrees = c.fov_degrees;
  camera.ortho_height = c.ortho_height;
  camera.near_plane = c.near_plane;
  camera.far_plane = c.far_plane;
  if (face >= 0 && face < 6) {
    // GL's cube faces: each seen from the centre with these up vectors, so
    // that a direction's texel lands where samplerCube looks it up.
    static const glm::vec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 kUps[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                      {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    camera.target = camera.eye + kAxes[face];
    camera.up = kUps[face];
    camera.fov_degrees = 90.0f;
    camera.ortho_height = 0.0f;
  }
  return out;
}

PassView pass_view(const SceneSpec& scene) {
  return {view_matrix(scene), projection_matrix(scene), scene.camera.eye};
}

PassTarget pass_target(const PassSpec& pass, const TextureSettings& settings) {
  PassTarget target;
  target.name = pass.name;
  target.kind = pass.target == "depth"  ? PassTarget::Kind::depth
                : pass.target == "cube" ? PassTarget::Kind::cube
                                        : PassTarget::Kind::colour;
  target.format = pass.format == "rgba16f"   ? PassTarget::Format::rgba16f
                  : pass.format == "rgba32f" ? PassTarget::Format::rgba32f
                                             : PassTarget::Format::rgba8;
  target.width = pass.width;
  target.height = pass.height;
  for (const TextureRecipe& recipe : settings.recipes) {
    if (recipe.pass == pass.name && recipe.mipmaps) target.mipmaps = true;
  }
  return target;
}

std::vector<TargetSampler> target_samplers(const TextureSettings& settings,
                                           const std::vector<std::string>& drawn) {
  std::vector<TargetSampler> out;
  for (const TextureRecipe& recipe : settings.recipes) {
    if (recipe.pass.empty() ||
        std::find(drawn.begin(), drawn.end(), recipe.pass) == drawn.end()) {
      continue;
    }
    TargetSampler sampler;
    sampler.unit = recipe.unit;
    sampler.target = recipe.pass;
    sampler.filter = recipe.nearest   ? TargetSampler::Filter::nearest
                     : recipe.mipmaps ? TargetSampler::Filter::trilinear
                                      : TargetSampler::Filter::bilinear;
    sampler.repeat = recipe.repeat;
    sampler.compare = recipe.compare;
    out.push_back(sampler);
  }
  return out;
}

const Mesh& fullscreen_triangle() {
  static const Mesh mesh = [] {
    Mesh m;
    const glm::vec3 normal(0.0f, 0.0f, 1.0f);
    m.vertices = {{{-1.0f, -1.0f, 0.0f}, normal, {0.0f, 0.0f}},
                  {{3.0f, -1.0f, 0.0f}, normal, {2.0f, 0.0f}},
                  {{-1.0f, 3.0f, 0.0f}, normal, {0.0f, 2.0f}}};
    m.indices = {0, 1, 2};
    return m;
  }();
  return mesh;
}

std::vector<VertexStream> vertex_streams(const Contract& contract) {
  std::vector<VertexStream> streams;
  for (const ContractAttribute& a : contract.attributes) {
    VertexSemantic semantic = VertexSemantic::position;
    if (a.semantic == "normal") semantic = VertexSemantic::normal;
    if (a.semantic == "uv") semantic = VertexSemantic::uv;
    streams.push_back({a.location, semantic});
  }
  return streams;
}

}  // namespace sg
