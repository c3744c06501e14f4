// Render passes end to end, on the shadow-mapping test sheet in
// tests/data/sheets/shadows: the sheet's depth pass from the light, the
// task's shaders sampling it through a sampler2DShadow.
#include <gtest/gtest.h>

#include <fstream>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

fs::path shadows_dir() { return source_dir() / "tests/data/sheets/shadows"; }

Grader& shadows_grader() {
  static Grader* grader = make_grader(shadows_dir()).release();
  return *grader;
}

TEST(Passes, TheReferencePassesAndTheShadowlessAndAcneStudentsFail) {
  Grader& grader = shadows_grader();
  const CheckResult reference = grader.check(shadows_dir() / "reference");
  ASSERT_EQ(reference.tasks.size(), 1u);
  EXPECT_EQ(reference.tasks[0].verdict, Verdict::pass) << reference.tasks[0].diagnostics.to_string();
  EXPECT_EQ(reference.tasks[0].scenes_passed(), 2);
  for (const char* wrong : {"unshadowed", "nobias"}) {
    const CheckResult result = grader.check(shadows_dir() / wrong);
    ASSERT_EQ(result.tasks.size(), 1u);
    EXPECT_EQ(result.tasks[0].verdict, Verdict::fail) << wrong;
    EXPECT_EQ(result.tasks[0].scenes_passed(), 0) << wrong;
  }
  // The template compiles and scores nothing.
  const CheckResult blank = grader.check(shadows_dir() / "student");
  EXPECT_EQ(blank.tasks[0].verdict, Verdict::fail) << blank.tasks[0].diagnostics.to_string();
}

TEST(Passes, TheShadowMapOnlyDarkensAndDarkensAPartOfTheFloor) {
  Grader& grader = shadows_grader();
  const SheetSpec& sheet = grader.sheet();
  const TaskSpec& task = sheet.tasks.front();
  for (const SceneSpec& scene : sheet.scenes) {
    auto shadowed = grader.render(task, scene, shadows_dir() / "reference");
    auto unshadowed = grader.render(task, scene, shadows_dir() / "unshadowed");
    ASSERT_TRUE(shadowed.ok()) << shadowed.diagnostics().to_string();
    ASSERT_TRUE(unshadowed.ok()) << unshadowed.diagnostics().to_string();
    int darker = 0, brighter = 0;
    for (int y = 0; y < scene.height; ++y) {
      for (int x = 0; x < scene.width; ++x) {
        const float delta = unshadowed->pixel(x, y)[0] - shadowed->pixel(x, y)[0];
        darker += delta > 0.3f;
        brighter += delta < -1.0f / 255.0f;
      }
    }
    const int pixels = scene.width * scene.height;
    // The box's shadow: a visible patch, not the whole image or none of it.
    EXPECT_GT(darker, pixels / 200) << scene.id;
    EXPECT_LT(darker, pixels / 4) << scene.id;
    EXPECT_EQ(brighter, 0) << scene.id << ": a shadow only takes light away";
  }
}

TEST(Passes, TheCheckCommandGradesThemThroughEitherApi) {
  for (const char* api : {"osmesa", "egl"}) {
    TempDir out;
    const CommandResult result = run_shadergrade(
        "check --sheet " + shadows_dir().string() + " --student " +
        (shadows_dir() / "reference").string() + " --backend " + api + " --out " +
        out.path().string());
    // Only a build without OSMesa (Mesa 25.1 and later have none) excuses
    // an API, as in backends_test.cpp; EGL must grade them everywhere.
    if (std::string(api) == "osmesa" &&
        result.output.find("this build has no OSMesa backend") != std::string::npos) {
      continue;
    }
    EXPECT_EQ(result.exit_code, 0) << api << ":\n" << result.output;
    EXPECT_NE(result.output.find("lit   PASS"), std::string::npos) << result.output;
  }
}

TEST(Passes, APassShaderThatDoesNotBuildIsTheSheetsErrorWithItsFileAndLine) {
  TempDir dir;
  fs::copy(shadows_dir(), dir.path() / "shadows", fs::copy_options::recursive);
  const fs::path broken = dir.path() / "shadows/passes/depth.vert";
  std::ofstream(broken) << "#version 330 core\nlayout(location = 0) in vec3 aPosition;\n"
                           "void main() { gl_Position = vec4(aPosition, 1.0) }\n";
  const CommandResult result = run_shadergrade(
      "check --sheet " + (dir.path() / "shadows").string() + " --student " +
      (dir.path() / "shadows/reference").string() + " --out " + (dir.path() / "out").string());
  EXPECT_NE(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("pass 'shadow' does not build"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("depth.vert:3"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace sg::e2e
