#include "shadergrade/spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "temp_dir.hpp"

namespace sg {
namespace {

const char* kMinimal = R"(
[sheet]
id = "t"
version = "1"

[interface]
attributes = [{ name = "aPosition", type = "vec3", location = 0, semantic = "position" }]
uniforms = [{ name = "uModel", type = "mat4", source = "model" }, { name = "uKd", type = "vec3", source = "material.kd" }, { name = "uShininess", type = "float", source = "material.shininess" }]
outputs = [{ name = "fragColor", type = "vec4", location = 0 }]

[tolerance]
max_error_share = 0.002

[scene.ball]
mesh = { kind = "sphere", segments = 16, rings = 8 }
material = { kd = [1, 0, 0], shininess = 64 }
resolution = [256, 128]

[[task]]
id = "phong"
vertex = "phong.vert"
fragment = "phong.frag"
scenes = ["ball"]
points = 5
tolerance = { max_mean_error = 0.01 }
)";

Result<SheetSpec> parse(const std::string& text) { return parse_sheet(text, "sheet.toml", "."); }

bool has_message(const Diagnostics& d, int line, const std::string& fragment) {
  for (const auto& m : d)
    if (m.line == line && m.message.find(fragment) != std::string::npos && m.file == "sheet.toml")
      return true;
  return false;
}

TEST(Spec, ParsesAMinimalSheet) {
  auto sheet = parse(kMinimal);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  ASSERT_EQ(sheet->tasks.size(), 1u);
  const TaskSpec& task = sheet->tasks[0];
  EXPECT_EQ(task.points, 5.0);
  EXPECT_DOUBLE_EQ(task.tolerance.max_error_share, 0.002);  // sheet default
  EXPECT_DOUBLE_EQ(task.tolerance.max_mean_error, 0.01);    // task override
  const SceneSpec* ball = sheet->find_scene("ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->mesh.segments, 16);
  EXPECT_EQ(ball->width, 256);
  EXPECT_EQ(ball->height, 128);
  EXPECT_FLOAT_EQ(ball->vec3_value("material.kd", {}).x, 1.0f);
  EXPECT_FLOAT_EQ(ball->vec3_value("material.shininess", {}).x, 64.0f);
  EXPECT_EQ(sheet->interface.attributes[0].location, 0);
}

TEST(Spec, UnknownKeyIsReportedWithLineAndSuggestion) {
  std::string text = kMinimal;
  text.replace(text.find("scenes = [\"ball\"]"), 17, "scnee = [\"ball\"]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  // line 23 is the misspelt key; the missing 'scenes' is reported at the task.
  EXPECT_TRUE(has_message(sheet.diagnostics(), 23, "unknown key 'scnee'"))
      << sheet.diagnostics().to_string();
  EXPECT_TRUE(has_message(sheet.diagnostics(), 23, "did you mean 'scenes'"));
  EXPECT_TRUE(has_message(sheet.diagnostics(), 19, "needs 'scenes'"));
}

TEST(Spec, WrongTypesAndRangesAreReported) {
  std::string text = kMinimal;
  text.replace(text.find("shininess = 64"), 14, "shininess = \"high\"");
  text.replace(text.find("[256, 128]"), 10, "[256]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(
      has_message(sheet.diagnostics(), 16, "'material.shininess' in scene 'ball' must be a number"))
      << sheet.diagnostics().to_string();
  EXPECT_TRUE(has_message(sheet.diagnostics(), 17, "'resolution'"));
}

// NaN and infinity are valid TOML; neither is a value any key may take.
TEST(Spec, NanAndInfinityAreRejected) {
  std::string text = kMinimal;
  text.replace(text.find("max_error_share = 0.002"), 23,
               "max_error_share = nan\nmask_radius = nan");
  text.replace(text.find("kd = [1, 0, 0]"), 14, "kd = [1, inf, 0]");
  text.replace(text.find("shininess = 64"), 14, "shininess = -nan");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_message(d, 12, "'max_error_share' in [tolerance] is nan")) << d.to_string();
  EXPECT_TRUE(has_message(d, 13, "'mask_radius' in [tolerance] is nan")) << d.to_string();
  EXPECT_TRUE(has_message(d, 17, "'material.kd' in scene 'ball' must be a number"))
      << d.to_string();
  EXPECT_TRUE(has_message(d, 17, "'material.shininess' in scene 'ball' must be a number"))
      << d.to_string();
}

TEST(Spec, AVectorBeyondTheRangeOfAFloatIsRejected) {
  std::string text = kMinimal;
  text.replace(text.find("kd = [1, 0, 0]"), 14, "kd = [1e39, 0, 0]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_message(sheet.diagnostics(), 16, "'material.kd' in scene 'ball' must be a number"))
      << sheet.diagnostics().to_string();
}

TEST(Spec, AResolutionOfHugeOrFractionalFloatsIsRejected) {
  for (const char* resolution : {"[1e300, 128]", "[256, -1e300]", "[256.5, 128]", "[nan, 128]"}) {
    std::string text = kMinimal;
    text.replace(text.find("[256, 128]"), 10, resolution);
    auto sheet = parse(text);
    ASSERT_FALSE(sheet.ok()) << resolution;
    EXPECT_TRUE(has_message(sheet.diagnostics(), 17, "'resolution' in scene 'ball' must be"))
        << resolution << ": " << sheet.diagnostics().to_string();
  }
  std::string text = kMinimal;
  text.replace(text.find("[256, 128]"), 10, "[256.0, 128]");
  auto sheet = parse(text);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->find_scene("ball")->width, 256);
}

TEST(Spec, UndefinedSceneGetsASuggestion) {
  std::string text = kMinimal;
  text.replace(text.find("[\"ball\"]"), 8, "[\"bal\"]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_message(sheet.diagnostics(), 19,
                          "scene 'bal', which is not defined; did you mean 'ball'"))
      << sheet.diagnostics().to_string();
}

TEST(Spec, SyntaxErrorHasLineAndColumn) {
  auto sheet = parse("[sheet]\nid = \"x\nversion = 1\n");
  ASSERT_FALSE(sheet.ok());
  ASSERT_FALSE(sheet.diagnostics().empty());
  EXPECT_EQ(sheet.diagnostics().items()[0].line, 2);
  EXPECT_EQ(sheet.diagnostics().items()[0].file, "sheet.toml");
}

TEST(Spec, MissingAssetIsAnError) {
  std::string text = kMinimal;
  text.replace(text.find("resolution"), 0, "albedo_map = { file = \"nope.png\" }\n");
  auto undeclared = parse(text);
  ASSERT_FALSE(undeclared.ok());
  EXPECT_TRUE(has_message(undeclared.diagnostics(), 17, "declared by the sheet as [image.albedo_map]"))
      << undeclared.diagnostics().to_string();
  text += "\n[image.albedo_map]\nmissing = [1, 1, 1]\n";
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_message(sheet.diagnostics(), 17, "texture './nope.png' does not exist"))
      << sheet.diagnostics().to_string();
}

