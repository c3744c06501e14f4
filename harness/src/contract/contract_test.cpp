// What a contract binds for a draw, from a sheet parsed from text: no GL.
#include "shadergrade/contract.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <glm/gtc/matrix_transform.hpp>

#include "shadergrade/lean.hpp"

namespace sg {
namespace {

const char* kSheet = R"([sheet]
id = "t"
version = "1"

[image.bumps]
missing = [0.5, 0.5, 1]

[interface]
attributes = [
  { name = "pos", type = "vec3", location = 4, semantic = "position" },
  { name = "st",  type = "vec2", location = 1, semantic = "uv" },
]
outputs = [{ name = "c", type = "vec4", location = 0 }]
uniforms = [
  { name = "World",  type = "mat4", source = "model" },
  { name = "Normal", type = "mat3", source = "normal_matrix" },
  { name = "MVP",    type = "mat4", source = "model_view_projection" },
  { name = "Eye",    type = "vec3", source = "camera.position" },
  { name = "Size",   type = "vec2", source = "viewport" },
  { name = "Light",  type = "vec3", source = "light.position", default = [2, 2, 2] },
  { name = "Power",  type = "float", source = "light.power" },
  { name = "Steps",  type = "int", source = "steps", default = 8 },
  { name = "Tint",   type = "vec4", value = [1, 0.5, 0.25, 1] },
  { name = "On",     type = "bool", value = true },
  { name = "Plain",  type = "sampler2D", texture = { image = "bumps" } },
  { name = "First",  type = "sampler2D", texture = { image = "bumps", make = "lean-first", bits = 16 } },
  { name = "Second", type = "sampler2D", texture = { image = "bumps", make = "lean-second", bits = 16 } },
  { name = "Scale",  type = "float", source = "First.scale" },
]

[scene.s]
mesh = { kind = "sphere" }
model = { rotate = [0, 30, 0], scale = [2, 0.5, 1] }
camera = { eye = [1, 2, 3] }
light = { power = 3.5 }
resolution = [64, 32]

[[task]]
id = "a"
vertex = "a.vert"
fragment = "a.frag"
scenes = ["s"]
)";

SheetSpec sheet() {
  auto parsed = parse_sheet(kSheet, "sheet.toml", ".");
  EXPECT_TRUE(parsed.ok()) << parsed.diagnostics().to_string();
  return parsed.value();
}

const Uniform& find(const std::vector<Uniform>& list, const std::string& name) {
  for (const auto& u : list)
    if (u.name == name) return u;
  throw std::runtime_error("no uniform " + name);
}

// A 4x4 normal map of tilted normals.
Image bumps() {
  Image image(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const glm::vec3 n = glm::normalize(glm::vec3(0.1f * x - 0.15f, 0.2f * y - 0.3f, 1.0f));
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = n[c] * 0.5f + 0.5f;
    }
  return image;
}

TEST(ContractUniforms, EverySourceGivesItsValue) {
  const SheetSpec s = sheet();
  const SceneSpec& scene = *s.find_scene("s");
  const auto made = make_textures(s.textures, {{"bumps", bumps()}});
  auto uniforms = contract_uniforms(s.contract, s.textures, scene, made);
  ASSERT_TRUE(uniforms.ok()) << uniforms.diagnostics().to_string();
  ASSERT_EQ(uniforms->size(), s.contract.uniforms.size());

  const glm::mat4 model = std::get<glm::mat4>(find(*uniforms, "World").value);
  EXPECT_EQ(model, scene.model.matrix());
  // The normal matrix keeps a normal perpendicular to a transformed tangent,
  // which the model matrix itself does not under this scale.
  const glm::mat3 normal = std::get<glm::mat3>(find(*uniforms, "Normal").value);
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  const glm::vec3 tangent(1, -1, 0);
  EXPECT_NEAR(glm::dot(normal * n, glm::mat3(model) * tangent), 0.0f, 1e-5);
  EXPECT_GT(std::abs(glm::dot(glm::mat3(model) * n, glm::mat3(model) * tangent)), 0.5f);
  EXPECT_EQ(std::get<glm::mat4>(find(*uniforms, "MVP").value),
            projection_matrix(scene) * view_matrix(scene) * model);
  EXPECT_EQ(std::get<glm::vec3>(find(*uniforms, "Eye").value), glm::vec3(1, 2, 3));
  EXPECT_EQ(std::get<glm::vec2>(find(*uniforms, "Size").value), glm::vec2(64, 32));

  // Scene values, defaults and constants.
  EXPECT_EQ(std::get<glm::vec3>(find(*uniforms, "Light").value), glm::vec3(2, 2, 2));
  EXPECT_FLOAT_EQ(std::get<float>(find(*uniforms, "Power").value), 3.5f);
  EXPECT_EQ(std::get<int>(find(*uniforms, "Steps").value), 8);
  EXPECT_EQ(std::get<glm::vec4>(find(*uniforms, "Tint").value), glm::vec4(1, 0.5f, 0.25f, 1));
  EXPECT_EQ(std::get<int>(find(*uniforms, "On").value), 1);

  // Samplers take their units in the sheet's order; the scale is the LEAN textures'.
  EXPECT_EQ(std::get<int>(find(*uniforms, "Plain").value), 0);
  EXPECT_EQ(std::get<int>(find(*uniforms, "First").value), 1);
  EXPECT_EQ(std::get<int>(find(*uniforms, "Second").value), 2);
  EXPECT_FLOAT_EQ(std::get<float>(find(*uniforms, "Scale").value),
                  make_lean_textures(bumps(), {}).scale);
}

TEST(ContractTextures, RecipesMakeWhatTheySayAndBindOnTheirUnits) {
  const SheetSpec s = sheet();
  const Image source = bumps();
  const auto made = make_textures(s.textures, {{"bumps", source}});
  ASSERT_EQ(made.size(), 3u);
  EXPECT_EQ(made.at("Plain").base.pixels, source.pixels);
  EXPECT_TRUE(made.at("Plain").levels.empty());  // the backend averages it
  const LeanTextures lean = make_lean_textures(source, {});
  EXPECT_EQ(made.at("First").base.pixels, lean.first[0].pixels);
  EXPECT_EQ(made.at("Second").base.pixels, lean.second[0].pixels);
  EXPECT_EQ(made.at("Second").levels.size(), lean.second.size() - 1);

  const auto bindings = texture_bindings(s.textures, made);
  ASSERT_EQ(bindings.size(), 3u);
  EXPECT_EQ(bindings[0].unit, 0);
  EXPECT_EQ(bindings[0].levels, nullptr);
  EXPECT_EQ(bindings[1].unit, 1);
  EXPECT_EQ(bindings[1].bits, 16);
  EXPECT_EQ(bindings[1].levels, &made.at("First").levels);
  EXPECT_EQ(bindings[2].image, &made.at("Second").base);
}

TEST(ContractStreams, AttributesReadTheirSemanticsAtTheSheetsLocations) {
  const auto streams = vertex_streams(sheet().contract);
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].location, 4);
  EXPECT_EQ(streams[0].semantic, VertexSemantic::position);
  EXPECT_EQ(streams[1].location, 1);
  EXPECT_EQ(streams[1].semantic, VertexSemantic::uv);
}

