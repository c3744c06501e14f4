// The scaffold of a new sheet: where its files go, that each of them loads
// as the format says, and that it writes over nothing. That the scaffold
// grades as a sheet must (the conformance suite) is an end-to-end test.
#include "shadergrade/scaffold.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "shadergrade/files.hpp"
#include "shadergrade/spec.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

class Scaffold : public ::testing::Test {
 protected:
  void SetUp() override {
    course_ = fs::temp_directory_path() /
              ("sg-scaffold-test-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(course_);
  }
  void TearDown() override { fs::remove_all(course_); }

  SheetLayout layout(const std::string& id) {
    auto made = sheet_layout(course_ / "exercises" / id);
    EXPECT_TRUE(made.ok()) << made.diagnostics().to_string();
    return made.value();
  }

  fs::path course_;
};

TEST_F(Scaffold, LaysTheSheetOutAsTheCourseDoes) {
  const SheetLayout l = layout("sheet3");
  EXPECT_EQ(l.id, "sheet3");
  EXPECT_EQ(l.sheet_dir, course_ / "exercises/sheet3");
  EXPECT_EQ(l.reference_dir, course_ / "reference/sheet3");
  EXPECT_EQ(l.student_dir, course_ / "student/sheet3");
  EXPECT_EQ(l.grading_file, course_ / "grading/sheet3.toml");
  EXPECT_EQ(l.alternatives_dir, course_ / "tests/data/alternatives/sheet3");
  // A trailing slash names the same folder.
  auto slash = sheet_layout((course_ / "exercises/sheet3").string() + "/");
  ASSERT_TRUE(slash.ok());
  EXPECT_EQ(slash->sheet_dir, l.sheet_dir);
}

TEST_F(Scaffold, RefusesAFolderOutsideExercisesAndAnIdThatIsNoName) {
  auto elsewhere = sheet_layout(course_ / "sheets/sheet3");
  ASSERT_FALSE(elsewhere.ok());
  EXPECT_NE(elsewhere.diagnostics().to_string().find("exercises/<id>"), std::string::npos);
  auto odd = sheet_layout(course_ / "exercises/sheet 3");
  ASSERT_FALSE(odd.ok());
  EXPECT_NE(odd.diagnostics().to_string().find("cannot be a sheet id"), std::string::npos);
}

TEST_F(Scaffold, EveryFileItWritesLoadsAsTheFormatSays) {
  ScaffoldOptions options;
  options.title = "Blatt 3: \"diffus\" \\ Licht";
  auto written = scaffold_sheet(layout("demo"), options);
  ASSERT_TRUE(written.ok()) << written.diagnostics().to_string();
  EXPECT_EQ(written->size(), 18u);
  for (const fs::path& path : *written) EXPECT_TRUE(fs::is_regular_file(path)) << path;

  auto sheet = load_sheet(course_ / "exercises/demo");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->id, "demo");
  EXPECT_EQ(sheet->title, options.title);
  ASSERT_EQ(sheet->tasks.size(), 1u);
  EXPECT_EQ(sheet->tasks[0].scenes.size(), 2u);
  EXPECT_EQ(sheet->reference_dir, course_ / "reference/demo");
  EXPECT_EQ(sheet->default_student_dir, course_ / "student/demo");

  // Its German texts, each of which translates a text the sheet has.
  EXPECT_TRUE(sheet.diagnostics().empty()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->tasks[0].title_translations.at("de"), "Diffuse Beleuchtung pro Fragment");
  auto mistakes = load_mistakes(sheet->mistakes_file, sheet->textures);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  EXPECT_TRUE(mistakes.diagnostics().empty()) << mistakes.diagnostics().to_string();
  EXPECT_EQ(mistakes->size(), 2u);
  for (const MistakeSpec& m : *mistakes) EXPECT_TRUE(m.hint_translations.count("de")) << m.id;
  auto alternatives = load_alternatives(course_ / "tests/data/alternatives/demo/alternatives.toml");
  ASSERT_TRUE(alternatives.ok()) << alternatives.diagnostics().to_string();
  EXPECT_EQ(alternatives->size(), 1u);

  // The grading file: the public scenes, the hidden one and two generated.
  auto graded = load_sheet(course_ / "grading/demo.toml");
  ASSERT_TRUE(graded.ok()) << graded.diagnostics().to_string();
  EXPECT_TRUE(graded.diagnostics().empty()) << graded.diagnostics().to_string();
  int hidden = 0;
  for (const auto& scene : graded->scenes) hidden += scene.hidden ? 1 : 0;
  EXPECT_EQ(hidden, 3);
  EXPECT_EQ(graded->scenes.size(), 5u);
  // Each mistake is the reference with its one misconception.
  const fs::path mistaken = course_ / "reference/demo/mistakes/diffuse";
  const std::string vert = read_file(course_ / "reference/demo/diffuse.vert").value_or("");
  const std::string wrong_vert =
      read_file(mistaken / "model-matrix-normals/diffuse.vert").value_or("");
  EXPECT_EQ(vert.find("mat3(uModel) * aNormal"), std::string::npos);
  EXPECT_NE(wrong_vert.find("vWorldNormal = mat3(uModel) * aNormal;"), std::string::npos);
  EXPECT_NE(wrong_vert.find("known mistake (normals transformed with the model matrix)"),
            std::string::npos)
      << wrong_vert;
  const std::string wrong_frag =
      read_file(mistaken / "light-vector-reversed/diffuse.frag").value_or("");
  EXPECT_NE(wrong_frag.find("normalize(vWorldPos - uLightPos)"), std::string::npos) << wrong_frag;
  // Shader sources stay ASCII whatever the title is.
  const std::string shader = read_file(course_ / "reference/demo/diffuse.frag").value_or("");
  EXPECT_NE(shader.find("Sheet demo"), std::string::npos);
  EXPECT_EQ(shader.find("Blatt"), std::string::npos);
}

TEST_F(Scaffold, WritesOverNothingAndWritesNothingWhenOneFileIsThere) {
  const SheetLayout l = layout("demo");
  fs::create_directories(l.student_dir);
  std::ofstream(l.student_dir / "diffuse.frag") << "// mine\n";
  auto written = scaffold_sheet(l, {});
  ASSERT_FALSE(written.ok());
  EXPECT_NE(written.diagnostics().to_string().find("diffuse.frag"), std::string::npos);
  EXPECT_FALSE(fs::exists(l.sheet_dir / "sheet.toml"));
  EXPECT_EQ(read_file(l.student_dir / "diffuse.frag").value_or(""), "// mine\n");
}

TEST_F(Scaffold, RefusesATitleOfTwoLines) {
  ScaffoldOptions options;
  options.title = "one\ntwo";
  EXPECT_FALSE(scaffold_sheet(layout("demo"), options).ok());
}

}  // namespace
}  // namespace sg
