// Every reference solution scores full marks on every scene, public and hidden.
#include <gtest/gtest.h>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

class ReferenceSolution : public ::testing::TestWithParam<std::string> {};

TEST_P(ReferenceSolution, PassesEveryScene) {
  Grader& grader = sheet1_grader();
  const TaskSpec* task = grader.sheet().find_task(GetParam());
  ASSERT_NE(task, nullptr);
  TaskResult result = grader.run_task(*task, reference1_dir());
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  EXPECT_EQ(result.verdict, Verdict::pass);
  EXPECT_DOUBLE_EQ(result.points, task->points);
  for (const auto& scene : result.scenes) {
    EXPECT_TRUE(scene.passed) << scene.scene_id;
    // Rendered twice through the same path, the images agree exactly.
    EXPECT_EQ(scene.comparison.differing_pixels, 0) << scene.scene_id;
    EXPECT_LT(scene.comparison.stats.mean, 1e-6) << scene.scene_id;
  }
}

INSTANTIATE_TEST_SUITE_P(Sheet1, ReferenceSolution,
                         ::testing::Values("gouraud", "phong", "normalmap", "gamma"));

TEST(ReferenceRenders, AreNotBlank) {
  // A scene that renders black (camera looking away, light behind) would let
  // every mistake pass; each reference image, public and hidden, must show
  // lit pixels over a tenth of the frame.
  Grader& grader = grading1_grader();
  for (const auto& task : grader.sheet().tasks) {
    for (const SceneSpec* scene : grader.scenes_of(task)) {
      auto reference = grader.reference(task, *scene);
      ASSERT_TRUE(reference.ok()) << reference.diagnostics().to_string();
      const Image& image = *reference->image;
      int lit = 0;
      for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
          if (image.pixel(x, y)[0] + image.pixel(x, y)[1] + image.pixel(x, y)[2] > 0.3f) ++lit;
      EXPECT_GT(lit, image.width * image.height / 10) << task.id << "/" << scene->id;
    }
  }
}

}  // namespace
}  // namespace sg::e2e
