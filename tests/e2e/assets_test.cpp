// The asset commands (normalmap, lean, bake with two meshes) on real files:
// what they write, and a clear message with exit code 2 for every bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/texture.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

const std::string kHeight = "exercises/sheet1/assets/bumps-height.png";
const std::string kKnot = "exercises/sheet1/assets/knot.obj";

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(NormalMapCommand, DefaultsWriteTheSheetsNormalMap) {
  TempDir dir;
  const fs::path out = dir.path() / "n.png";
  const CommandResult r = run_shadergrade("normalmap " + kHeight + " -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto written = read_image(out);
  auto height = read_image(source_dir() / kHeight);
  ASSERT_TRUE(written && height);
  const Image expected = normal_map_from_height(height_from_image(*height), 2.5f);
  ASSERT_EQ(written->pixels.size(), expected.pixels.size());
  for (std::size_t i = 0; i < expected.pixels.size(); ++i)
    ASSERT_EQ(written->pixels[i], expected.pixels[i]) << i;
}

TEST(NormalMapCommand, SixteenBitsAndOptions) {
  TempDir dir;
  const fs::path out = dir.path() / "n16.png";
  const CommandResult r =
      run_shadergrade("normalmap " + kHeight + " -o " + quoted(out) +
                      " --bits 16 --filter scharr --strength 4 --level 1 --sharpen 1 "
                      "--convention directx --edges clamp --invert-red --invert-height");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = read_file(out).value_or("");
  // The IHDR's bit depth.
  ASSERT_GT(bytes.size(), 25u);
  EXPECT_EQ(static_cast<int>(static_cast<unsigned char>(bytes[24])), 16);
}

TEST(NormalMapCommand, ToObjectAndBackOnTheKnot) {
  TempDir dir;
  const fs::path n = dir.path() / "n.png", object = dir.path() / "o.png",
                 back = dir.path() / "t.png";
  ASSERT_EQ(run_shadergrade("normalmap " + kHeight + " -o " + quoted(n)).exit_code, 0);
  CommandResult r =
      run_shadergrade("normalmap " + quoted(n) + " --to-object " + kKnot + " -o " + quoted(object));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_shadergrade("normalmap " + quoted(object) + " --to-tangent " + kKnot + " -o " +
                      quoted(back));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto a = read_image(n);
  auto b = read_image(back);
  ASSERT_TRUE(a && b);
  float worst = 0.0f;
  for (std::size_t i = 0; i < a->pixels.size(); ++i)
    worst = std::max(worst, std::fabs(a->pixels[i] - b->pixels[i]));
  EXPECT_LE(worst, 2.0f / 255.0f + 1e-6f);
}

TEST(LeanCommand, WritesEveryLevelAndItsDescription) {
  TempDir dir;
  const fs::path n = dir.path() / "n.png";
  ASSERT_EQ(run_shadergrade("normalmap " + kHeight + " -o " + quoted(n)).exit_code, 0);
  const CommandResult r =
      run_shadergrade("lean " + quoted(n) + " -o " + quoted(dir.path() / "l/b"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto info = nlohmann::json::parse(read_file(dir.path() / "l/b.json").value_or("{}"));
  ASSERT_TRUE(info.contains("scale"));
  EXPECT_GT(info["scale"].get<double>(), 0.0);
  ASSERT_EQ(info["levels"].size(), 9u);  // 256 down to 1
  EXPECT_EQ(info["levels"][0]["first"], "b-first.png");
  EXPECT_EQ(info["levels"][3]["second"], "b-second.mip3.png");
  EXPECT_EQ(info["levels"][8]["width"], 1);
  for (const auto& level : info["levels"]) {
    for (const char* which : {"first", "second"}) {
      auto image = read_image(dir.path() / "l" / level[which].get<std::string>());
      ASSERT_TRUE(image) << level[which];
      EXPECT_EQ(image->width, level["width"].get<int>());
    }
  }
  EXPECT_NE(info["packing"]["second"].get<std::string>().find("Bx By / (2 s^2) + 0.5"),
            std::string::npos);
}

TEST(LeanCommand, TheMistakesWarn) {
  TempDir dir;
  const fs::path n = dir.path() / "n.png";
  ASSERT_EQ(run_shadergrade("normalmap " + kHeight + " -o " + quoted(n)).exit_code, 0);
  const CommandResult r = run_shadergrade("lean " + quoted(n) + " -o " + quoted(dir.path() / "b") +
                                          " --bits 8 --average-normals");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(occurrences(r.output, "wrong on purpose"), 2) << r.output;
}

TEST(BakeCommand, AMeshBakedOntoItselfIsFlat) {
  TempDir dir;
  const fs::path out = dir.path() / "knot-n.png";
  const CommandResult r =
      run_shadergrade("bake " + kKnot + " " + kKnot + " -o " + quoted(out) + " --size 128");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" 0 without a hit"), std::string::npos) << r.output;
  auto map = read_image(out);
  ASSERT_TRUE(map);
  ASSERT_EQ(map->width, 128);
  for (std::size_t i = 0; i < map->pixels.size(); i += 3) {
    ASSERT_NEAR(map->pixels[i], 0.5f, 1.01f / 255) << i / 3;
    ASSERT_NEAR(map->pixels[i + 1], 0.5f, 1.01f / 255) << i / 3;
    ASSERT_GE(map->pixels[i + 2], 254.0f / 255) << i / 3;
  }
}

// Every bad input: exit code 2 and a message that names the file.
TEST(AssetCommands, BadInputsAreNamedWithExitCodeTwo) {
  TempDir dir;
  const fs::path text = dir.path() / "notes.png";
  std::ofstream(text) << "not an image\n";
  const fs::path no_uv = dir.path() / "no-uv.obj";
  std::ofstream(no_uv) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const fs::path missing = dir.path() / "missing.png";
  const fs::path n = dir.path() / "n.png";
  ASSERT_EQ(run_shadergrade("normalmap " + kHeight + " -o " + quoted(n)).exit_code, 0);
  const fs::path out = dir.path() / "out.png";
  struct Case {
    std::string arguments;
    std::string named;
  };
  const std::vector<Case> cases = {
      {"normalmap " + quoted(missing) + " -o " + quoted(out), missing.string()},
      {"normalmap " + quoted(text) + " -o " + quoted(out), text.string()},
      {"lean " + quoted(missing) + " -o " + quoted(dir.path() / "x"), missing.string()},
      {"lean " + quoted(text) + " -o " + quoted(dir.path() / "x"), text.string()},
      // A height map is not a normal map.
      {"lean " + kHeight + " -o " + quoted(dir.path() / "x"), kHeight},
      {"normalmap " + kHeight + " --to-object " + kKnot + " -o " + quoted(out), kHeight},
      {"normalmap " + quoted(n) + " --to-object " + quoted(no_uv) + " -o " + quoted(out),
       no_uv.string()},
      {"normalmap " + quoted(n) + " --to-tangent " + quoted(dir.path() / "none.obj") + " -o " +
           quoted(out),
       (dir.path() / "none.obj").string()},
      {"bake " + kKnot + " " + quoted(no_uv) + " -o " + quoted(out), no_uv.string()},
      {"bake " + quoted(dir.path() / "none.obj") + " " + kKnot + " -o " + quoted(out),
       (dir.path() / "none.obj").string()},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_shadergrade(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.named), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << c.arguments << "\n" << r.output;
  }
  // Usage errors are exit code 2 as well.
  for (const std::string& arguments : std::vector<std::string>{
           "normalmap " + kHeight, "normalmap " + kHeight + " -o x.png --bits 12",
           "normalmap " + kHeight + " -o x.png --filter roberts",
           "lean " + quoted(n) + " -o x --bits 4", "bake " + kKnot + " -o x.png",
           std::string("bake --size 64")}) {
    EXPECT_EQ(run_shadergrade(arguments).exit_code, 2) << arguments;
  }
}

}  // namespace
}  // namespace sg::e2e
