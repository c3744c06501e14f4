// The contract of a sheet: every uniform with its source, the images and the
// textures made from them, the vertex streams; and what a known mistake may
// change of the textures.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "shadergrade/spec.hpp"
#include "temp_dir.hpp"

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
  EXPECT_TRUE(has_error(d, line_with(text, "\"Sky\""), "reads a render pass's target"));
}

TEST(Contract, AMistakeChangesTheRecipesItNamesAndKeepsTheRest) {
  auto sheet = parse(kSheet);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  const test_support::TempDir temp("sg-contract-test");
  const auto& dir = temp.path();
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


// A sheet with render passes: a shadow map, an environment cube and an HDR
// target under a full-screen task. Its shaders are files in `dir`.
const char* kPassSheet = R"([sheet]
id = "p"
version = "1"

[pass.shadow]
vertex = "depth.vert"
fragment = "depth.frag"
target = "depth"
size = [256, 128]
camera = { eye = "light.position", target = [0, 0, 0], ortho = 4, near = 0.5, far = 12 }

[pass.sky]
vertex = "sky.vert"
fragment = "sky.frag"
target = "cube"
size = 64
camera = { eye = [0, 1, 0] }

[pass.hdr]
vertex = "depth.vert"
fragment = "sky.frag"
format = "rgba16f"
size = [32, 32]
draw = "fullscreen"
clear = [0.5, 0, 0]

[interface]
attributes = [{ name = "p", type = "vec3", location = 0, semantic = "position" }]
outputs = [{ name = "c", type = "vec4", location = 0 }]
uniforms = [
  { name = "L",      type = "vec3", source = "light.position", default = [1, 4, 2] },
  { name = "LightVP", type = "mat4", source = "pass.shadow.view_projection" },
  { name = "SkyEye", type = "vec3", source = "pass.sky.eye" },
  { name = "Shadow", type = "sampler2DShadow", texture = { pass = "shadow" } },
  { name = "Depth",  type = "sampler2D", texture = { pass = "shadow", filter = "nearest" } },
  { name = "Sky",    type = "samplerCube", texture = { pass = "sky", filter = "trilinear" } },
  { name = "Hdr",    type = "sampler2D", texture = { pass = "hdr", wrap = "repeat" } },
]

[scene.ball]
mesh = { kind = "sphere" }

[[task]]
id = "a"
vertex = "a.vert"
fragment = "a.frag"
scenes = ["ball"]
passes = ["shadow", "sky", "hdr"]
draw = "fullscreen"
)";

struct PassSheetDir {
  test_support::TempDir temp{"sg-pass-test"};
  std::filesystem::path dir = temp.path();
  PassSheetDir() {
    for (const char* name : {"depth.vert", "depth.frag", "sky.vert", "sky.frag"})
      temp.write(name, "#version 330 core\nvoid main() {}\n");
  }
  Result<SheetSpec> parse(const std::string& text) const {
    return parse_sheet(text, "sheet.toml", dir);
  }
};

TEST(Contract, PassesAreReadWithTheirTargetsCamerasAndSamplers) {
  PassSheetDir files;
  auto sheet = files.parse(kPassSheet);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  const Contract& c = sheet->contract;
  ASSERT_EQ(c.passes.size(), 3u);
  const PassSpec* shadow = c.find_pass("shadow");
  ASSERT_NE(shadow, nullptr);
  EXPECT_EQ(shadow->target, "depth");
  EXPECT_EQ(shadow->width, 256);
  EXPECT_EQ(shadow->height, 128);
  EXPECT_TRUE(shadow->own_camera);
  EXPECT_EQ(shadow->camera.eye_path, "light.position");
  EXPECT_FLOAT_EQ(shadow->camera.ortho_height, 4.0f);
  EXPECT_EQ(shadow->vertex_file, (files.dir / "depth.vert").lexically_normal());
  const PassSpec* sky = c.find_pass("sky");
  ASSERT_NE(sky, nullptr);
  EXPECT_EQ(sky->target, "cube");
  EXPECT_EQ(sky->width, 64);
  EXPECT_EQ(sky->height, 64);
  EXPECT_EQ(sky->camera.eye, glm::vec3(0, 1, 0));
  const PassSpec* hdr = c.find_pass("hdr");
  ASSERT_NE(hdr, nullptr);
  EXPECT_EQ(hdr->format, "rgba16f");
  EXPECT_TRUE(hdr->fullscreen);
  EXPECT_FALSE(hdr->own_camera);
  EXPECT_EQ(hdr->clear_color, glm::vec3(0.5f, 0, 0));

  const TextureRecipe* compare = sheet->textures.find("Shadow");
  ASSERT_NE(compare, nullptr);
  EXPECT_EQ(compare->pass, "shadow");
  EXPECT_TRUE(compare->compare);
  EXPECT_FALSE(compare->mipmaps);
  EXPECT_FALSE(compare->repeat);
  EXPECT_TRUE(sheet->textures.find("Depth")->nearest);
  EXPECT_FALSE(sheet->textures.find("Depth")->compare);
  EXPECT_TRUE(sheet->textures.find("Sky")->mipmaps);
  EXPECT_TRUE(sheet->textures.find("Hdr")->repeat);
  // Units follow the samplers' order, whatever they read.
  EXPECT_EQ(sheet->textures.find("Hdr")->unit, 3);

  const ContractUniform* vp = c.find_uniform("LightVP");
  ASSERT_NE(vp, nullptr);
  EXPECT_EQ(vp->source.kind, UniformSource::Kind::pass_value);
  EXPECT_EQ(vp->source.texture, "shadow");
  EXPECT_EQ(vp->source.path, "view_projection");

  const TaskSpec& task = sheet->tasks.front();
  EXPECT_EQ(task.passes, (std::vector<std::string>{"shadow", "sky", "hdr"}));
  EXPECT_TRUE(task.fullscreen);
  // The passes are part of what a render depends on.
  EXPECT_NE(c.canonical().find("pass sky"), std::string::npos);
}

