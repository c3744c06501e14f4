// The [textures] settings of a sheet and of a known mistake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "shadergrade/spec.hpp"

namespace sg {
namespace {

const char* kSheet = R"(
[sheet]
id = "t"
version = "1"

[textures]
normal_map_bits = 16
lean = true

[interface]
attributes = [{ name = "aPosition", type = "vec3", location = 0 }]
uniforms = [{ name = "uModel", type = "mat4" }]
outputs = [{ name = "fragColor", type = "vec4", location = 0 }]

[scene.ball]
mesh = { kind = "sphere" }

[[task]]
id = "lean"
vertex = "lean.vert"
fragment = "lean.frag"
scenes = ["ball"]
)";

TEST(TextureSettings, DefaultsAreSheetOnesAndATableSetsThem) {
  auto plain =
      parse_sheet(std::string(kSheet).replace(std::string(kSheet).find("[textures]"), 43, ""),
                  "sheet.toml", ".");
  ASSERT_TRUE(plain.ok()) << plain.diagnostics().to_string();
  EXPECT_EQ(plain->textures, TextureSettings{});
  EXPECT_EQ(plain->textures.normal_map_bits, 8);
  EXPECT_FALSE(plain->textures.lean);

  auto sheet = parse_sheet(kSheet, "sheet.toml", ".");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->textures.normal_map_bits, 16);
  EXPECT_TRUE(sheet->textures.lean);
  EXPECT_EQ(sheet->textures.lean_bits, 16);
}

TEST(TextureSettings, BadValuesAreErrorsWithTheirLine) {
  std::string text = kSheet;
  text.replace(text.find("normal_map_bits = 16"), 20,
               "normal_map_bits = 12\nlean_srgb = true\nlean_bitz = 8");
  auto sheet = parse_sheet(text, "sheet.toml", ".");
  ASSERT_FALSE(sheet.ok());
  const std::string all = sheet.diagnostics().to_string();
  EXPECT_NE(all.find("sheet.toml:7: error: 'normal_map_bits' in [textures] must be 8 or 16"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("sRGB textures have 8 bits"), std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'lean_bits'"), std::string::npos) << all;
}

TEST(TextureSettings, AMistakeOverridesTheSheetsAndMayNameOtherShaders) {
  const auto dir = std::filesystem::temp_directory_path() / "sg-textures-test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "mistakes.toml";
  std::ofstream(file) << R"(
[[mistake]]
task = "lean"
id = "moments-8bit"
title = "8 bits"
hint = "store 16"
shaders = ".."
textures = { lean_bits = 8 }

[[mistake]]
task = "lean"
id = "in-the-shader"
title = "a shader mistake"
hint = "fix it"

[[mistake]]
task = "lean"
id = "broken"
title = "a broken entry"
hint = "h"
textures = { lean_bits = 9 }
)";
  TextureSettings sheet;
  sheet.lean = true;
  sheet.normal_map_bits = 16;
  auto broken = load_mistakes(file, sheet);
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.diagnostics().to_string().find("must be 8 or 16, not 9"), std::string::npos)
      << broken.diagnostics().to_string();

  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(file) << text.substr(0, text.find("[[mistake]]\ntask = \"lean\"\nid = \"broken\""));
  auto mistakes = load_mistakes(file, sheet);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  ASSERT_EQ(mistakes->size(), 2u);
  const MistakeSpec& eight = (*mistakes)[0];
  ASSERT_TRUE(eight.textures.has_value());
  EXPECT_EQ(eight.textures->lean_bits, 8);
  EXPECT_TRUE(eight.textures->lean);               // kept from the sheet
  EXPECT_EQ(eight.textures->normal_map_bits, 16);  // kept from the sheet
  EXPECT_EQ(eight.dir, dir.lexically_normal().parent_path());
  EXPECT_FALSE((*mistakes)[1].textures.has_value());
  EXPECT_EQ((*mistakes)[1].dir, dir / "lean" / "in-the-shader");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sg
