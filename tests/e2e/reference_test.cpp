// Sheet 1's references show what the scenes are for (that each passes every
// scene is the conformance suite's, conformance_test.cpp).
#include <gtest/gtest.h>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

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
