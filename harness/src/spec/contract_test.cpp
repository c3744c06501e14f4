// The contract of a sheet: every uniform with its source, the images and the
// textures made from them, the vertex streams; and what a known mistake may
// change of the textures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "shadergrade/spec.hpp"

namespace sg {
namespace {

const char* kSheet = R"([sheet]
id = "t"
version = "1"

[image.normal_map]
height_maps = true
missing = [0.5, 0.5, 1]

[interface]
attributes = [
  { name = "inPos", type = "vec3", location = 3, semantic = "position" },
  { name = "inN",   type = "vec3", location = 0, semantic = "normal" },
]
outputs = [{ name = "outColor", type = "vec4", location = 0 }]
uniforms = [
  { name = "M",      type = "mat4", source = "model_view_projection" },
  { name = "N",      type = "mat3", source = "view_normal_matrix" },
  { name = "Eye",    type = "vec3", source = "camera.position" },
  { name = "Sun",    type = "vec3", source = "light.direction" },
  { name = "Rough",  type = "float", source = "material.roughness", default = 0.5 },
  { name = "Count",  type = "int", source = "samples", default = 4 },
  { name = "Tint",   type = "vec4", value = [1, 0.5, 0.25, 1] },
  { name = "Flip",   type = "bool", value = true },
  { name = "Normals", type = "sampler2D", texture = { image = "normal_map", make = "lean-first", bits = 16 } },
  { name = "Second", type = "sampler2D", texture = { image = "normal_map", make = "lean-second", wrap = "clamp", filter = "bilinear" } },
  { name = "Scale",  type = "float", source = "Normals.scale" },
]

[scene.ball]
mesh = { kind = "sphere" }
light = { direction = [0, 1, 0] }
material = { roughness = 0.3 }

[scene.plain]
mesh = { kind = "cube" }
light = { direction = [1, 0, 0] }
samples = 16

[[task]]
id = "a"
vertex = "a.vert"
fragment = "a.frag"
scenes = ["ball", "plain"]
)";

Result<SheetSpec> parse(const std::string& text) { return parse_sheet(text, "sheet.toml", "."); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The 1-based line of the first occurrence of `fragment`.
int line_with(const std::string& text, const std::string& fragment) {
  const std::size_t at = text.find(fragment);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

bool has_error(const Diagnostics& d, int line, const std::string& fragment) {
  for (const auto& m : d)
    if (m.severity == Severity::error && m.line == line &&
        m.message.find(fragment) != std::string::npos)
      return true;
  return false;
}

TEST(Contract, EveryUniformHasItsSourceAndEverySamplerItsRecipe) {
  auto sheet = parse(kSheet);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  const Contract& c = sheet->contract;
  ASSERT_EQ(c.uniforms.size(), 11u);
  EXPECT_EQ(c.find_uniform("M")->source.kind, UniformSource::Kind::derived);
  EXPECT_EQ(c.find_uniform("Sun")->source.kind, UniformSource::Kind::scene);
  EXPECT_EQ(c.find_uniform("Sun")->source.path, "light.direction");
  EXPECT_TRUE(c.find_uniform("Rough")->source.has_default);
  EXPECT_EQ(c.find_uniform("Tint")->source.kind, UniformSource::Kind::constant);
  EXPECT_EQ(c.find_uniform("Tint")->source.numbers, (std::vector<double>{1, 0.5, 0.25, 1}));
  EXPECT_EQ(c.find_uniform("Scale")->source.kind, UniformSource::Kind::texture_value);
  EXPECT_EQ(c.find_uniform("Scale")->source.texture, "Normals");
  EXPECT_EQ(c.uniform_from("light.direction")->name, "Sun");

  // Units follow the samplers' order; the recipe keeps what it says.
  ASSERT_EQ(sheet->textures.recipes.size(), 2u);
  const TextureRecipe* second = sheet->textures.find("Second");
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(sheet->textures.find("Normals")->unit, 0);
  EXPECT_EQ(second->unit, 1);
  EXPECT_EQ(second->make, "lean-second");
  EXPECT_FALSE(second->repeat);
  EXPECT_FALSE(second->mipmaps);
  EXPECT_EQ(sheet->textures.find("Normals")->bits, 16);

  // Streams at the sheet's locations, and the interface validation checks.
  ASSERT_EQ(c.attributes.size(), 2u);
  EXPECT_EQ(c.attributes[0].location, 3);
  EXPECT_EQ(c.attributes[0].semantic, "position");
  ASSERT_EQ(sheet->interface.uniforms.size(), 11u);
  EXPECT_EQ(sheet->interface.attributes[1].name, "inN");

  // Scene values by path; a default stands in for what a scene leaves out.
  const SceneSpec* ball = sheet->find_scene("ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->values.at("material.roughness").numbers, std::vector<double>{0.3});
  EXPECT_EQ(ball->vec3_value("light.direction", {}), glm::vec3(0, 1, 0));
  EXPECT_EQ(sheet->find_scene("plain")->values.at("samples").numbers, std::vector<double>{16});
  EXPECT_FALSE(sheet->find_scene("plain")->values.count("material.roughness"));
}

TEST(Contract, AUniformWithoutASourceOrWithTheWrongTypeIsAnErrorAtItsLine) {
  std::string text = replaced(kSheet, R"({ name = "Eye",    type = "vec3", source = "camera.position" })",
                              R"({ name = "Eye",    type = "vec3" })");
  text = replaced(text, R"(type = "mat3", source = "view_normal_matrix")",
                  R"(type = "mat4", source = "view_normal_matrix")");
  text = replaced(text, R"(value = [1, 0.5, 0.25, 1])", R"(value = [1, 0.5])");
  text = replaced(text, R"(source = "Normals.scale")", R"(source = "Second.scale", value = 2)");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "\"Eye\""), "uniform 'Eye' has no source"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "\"N\","), "declared mat4, but 'view_normal_matrix' is a mat3"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"Tint\""), "must be 4 finite numbers for its type vec4"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"Scale\""), "more than one source"));
}

