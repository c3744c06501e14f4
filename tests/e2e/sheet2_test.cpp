// Sheet 2 (LEAN mapping and Toksvig) end to end: the reference solutions,
// the baked images, the correct alternatives, the known mistakes (in the
// shaders and in the making of the textures), the templates, and what the
// scenes are for.
#include <gtest/gtest.h>

#include <cctype>
#include <map>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

std::string case_name(const std::string& task, const std::string& id) {
  std::string name = task + "_" + id;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::string summary(const TaskResult& result) {
  std::string out;
  for (const auto& scene : result.scenes) {
    out += scene.scene_id + ": share " + std::to_string(scene.comparison.differing_share) +
           " mean " + std::to_string(scene.comparison.stats.mean) + ", diagnosis " +
           (scene.mistake ? scene.mistake->id : std::string("none")) + "\n";
  }
  return out;
}

class Sheet2Reference : public ::testing::TestWithParam<std::string> {};

TEST_P(Sheet2Reference, PassesEveryPublicAndHiddenSceneExactly) {
  Grader& grader = grading2_grader();
  const TaskSpec* task = grader.sheet().find_task(GetParam());
  ASSERT_NE(task, nullptr);
  TaskResult result = grader.run_task(*task, reference2_dir());
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  EXPECT_EQ(result.verdict, Verdict::pass);
  EXPECT_DOUBLE_EQ(result.points, task->points);
  int hidden = 0;
  for (const auto& scene : result.scenes) {
    hidden += scene.hidden ? 1 : 0;
    EXPECT_EQ(scene.comparison.differing_pixels, 0) << scene.scene_id;
  }
  EXPECT_GE(hidden, 3);
}

// The baked images a student's kit grades against are what the reference
// draws now: a change to a scene, an asset or the texture code that forgot
// `shadergrade bake` fails here.
TEST_P(Sheet2Reference, MatchesItsBakedImages) {
  auto grader = make_grader(sheet2_dir(), [](SheetSpec&, GraderOptions& options) {
    options.prefer_baked = true;
    options.cache_dir.clear();
  });
  const TaskSpec* task = grader->sheet().find_task(GetParam());
  ASSERT_NE(task, nullptr);
  TaskResult result = grader->run_task(*task, reference2_dir());
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  for (const auto& scene : result.scenes) {
    EXPECT_EQ(scene.reference_origin, "baked") << scene.scene_id;
    EXPECT_TRUE(scene.passed) << scene.scene_id << "\n" << summary(result);
  }
}

INSTANTIATE_TEST_SUITE_P(Sheet2, Sheet2Reference, ::testing::Values("lean", "toksvig"));

TEST(Sheet2ReferenceRenders, ShowAHighlightOnEveryScene) {
  // A scene whose highlight misses the frame would let most mistakes pass:
  // each reference image, public and hidden, has bright pixels.
  Grader& grader = grading2_grader();
  for (const auto& task : grader.sheet().tasks) {
    for (const SceneSpec* scene : grader.scenes_of(task)) {
      auto reference = grader.reference(task, *scene);
      ASSERT_TRUE(reference.ok()) << reference.diagnostics().to_string();
      const Image& image = *reference->image;
      int bright = 0;
      for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
          if (image.pixel(x, y)[0] + image.pixel(x, y)[1] + image.pixel(x, y)[2] > 1.5f) ++bright;
      EXPECT_GT(bright, image.width * image.height / 500) << task.id << "/" << scene->id;
    }
  }
}

std::vector<AlternativeSpec> alternatives() {
  auto loaded =
      load_alternatives(source_dir() / "tests/data/alternatives/sheet2/alternatives.toml");
  return loaded ? loaded.value() : std::vector<AlternativeSpec>{};
}

class Sheet2Alternative : public ::testing::TestWithParam<AlternativeSpec> {};

TEST_P(Sheet2Alternative, PassesEveryPublicAndHiddenScene) {
  const AlternativeSpec& alternative = GetParam();
  Grader& grader = grading2_grader();
  const TaskSpec* task = grader.sheet().find_task(alternative.task);
  ASSERT_NE(task, nullptr) << alternative.task;
  TaskResult result = grader.run_task(*task, alternative.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  for (const auto& scene : result.scenes) {
    EXPECT_TRUE(scene.passed) << alternative.id << " fails " << scene.scene_id << "\n"
                              << summary(result);
  }
  EXPECT_EQ(result.points, task->points);
}

INSTANTIATE_TEST_SUITE_P(Sheet2, Sheet2Alternative, ::testing::ValuesIn(alternatives()),
                         [](const ::testing::TestParamInfo<AlternativeSpec>& info) {
                           return case_name(info.param.task, info.param.id);
                         });

std::vector<MistakeSpec> mistakes() {
  const SheetSpec& sheet = sheet2_grader().sheet();
  auto loaded = load_mistakes(sheet.mistakes_file, sheet.textures);
  return loaded ? loaded.value() : std::vector<MistakeSpec>{};
}

class Sheet2Mistake : public ::testing::TestWithParam<MistakeSpec> {};

TEST_P(Sheet2Mistake, FailsAPublicSceneAndIsNamed) {
  const MistakeSpec& mistake = GetParam();
  // A mistake in the textures is the reference's shaders drawn with the
  // mistaken textures, graded against the references baked with the right
  // ones (as a tutor's own wrongly made assets would be).
  std::unique_ptr<Grader> own;
  if (mistake.textures) {
    own = make_grader(sheet2_dir(), [&](SheetSpec& sheet, GraderOptions& options) {
      sheet.textures = *mistake.textures;
      options.prefer_baked = true;
    });
  }
  Grader& grader = own ? *own : sheet2_grader();
  const TaskSpec* task = grader.sheet().find_task(mistake.task);
  ASSERT_NE(task, nullptr) << mistake.task;
  TaskResult result = grader.run_task(*task, mistake.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  int failed = 0, named = 0;
  for (const auto& scene : result.scenes) {
    if (!scene.passed) ++failed;
    if (scene.mistake && scene.mistake->id == mistake.id) ++named;
  }
  EXPECT_GE(failed, 1) << mistake.id << " passes every scene:\n" << summary(result);
  EXPECT_LT(result.points, task->points);
  EXPECT_GE(named, 1) << "the diagnosis never names " << mistake.id << ":\n" << summary(result);
}

INSTANTIATE_TEST_SUITE_P(Sheet2, Sheet2Mistake, ::testing::ValuesIn(mistakes()),
                         [](const ::testing::TestParamInfo<MistakeSpec>& info) {
                           return case_name(info.param.task, info.param.id);
                         });

TEST(Sheet2Catalogues, HoldWhatTheSheetPromises) {
  std::map<std::string, int> per_task, in_textures;
  for (const auto& m : mistakes()) {
    ++per_task[m.task];
    if (m.textures) ++in_textures[m.task];
    EXPECT_FALSE(m.hint_de.empty()) << m.id << " has no German hint";
  }
  EXPECT_GE(per_task["lean"], 5);
  EXPECT_EQ(in_textures["lean"], 3);  // 8 bits, sRGB, averaged normals
  EXPECT_GE(per_task["toksvig"], 2);
  std::map<std::string, int> correct;
  for (const auto& a : alternatives()) ++correct[a.task];
  EXPECT_GE(correct["lean"], 2);
  EXPECT_GE(correct["toksvig"], 2);
}

TEST(Sheet2Templates, FailEverySceneAndAreNotTakenForAMistake) {
  CheckResult result = sheet2_grader().check(source_dir() / "student/sheet2");
  ASSERT_EQ(result.tasks.size(), 2u);
  for (const auto& task : result.tasks) {
    EXPECT_TRUE(task.diagnostics.empty()) << task.diagnostics.to_string();
    for (const auto& scene : task.scenes) {
      EXPECT_FALSE(scene.passed) << task.task_id << "/" << scene.scene_id;
      EXPECT_FALSE(scene.mistake.has_value())
          << task.task_id << "/" << scene.scene_id << " named " << scene.mistake->id;
    }
  }
}

// What the scenes are for: close up, where each texel covers several pixels,
// plain normal mapping and LEAN agree; receding to the horizon they do not.
TEST(Sheet2Scenes, PlainNormalMappingAgreesCloseUpAndFailsAtTheHorizon) {
  Grader& grader = sheet2_grader();
  const TaskSpec* task = grader.sheet().find_task("lean");
  ASSERT_NE(task, nullptr);
  TaskResult result =
      grader.run_task(*task, reference2_dir() / "mistakes/lean/plain-normal-mapping");
  std::map<std::string, bool> passed;
  for (const auto& scene : result.scenes) passed[scene.scene_id] = scene.passed;
  EXPECT_TRUE(passed["closeup"]) << summary(result);
  EXPECT_FALSE(passed["horizon"]) << summary(result);
}

}  // namespace
}  // namespace sg::e2e
