// The hidden scenes of grading/sheet1.toml do what they are for: a shader
// that hard-codes a public scene's light passes that scene and fails every
// hidden one, while the reference solutions pass them all.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

int hidden_scenes(const TaskResult& result) {
  int n = 0;
  for (const auto& scene : result.scenes) n += scene.hidden;
  return n;
}

TEST(HiddenScenes, AHardcodedLightPassesItsPublicSceneAndFailsEveryHiddenOne) {
  Grader& grader = grading1_grader();
  const TaskSpec* task = grader.sheet().find_task("phong");
  ASSERT_NE(task, nullptr);
  TaskResult result = grader.run_task(*task, source_dir() / "tests/data/hardcoded/sheet1/phong");
  EXPECT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  EXPECT_EQ(result.verdict, Verdict::fail);
  EXPECT_GE(hidden_scenes(result), 4);
  bool saw_public_scene = false;
  for (const auto& scene : result.scenes) {
    ASSERT_TRUE(scene.rendered) << scene.scene_id;
    if (scene.scene_id == "sphere-lowpoly") {
      saw_public_scene = true;
      EXPECT_TRUE(scene.passed) << "the shader hard-codes exactly this scene's light";
    }
    if (scene.hidden) {
      EXPECT_FALSE(scene.passed) << scene.scene_id;
    }
  }
  EXPECT_TRUE(saw_public_scene);
}

class HiddenReference : public ::testing::TestWithParam<std::string> {};

TEST_P(HiddenReference, PassesEveryHiddenScene) {
  Grader& grader = grading1_grader();
  const TaskSpec* task = grader.sheet().find_task(GetParam());
  ASSERT_NE(task, nullptr);
  TaskResult result = grader.run_task(*task, reference1_dir());
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  EXPECT_EQ(result.verdict, Verdict::pass);
  EXPECT_GE(hidden_scenes(result), 4);
  for (const auto& scene : result.scenes) {
    EXPECT_TRUE(scene.passed) << scene.scene_id;
    EXPECT_EQ(scene.comparison.differing_pixels, 0) << scene.scene_id;
  }
}

INSTANTIATE_TEST_SUITE_P(Sheet1, HiddenReference,
                         ::testing::Values("gouraud", "phong", "normalmap", "gamma"));

}  // namespace
}  // namespace sg::e2e