TEST(Spec, DuplicateTaskIds) {
  std::string text = kMinimal;
  text += "\n[[task]]\nid = \"phong\"\nvertex = \"a\"\nfragment = \"b\"\nscenes = [\"ball\"]\n";
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_message(sheet.diagnostics(), 27, "used twice"))
      << sheet.diagnostics().to_string();
}

TEST(Spec, MissingFileSaysSo) {
  auto sheet = load_sheet("/nonexistent/sheet");
  ASSERT_FALSE(sheet.ok());
  EXPECT_NE(sheet.diagnostics().to_string().find("/nonexistent/sheet/sheet.toml"),
            std::string::npos);
}

TEST(Spec, TheCourseSheetLoads) {
  auto sheet = load_sheet(std::string(SHADERGRADE_SOURCE_DIR) + "/exercises/sheet1");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->tasks.size(), 4u);
  for (const auto& task : sheet->tasks) EXPECT_GE(task.scenes.size(), 3u) << task.id;
}

TEST(Transform, ScaleThenRotateThenTranslate) {
  TransformSpec t;
  t.scale = {2, 1, 1};
  t.rotate_degrees = {0, 90, 0};
  t.translate = {0, 0, 5};
  glm::vec4 p = t.matrix() * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 0.0f, 1e-5);
  EXPECT_NEAR(p.z, 5.0f - 2.0f, 1e-5);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(Mistakes, TheCourseCatalogueLoadsAndEveryEntryHasShaders) {
  auto mistakes = load_mistakes(std::string(SHADERGRADE_SOURCE_DIR) +
                                "/reference/sheet1/mistakes/mistakes.toml");
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  std::map<std::string, int> per_task;
  for (const auto& m : *mistakes) ++per_task[m.task];
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_GE(per_task[task], 3) << task;
  }
}