TEST(ContractUniforms, AValueTheLoaderDidNotCheckIsAnErrorNamingTheUniform) {
  const SheetSpec s = sheet();
  SceneSpec scene = *s.find_scene("s");
  scene.values.erase("light.power");
  auto uniforms = contract_uniforms(s.contract, s.textures, scene, {});
  ASSERT_FALSE(uniforms.ok());
  EXPECT_NE(uniforms.diagnostics().to_string().find("no 'light.power' for uniform 'Power'"),
            std::string::npos)
      << uniforms.diagnostics().to_string();
}


// Where GL's cube map lookup puts direction d on its major axis's face, as
// the specification's table gives it: (s, t) in [0, 1]^2.
glm::vec2 cube_lookup(int face, glm::vec3 d) {
  float sc = 0, tc = 0, ma = 1;
  switch (face) {
    case 0: sc = -d.z; tc = -d.y; ma = d.x; break;
    case 1: sc = d.z;  tc = -d.y; ma = -d.x; break;
    case 2: sc = d.x;  tc = d.z;  ma = d.y; break;
    case 3: sc = d.x;  tc = -d.z; ma = -d.y; break;
    case 4: sc = d.x;  tc = -d.y; ma = d.z; break;
    default: sc = -d.x; tc = -d.y; ma = -d.z; break;
  }
  return {(sc / ma + 1.0f) / 2.0f, (tc / ma + 1.0f) / 2.0f};
}

