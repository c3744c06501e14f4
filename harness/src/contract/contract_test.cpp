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

}  // namespace
}  // namespace sg