TEST(Mistakes, TheirTranslationsLieBesideTheCatalogue) {
  const test_support::TempDir temp("sg-translations-test");
  const auto& dir = temp.path();
  const auto file = dir / "mistakes.toml";
  std::ofstream(file) << R"([[mistake]]
task = "phong"
id = "ambient-missing"
title = "ambient term missing"
hint = "add the ambient term"

[[mistake]]
task = "phong"
id = "blinn"
title = "Blinn half vector"
title_de = "Blinns Halbvektor"
hint = "use (R·V)^n"
)";
  std::ofstream(dir / "mistakes.de.toml") << R"([mistake.phong.ambient-missing]
title = "Ambient-Anteil fehlt"
hint = "Addiere den Ambient-Anteil."

[mistake.phong.ambient-mising]
title = "vertippt"
)";
  // Not a translation: the code is not two letters.
  std::ofstream(dir / "mistakes.old.toml") << "this is not even TOML";
  auto mistakes = load_mistakes(file);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  ASSERT_EQ(mistakes->size(), 2u);
  const MistakeSpec& ambient = (*mistakes)[0];
  EXPECT_EQ(in_language(ambient.title, ambient.title_translations, "de"), "Ambient-Anteil fehlt");
  EXPECT_EQ(in_language(ambient.hint, ambient.hint_translations, "de"), "Addiere den Ambient-Anteil.");
  EXPECT_EQ(in_language(ambient.title, ambient.title_translations, "en"), "ambient term missing");
  // The older inline form still counts; an untranslated hint reads in English.
  const MistakeSpec& blinn = (*mistakes)[1];
  EXPECT_EQ(in_language(blinn.title, blinn.title_translations, "de"), "Blinns Halbvektor");
  EXPECT_EQ(in_language(blinn.hint, blinn.hint_translations, "de"), "use (R·V)^n");
  // A translation of a text that does not exist is a warning at its line,
  // with the likely one; the catalogue still loads.
  const std::string all = mistakes.diagnostics().to_string();
  EXPECT_NE(all.find("mistakes.de.toml:6: warning: 'mistake.phong.ambient-mising.title' "
                     "translates no text of"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("did you mean 'mistake.phong.ambient-missing.title'?"), std::string::npos)
      << all;
  EXPECT_EQ(all.find("mistakes.old.toml"), std::string::npos) << all;
}

TEST(Sheets, TaskTitlesAndSceneDescriptionsHaveTranslations) {
  const std::string source = SHADERGRADE_SOURCE_DIR;
  auto sheet = load_sheet(source + "/exercises/sheet1");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_FALSE(sheet.diagnostics().has_errors());
  EXPECT_TRUE(sheet.diagnostics().empty()) << sheet.diagnostics().to_string();
  EXPECT_EQ(in_language(sheet->title, sheet->title_translations, "de"),
            "Blatt 1: lokale Beleuchtung");
  for (const TaskSpec& task : sheet->tasks) {
    EXPECT_TRUE(task.title_translations.count("de")) << task.id;
  }
  for (const SceneSpec& scene : sheet->scenes) {
    EXPECT_TRUE(scene.description_translations.count("de")) << scene.id;
  }
  // A grading file's hidden scenes have theirs beside the grading file.
  auto graded = load_sheet(source + "/grading/sheet1.toml");
  ASSERT_TRUE(graded.ok()) << graded.diagnostics().to_string();
  EXPECT_TRUE(graded.diagnostics().empty()) << graded.diagnostics().to_string();
  int hidden_translated = 0;
  for (const SceneSpec& scene : graded->scenes) {
    if (scene.hidden && scene.description_translations.count("de")) ++hidden_translated;
    if (!scene.hidden) {
      EXPECT_TRUE(scene.description_translations.count("de")) << scene.id;
    }
  }
  EXPECT_GT(hidden_translated, 0);
}