TEST(ContractPasses, ACubeFaceDrawsEachDirectionWhereSamplerCubeLooksItUp) {
  const SheetSpec s = sheet();
  PassSpec sky;
  sky.name = "sky";
  sky.target = "cube";
  sky.width = sky.height = 64;
  sky.own_camera = true;
  sky.camera.eye = {0.5f, 1.0f, -2.0f};
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < 6; ++face) {
    const SceneSpec view = pass_scene(s.contract, sky, s.scenes.front(), face);
    EXPECT_EQ(view.width, 64);
    EXPECT_EQ(view.height, 64);
    const PassView v = pass_view(view);
    // Off-axis directions, each inside the face's 90-degree frustum.
    for (glm::vec2 off : {glm::vec2(0.3f, -0.6f), glm::vec2(-0.8f, 0.1f), glm::vec2(0.5f, 0.5f)}) {
      glm::vec3 d = axes[face];
      const int a = face / 2, b = (a + 1) % 3, c = (a + 2) % 3;
      d[b] = off.x;
      d[c] = off.y;
      const glm::vec4 clip = v.projection * v.view * glm::vec4(sky.camera.eye + d, 1.0f);
      // The window position of the texel the face's pixel lands in, row 0
      // at the bottom as GL's texture rows are.
      const glm::vec2 window = (glm::vec2(clip) / clip.w + 1.0f) / 2.0f;
      const glm::vec2 expected = cube_lookup(face, d);
      EXPECT_NEAR(window.x, expected.x, 1e-5) << "face " << face;
      EXPECT_NEAR(window.y, expected.y, 1e-5) << "face " << face;
    }
  }
}

TEST(ContractPasses, APassLooksFromASceneValueOrItsDefaultAndGivesItsMatrices) {
  SheetSpec s = sheet();
  PassSpec shadow;
  shadow.name = "shadow";
  shadow.target = "depth";
  shadow.width = 256;
  shadow.height = 128;
  shadow.own_camera = true;
  shadow.camera.eye_path = "light.position";
  shadow.camera.target = {0, 0, 0};
  shadow.camera.ortho_height = 4.0f;
  shadow.camera.near_plane = 1.0f;
  shadow.camera.far_plane = 9.0f;
  const SceneSpec& scene = s.scenes.front();
  // The scene gives no light.position: the uniform's default [2, 2, 2].
  SceneSpec view = pass_scene(s.contract, shadow, scene);
  EXPECT_EQ(view.camera.eye, glm::vec3(2, 2, 2));
  EXPECT_EQ(view.width, 256);
  EXPECT_EQ(view.height, 128);
  SceneSpec lit = scene;
  lit.set_value("light.position", {0, 5, 0.001f});
  view = pass_scene(s.contract, shadow, lit);
  EXPECT_EQ(view.camera.eye, glm::vec3(0, 5, 0.001f));
  // Orthographic, 4 high and (at 2:1) 8 wide, depth from near to far.
  const PassView v = pass_view(view);
  EXPECT_EQ(v.projection, glm::ortho(-4.0f, 4.0f, -2.0f, 2.0f, 1.0f, 9.0f));
  EXPECT_EQ(v.eye, glm::vec3(0, 5, 0.001f));

  // A pass without a camera of its own sees the scene's, at its target's size.
  PassSpec post;
  post.name = "post";
  post.width = post.height = 32;
  post.clear_color = {0.5f, 0, 0};
  view = pass_scene(s.contract, post, scene);
  EXPECT_EQ(view.camera.eye, scene.camera.eye);
  EXPECT_EQ(view.width, 32);
  EXPECT_EQ(view.background, glm::vec3(0.5f, 0, 0));
}

