// Sheet 2 (LEAN mapping and Toksvig): what its catalogues promise and what
// its scenes are for. What every sheet must hold (the references, baked
// images, alternatives, known mistakes and templates) is the conformance
// suite's, conformance_test.cpp.
#include <gtest/gtest.h>

#include <map>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

std::string summary(const TaskResult& result) {
  std::string out;
  for (const auto& scene : result.scenes) {
    out += scene.scene_id + ": share " + std::to_string(scene.comparison.differing_share) +
           " mean " + std::to_string(scene.comparison.stats.mean) + ", diagnosis " +
           (scene.mistake ? scene.mistake->id : std::string("none")) + "\n";
  }
  return out;
}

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

std::vector<MistakeSpec> mistakes() {
  const SheetSpec& sheet = sheet2_grader().sheet();
  auto loaded = load_mistakes(sheet.mistakes_file, sheet.textures);
  return loaded ? loaded.value() : std::vector<MistakeSpec>{};
}

TEST(Sheet2Catalogues, HoldWhatTheSheetPromises) {
  std::map<std::string, int> per_task, in_textures;
  for (const auto& m : mistakes()) {
    ++per_task[m.task];
    if (m.textures) ++in_textures[m.task];
    EXPECT_TRUE(m.hint_translations.count("de")) << m.id << " has no German hint";
    EXPECT_TRUE(m.title_translations.count("de")) << m.id << " has no German title";
  }
  EXPECT_GE(per_task["lean"], 5);
  EXPECT_EQ(in_textures["lean"], 3);  // 8 bits, sRGB, averaged normals
  EXPECT_GE(per_task["toksvig"], 2);
  std::map<std::string, int> correct;
  for (const auto& a : alternatives()) ++correct[a.task];
  EXPECT_GE(correct["lean"], 2);
  EXPECT_GE(correct["toksvig"], 2);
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