TEST(Contract, WhatNamesAPassIsCheckedAtItsLine) {
  PassSheetDir files;
  std::string text = replaced(kPassSheet, R"(texture = { pass = "shadow" } })",
                              R"(texture = { pass = "shadows" } })");
  text = replaced(text, R"({ name = "Sky",    type = "samplerCube", texture = { pass = "sky", filter = "trilinear" } })",
                  R"({ name = "Sky",    type = "samplerCube", texture = { pass = "hdr" } })");
  text = replaced(text, R"(texture = { pass = "shadow", filter = "nearest" } })",
                  R"(texture = { pass = "shadow", filter = "trilinear" } })");
  text = replaced(text, R"(source = "pass.sky.eye")", R"(source = "pass.sky.view")");
  text = replaced(text, R"(type = "mat4", source = "pass.shadow.view_projection")",
                  R"(type = "vec3", source = "pass.shadow.view_projection")");
  text = replaced(text, R"(passes = ["shadow", "sky", "hdr"])", R"(passes = ["shadow", "skys"])");
  text = replaced(text, "size = 64", "size = [64, 32]");
  text = replaced(text, R"(fragment = "sky.frag"
format)", R"(fragment = "missing.frag"
format)");
  text = replaced(text, R"(eye = "light.position")", R"(eye = "light.spot")");
  auto sheet = files.parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "\"shadows\""),
                        "reads pass 'shadows', which no [pass.shadows] declares; did you mean "
                        "'shadow'?"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "name = \"Sky\""),
                        "uniform 'Sky' is a samplerCube, which cannot read the colour target of "
                        "pass 'hdr' (a sampler2D does)"));
  EXPECT_TRUE(has_error(d, line_with(text, "name = \"Depth\""),
                        "a depth target has no mip chain"));
  EXPECT_TRUE(has_error(d, line_with(text, "name = \"SkyEye\""),
                        "takes the view of pass 'sky', a cube with six"));
  EXPECT_TRUE(has_error(d, line_with(text, "pass.shadow.view_projection"),
                        "is declared vec3, but 'pass.shadow.view_projection' is a mat4"));
  EXPECT_TRUE(has_error(d, line_with(text, "[[task]]"),
                        "task 'a' draws pass 'skys', which no [pass.skys] declares; did you "
                        "mean 'sky'?"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "[pass.sky]"), "a cube's faces are square"));
  EXPECT_TRUE(has_error(d, line_with(text, "[pass.hdr]"), "no shader file"));
  EXPECT_TRUE(has_error(d, line_with(text, "[pass.shadow]"),
                        "looks from or at 'light.spot', which no vec3 uniform takes"));
}

TEST(Contract, PassKeysOfTheWrongKindAreErrors) {
  PassSheetDir files;
  std::string text = replaced(kPassSheet, R"(target = "depth")", R"(target = "depth"
format = "rgba8")");
  text = replaced(text, R"(target = "cube")", R"(target = "sphere")");
  text = replaced(text, R"(draw = "fullscreen"
clear)", R"(draw = "quad"
clear)");
  text = replaced(text, R"(camera = { eye = [0, 1, 0] })", R"(camera = { target = [0, 1, 0] })");
  auto sheet = files.parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "[pass.shadow]"), "a depth target has no colour format"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "\"sphere\""),
                        "'target' in [pass.sky] must be colour, depth or cube"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"quad\""), "must be mesh or fullscreen"));
  EXPECT_TRUE(has_error(d, line_with(text, "camera = { target"), "needs 'eye'"));
}

}  // namespace
}  // namespace sg