TEST(ContractPasses, PassValuesAndTargetSamplersComeFromTheDrawnPasses) {
  SheetSpec s = sheet();
  ContractUniform vp{"LightVP", "mat4", 0, {}};
  vp.source.kind = UniformSource::Kind::pass_value;
  vp.source.texture = "shadow";
  vp.source.path = "view_projection";
  ContractUniform eye{"SkyEye", "vec3", 0, {}};
  eye.source.kind = UniformSource::Kind::pass_value;
  eye.source.texture = "sky";
  eye.source.path = "eye";
  ContractUniform sampler{"Shadow", "sampler2DShadow", 0, {}};
  sampler.source.kind = UniformSource::Kind::texture;
  sampler.source.texture = "Shadow";
  s.contract.uniforms.push_back(vp);
  s.contract.uniforms.push_back(eye);
  s.contract.uniforms.push_back(sampler);
  TextureRecipe depth;
  depth.sampler = "Shadow";
  depth.unit = 3;
  depth.pass = "shadow";
  depth.compare = true;
  depth.mipmaps = false;
  TextureRecipe sky;
  sky.sampler = "Sky";
  sky.unit = 4;
  sky.pass = "sky";
  sky.mipmaps = true;
  s.textures.recipes.push_back(depth);
  s.textures.recipes.push_back(sky);

  PassViews views;
  views["shadow"].view = glm::translate(glm::mat4(1.0f), {0, 0, -5});
  views["shadow"].projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 9.0f);
  auto uniforms = contract_uniforms(s.contract, s.textures, s.scenes.front(), {}, views);
  ASSERT_TRUE(uniforms.ok()) << uniforms.diagnostics().to_string();
  EXPECT_EQ(std::get<glm::mat4>(find(*uniforms, "LightVP").value),
            views["shadow"].projection * views["shadow"].view);
  // A pass this render does not draw gives zeros.
  EXPECT_EQ(std::get<glm::vec3>(find(*uniforms, "SkyEye").value), glm::vec3(0.0f));
  EXPECT_EQ(std::get<int>(find(*uniforms, "Shadow").value), 3);

  // Only the drawn passes' samplers, none of the image textures.
  const auto samplers = target_samplers(s.textures, {"shadow"});
  ASSERT_EQ(samplers.size(), 1u);
  EXPECT_EQ(samplers[0].unit, 3);
  EXPECT_EQ(samplers[0].target, "shadow");
  EXPECT_TRUE(samplers[0].compare);
  EXPECT_EQ(samplers[0].filter, TargetSampler::Filter::bilinear);
  EXPECT_EQ(target_samplers(s.textures, {"shadow", "sky"}).size(), 2u);
  EXPECT_TRUE(texture_bindings(s.textures, make_textures(s.textures, {{"bumps", bumps()}})).size() ==
              3u);

  PassSpec cube;
  cube.name = "sky";
  cube.target = "cube";
  cube.width = 16;
  const PassTarget target = pass_target(cube, s.textures);
  EXPECT_EQ(target.kind, PassTarget::Kind::cube);
  EXPECT_TRUE(target.mipmaps);  // a sampler reads it trilinearly
  PassSpec shadow;
  shadow.name = "shadow";
  shadow.target = "depth";
  EXPECT_FALSE(pass_target(shadow, s.textures).mipmaps);
  EXPECT_EQ(pass_target(shadow, s.textures).kind, PassTarget::Kind::depth);
}

TEST(ContractPasses, TheFullScreenTriangleCoversClipSpaceWithUvZeroToOne) {
  const Mesh& m = fullscreen_triangle();
  ASSERT_EQ(m.indices.size(), 3u);
  // Its corners (-1,-1), (3,-1), (-1,3) hold the square [-1,1]^2, where uv
  // is (x + 1) / 2, (y + 1) / 2.
  for (const Vertex& v : m.vertices) {
    EXPECT_FLOAT_EQ(v.uv.x, (v.position.x + 1.0f) / 2.0f);
    EXPECT_FLOAT_EQ(v.uv.y, (v.position.y + 1.0f) / 2.0f);
  }
  EXPECT_EQ(m.vertices[1].position, glm::vec3(3, -1, 0));
  EXPECT_EQ(m.vertices[2].position, glm::vec3(-1, 3, 0));
}

}  // namespace
}  // namespace sg
