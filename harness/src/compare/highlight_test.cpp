#include <gtest/gtest.h>

#include <cmath>

#include "shadergrade/compare.hpp"

namespace sg {
namespace {

// A grey disc of radius 60 with a white spot of the given radius at (cx, cy).
Image spot_image(double cx, double cy, double radius) {
  Image im(128, 128);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      float* p = im.pixel(x, y);
      const bool disc = std::hypot(x - 64.0, y - 64.0) < 60;
      const bool spot = std::hypot(x - cx, y - cy) < radius;
      const float v = spot ? 1.0f : (disc ? 0.4f : 0.0f);
      p[0] = p[1] = p[2] = v;
    }
  }
  return im;
}

TEST(BrightRegion, CountsPixelsAndFindsTheCentroid) {
  const BrightRegion r = bright_region(spot_image(40, 70, 5), 0.9);
  EXPECT_GT(r.pixels, 60);
  EXPECT_LT(r.pixels, 100);
  EXPECT_NEAR(r.x, 40, 0.5);
  EXPECT_NEAR(r.y, 70, 0.5);
}

TEST(CompareHighlights, SeesAWiderHighlight) {
  const HighlightChange c = compare_highlights(spot_image(64, 64, 5), spot_image(64, 64, 12));
  ASSERT_TRUE(c.has_highlight);
  EXPECT_GT(c.test.pixels, 4 * c.reference.pixels);
}

TEST(CompareHighlights, SeesAMovedAndAMissingHighlight) {
  const HighlightChange moved = compare_highlights(spot_image(40, 40, 5), spot_image(90, 80, 5));
  ASSERT_TRUE(moved.has_highlight);
  EXPECT_NEAR(moved.test.x - moved.reference.x, 50, 1);
  const HighlightChange missing = compare_highlights(spot_image(40, 40, 5), spot_image(0, 0, 0));
  ASSERT_TRUE(missing.has_highlight);
  EXPECT_EQ(missing.test.pixels, 0);
}

TEST(CompareHighlights, ADimOrEvenImageHasNone) {
  Image dim(64, 64, 0.2f);
  EXPECT_FALSE(compare_highlights(dim, dim).has_highlight);
  Image bright(64, 64, 0.9f);  // everything is "the brightest pixel"
  EXPECT_FALSE(compare_highlights(bright, bright).has_highlight);
}

}  // namespace
}  // namespace sg