TEST(Contract, SceneValuesAreCheckedAgainstTheUniformsThatTakeThem) {
  std::string text = replaced(kSheet, "light = { direction = [0, 1, 0] }",
                              "light = { direction = [0, 1, 0], colour = [1, 1, 1] }");
  text = replaced(text, "material = { roughness = 0.3 }", "material = { roughness = [0.3, 1] }");
  text = replaced(text, "light = { direction = [1, 0, 0] }\n", "");
  text = replaced(text, "samples = 16", "smaples = 16");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "colour"),
                        "unknown key 'light.colour' in scene 'ball': no uniform of the sheet takes it"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "roughness = [0.3, 1]"),
                        "has 2 number(s), but uniform 'Rough' is a float"));
  EXPECT_TRUE(has_error(d, line_with(text, "[scene.plain]"),
                        "scene 'plain' gives no 'light.direction', which uniform 'Sun' takes"));
  EXPECT_TRUE(has_error(d, line_with(text, "smaples"), "did you mean 'samples'?"));
}

TEST(Contract, StreamsAndTexturesAreCheckedWithTheirLines) {
  std::string text = replaced(kSheet, R"(location = 0, semantic = "normal")", R"(location = 3, semantic = "tangent")");
  text = replaced(text, R"(image = "normal_map", make = "lean-first", bits = 16)",
                  R"(image = "normal_mop", make = "lean-first", bits = 12)");
  text = replaced(text, R"({ name = "Tint",   type = "vec4", value = [1, 0.5, 0.25, 1] })",
                  R"({ name = "Sky", type = "samplerCube", texture = { image = "normal_map" } })");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  const int normal_line = line_with(text, "\"inN\"");
  EXPECT_TRUE(has_error(d, normal_line, "reads 'tangent'; the meshes give position, normal or uv"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, normal_line, "takes location 3, which another attribute has"));
  EXPECT_TRUE(has_error(d, line_with(text, "normal_mop"), "'bits' in the texture of uniform 'Normals' must be 8 or 16"));
  EXPECT_TRUE(has_error(d, line_with(text, "normal_mop"), "did you mean 'normal_map'?"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"Sky\""), "needs a render pass"));
}

TEST(Contract, AMistakeChangesTheRecipesItNamesAndKeepsTheRest) {
  auto sheet = parse(kSheet);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  const auto dir = std::filesystem::temp_directory_path() / "sg-contract-test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "mistakes.toml";
  const std::string entries = R"([[mistake]]
task = "a"
id = "moments-8bit"
title = "8 bits"
hint = "store 16"
shaders = ".."
textures = { Normals = { bits = 8, encoding = "srgb" } }

[[mistake]]
task = "a"
id = "in-the-shader"
title = "a shader mistake"
hint = "fix it"
)";
  std::ofstream(file) << entries;
  auto mistakes = load_mistakes(file, sheet->textures);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  ASSERT_EQ(mistakes->size(), 2u);
  const MistakeSpec& eight = (*mistakes)[0];
  ASSERT_TRUE(eight.textures.has_value());
  EXPECT_EQ(eight.textures->find("Normals")->bits, 8);
  EXPECT_TRUE(eight.textures->find("Normals")->srgb);
  EXPECT_EQ(eight.textures->find("Normals")->make, "lean-first");  // kept from the sheet
  EXPECT_EQ(*eight.textures->find("Second"), *sheet->textures.find("Second"));
  EXPECT_FALSE(eight.textures == sheet->textures);
  EXPECT_EQ(eight.dir, dir.lexically_normal().parent_path());
  EXPECT_FALSE((*mistakes)[1].textures.has_value());

  std::ofstream(file) << entries + R"(
[[mistake]]
task = "a"
id = "broken"
title = "a broken entry"
hint = "h"
textures = { Normal = { bits = 9 } }
)";
  auto broken = load_mistakes(file, sheet->textures);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.diagnostics().to_string().find(
                "changes the texture of 'Normal', but the sheet binds no texture to such a "
                "sampler; did you mean 'Normals'?"),
            std::string::npos)
      << broken.diagnostics().to_string();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sg
