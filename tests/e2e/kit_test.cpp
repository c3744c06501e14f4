// `shadergrade kit`: the folder students get has what their check needs and
// no solution, no mistake shader and no hidden scene.
#include <gtest/gtest.h>

#include <fstream>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/spec.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

class Kit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    made_ = new CommandResult(
        run_shadergrade("kit --sheet exercises/sheet1 --out '" + kit().string() + "'"));
  }
  static void TearDownTestSuite() {
    delete made_;
    delete dir_;
  }
  static fs::path kit() { return dir_->path() / "kit"; }
  static TempDir* dir_;
  static CommandResult* made_;
};
TempDir* Kit::dir_ = nullptr;
CommandResult* Kit::made_ = nullptr;

TEST_F(Kit, HoldsWhatAStudentNeeds) {
  ASSERT_EQ(made_->exit_code, 0) << made_->output;
  for (const char* file :
       {"README.md", "Makefile", "CMakeLists.txt", "scripts/setup.sh", "harness/CMakeLists.txt",
        "exercises/sheet1/sheet.toml", "exercises/sheet1/README.md",
        "exercises/sheet1/assets/albedo.png", "student/sheet1/phong.frag",
        "student/sheet1/README.md", "reference/sheet1/mistakes/mistakes.toml",
        "reference/sheet1/images/manifest.json", "reference/sheet1/images/phong/knot.png",
        "reference/sheet1/images/mistakes/phong/not-renormalised/knot.png",
        ".github/workflows/shadergrade.yml", ".gitlab-ci.yml"}) {
    EXPECT_TRUE(fs::is_regular_file(kit() / file)) << file;
  }
}

TEST_F(Kit, HoldsNoSolutionsNoTestsAndNoHiddenScenes) {
  ASSERT_EQ(made_->exit_code, 0) << made_->output;
  for (const char* folder : {"grading", "tests", "bench", ".ci"}) {
    EXPECT_FALSE(fs::exists(kit() / folder)) << folder;
  }
  // Every solution and mistake shader, by content.
  std::vector<std::string> secret;
  for (const auto& e : fs::recursive_directory_iterator(reference1_dir())) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".vert" || ext == ".frag")) {
      secret.push_back(read_file(e.path()).value_or(""));
    }
  }
  ASSERT_GT(secret.size(), 30u);
  auto grading = load_sheet(source_dir() / "grading/sheet1.toml");
  ASSERT_TRUE(grading.ok()) << grading.diagnostics().to_string();
  std::vector<std::string> hidden;
  for (const auto& scene : grading->scenes) {
    if (scene.hidden) hidden.push_back(scene.id);
  }
  ASSERT_GT(hidden.size(), 10u);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kit())) {
    if (!e.is_regular_file()) continue;
    ++files;
    const std::string text = read_file(e.path()).value_or("");
    const auto ext = e.path().extension();
    if (ext == ".vert" || ext == ".frag") {
      EXPECT_EQ(e.path().string().find("/reference/"), std::string::npos) << e.path();
      for (const auto& s : secret) EXPECT_NE(text, s) << e.path() << " is a solution";
    }
    for (const auto& id : hidden) {
      EXPECT_EQ(text.find(id), std::string::npos) << e.path() << " names " << id;
    }
  }
  EXPECT_GT(files, 100);
}

TEST_F(Kit, ChecksAgainstItsBakedImagesAndNamesMistakes) {
  ASSERT_EQ(made_->exit_code, 0) << made_->output;
  TempDir student, out;
  copy_shaders({reference1_dir(), reference1_dir() / "mistakes/phong/not-renormalised"},
               student.path());
  CommandResult r = run_shadergrade("check --sheet '" + (kit() / "exercises/sheet1").string() +
                                    "' --student '" + student.path().string() + "' --out '" +
                                    out.path().string() + "' --images none");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("gouraud    PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("phong      FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("interpolated normal is not renormalised"), std::string::npos)
      << r.output;
}

TEST_F(Kit, ConfiguresWithoutItsTests) {
  ASSERT_EQ(made_->exit_code, 0) << made_->output;
  CommandResult r = run_command("cmake -S '" + kit().string() + "' -B '" +
                                (dir_->path() / "kit-build").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// A kit of another sheet: its check, run in the kit without --sheet, grades
// that sheet, and its README names that sheet's folders.
TEST(KitCommand, OfSheet2ChecksSheet2ByDefault) {
  TempDir dir, student;
  const fs::path kit = dir.path() / "kit";
  CommandResult made = run_shadergrade("kit --sheet exercises/sheet2 --out '" + kit.string() + "'");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  auto readme = read_file(kit / "README.md");
  ASSERT_TRUE(readme.has_value());
  EXPECT_NE(readme->find("exercises/sheet2/README.md"), std::string::npos) << *readme;
  EXPECT_EQ(readme->find("sheet1"), std::string::npos) << *readme;
  EXPECT_TRUE(fs::exists(kit / "reference/sheet2/images/mistakes/lean/moments-8bit/horizon.png"));

  copy_shaders({reference2_dir(), reference2_dir() / "mistakes/lean/bbt-not-subtracted"},
               kit / "student/sheet2");
  CommandResult r =
      run_command("cd '" + kit.string() + "' && '" + SHADERGRADE_BINARY +
                  "' check --images none --out '" + (dir.path() / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Sheet 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("toksvig  PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lean     FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the second moment M itself"), std::string::npos) << r.output;
}

// Sheet 3's kit carries the passes' shaders and the assets they draw, and
// grades a submission with them.
TEST(KitCommand, OfSheet3ChecksSheet3WithItsPasses) {
  TempDir dir;
  const fs::path kit = dir.path() / "kit";
  CommandResult made = run_shadergrade("kit --sheet exercises/sheet3 --out '" + kit.string() + "'");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  for (const char* pass : {"depth.vert", "depth.frag", "sky.vert", "sky.frag", "hdr.vert",
                           "hdr.frag"}) {
    EXPECT_TRUE(fs::exists(kit / "exercises/sheet3/passes" / pass)) << pass;
  }
  EXPECT_TRUE(fs::exists(kit / "exercises/sheet3/assets/courtyard.obj"));
  EXPECT_TRUE(
      fs::exists(kit / "reference/sheet3/images/mistakes/tonemap/not-encoded/bright-sphere.png"));

  const fs::path reference = source_dir() / "reference/sheet3";
  copy_shaders({reference, reference / "mistakes/tonemap/not-encoded"}, kit / "student/sheet3");
  CommandResult r =
      run_command("cd '" + kit.string() + "' && '" + SHADERGRADE_BINARY +
                  "' check --images none --out '" + (dir.path() / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Sheet 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shadowmap   PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("envmap      PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("microfacet  PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tonemap     FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the curve's linear result is written as it is"), std::string::npos)
      << r.output;
}

TEST(KitCommand, RefusesAGradingFileAndAFolderInUse) {
  TempDir dir;
  CommandResult grading = run_shadergrade("kit --sheet grading/sheet1.toml --out '" +
                                          (dir.path() / "k").string() + "'");
  EXPECT_EQ(grading.exit_code, 2);
  EXPECT_NE(grading.output.find("this is a grading file"), std::string::npos) << grading.output;
  EXPECT_FALSE(fs::exists(dir.path() / "k"));
  std::ofstream(dir.path() / "something") << "x";
  CommandResult used = run_shadergrade("kit --out '" + dir.path().string() + "'");
  EXPECT_EQ(used.exit_code, 2);
  EXPECT_NE(used.output.find("not empty"), std::string::npos) << used.output;
}

}  // namespace
}  // namespace sg::e2e