TEST(Mistakes, ASignatureMustBeOneTheHarnessKnows) {
  const test_support::TempDir temp("sg-signature-test");
  const auto& dir = temp.path();
  const auto file = dir / "mistakes.toml";
  std::ofstream(file) << R"([[mistake]]
task = "phong"
id = "attenuated"
title = "attenuated"
hint = "no falloff"
signature = "light-distance-falloff"

[[mistake]]
task = "phong"
id = "fog"
title = "fog"
hint = "no fog"
signature = "fog-with-depth"
)";
  auto bad = load_mistakes(file);
  ASSERT_FALSE(bad.ok());
  const std::string all = bad.diagnostics().to_string();
  EXPECT_NE(all.find("mistakes.toml:13: error: 'signature' of mistake 'fog' must be "
                     "\"light-distance-falloff\" or \"light-gain\""),
            std::string::npos)
      << all;
  std::ofstream(file, std::ios::trunc) << R"([[mistake]]
task = "phong"
id = "attenuated"
title = "attenuated"
hint = "no falloff"
signature = "light-distance-falloff"
)";
  auto good = load_mistakes(file);
  ASSERT_TRUE(good.ok()) << good.diagnostics().to_string();
  EXPECT_EQ(good->front().signature, kLightDistanceFalloff);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// The line of the n-th line of `extra` when appended to kMinimal.
int line_after_minimal(int n) {
  const std::string minimal = kMinimal;
  return static_cast<int>(std::count(minimal.begin(), minimal.end(), '\n')) + n;
}

TEST(Spec, SubmissionRulesDefaultToAWarning) {
  auto sheet = parse(kMinimal);
  ASSERT_TRUE(sheet.ok());
  for (const HabitRule* rule : {&sheet->submission.bom, &sheet->submission.line_endings,
                                &sheet->submission.file_name, &sheet->submission.folder}) {
    EXPECT_EQ(rule->policy, HabitPolicy::warn);
  }
}

TEST(Spec, SubmissionRulesAreRead) {
  auto sheet = parse(std::string(kMinimal) +
                     "[submission]\nbom = \"deduct\"\nbom_deduction = 1.5\n"
                     "line_endings = \"accept\"\nfile_names = \"refuse\"\nfolders = \"warn\"\n");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->submission.bom.policy, HabitPolicy::deduct);
  EXPECT_DOUBLE_EQ(sheet->submission.bom.deduction, 1.5);
  EXPECT_EQ(sheet->submission.line_endings.policy, HabitPolicy::accept);
  EXPECT_EQ(sheet->submission.file_name.policy, HabitPolicy::refuse);
  EXPECT_EQ(sheet->submission.folder.policy, HabitPolicy::warn);
  EXPECT_NE(sheet->submission.canonical(), SubmissionRules().canonical());
}

TEST(Spec, MalformedSubmissionRulesAreReportedAtTheirLines) {
  auto sheet = parse(std::string(kMinimal) +
                     "[submission]\n"             // 1
                     "bom = \"deduckt\"\n"         // 2: no such policy
                     "line_endings = \"deduct\"\n"  // 3: without its points
                     "file_names = \"warn\"\n"      // 4
                     "file_names_deduction = 2\n"   // 5: points without a deduct
                     "folder = \"warn\"\n");        // 6: misspelt key
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_message(d, line_after_minimal(2), "'bom' in [submission] is \"deduckt\""))
      << d.to_string();
  EXPECT_TRUE(has_message(d, line_after_minimal(1), "needs 'line_endings_deduction'"))
      << d.to_string();
  EXPECT_TRUE(has_message(d, line_after_minimal(5), "counts only with file_names = \"deduct\""))
      << d.to_string();
  EXPECT_TRUE(has_message(d, line_after_minimal(6), "did you mean 'folders'")) << d.to_string();
}

}  // namespace
}  // namespace sg
