#include "shadergrade/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

namespace sg {
namespace {

constexpr double kThreshold = 8.0 / 255.0;

float fl(int v) { return static_cast<float>(v); }

Image generate(int w, int h, const std::function<void(int, int, float*)>& f) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f(x, y, im.pixel(x, y));
  }
  return im;
}

void set(Image& im, int x, int y, float r, float g, float b) {
  float* p = im.pixel(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

std::uint8_t excused_at(const std::vector<std::uint8_t>& mask, const Image& im, int x, int y) {
  return mask[static_cast<std::size_t>(y) * im.width + x];
}

// A smoothly shaded disc on a grey background, shifted right by `shift` pixels.
Image shaded_disc(int w, int h, int shift) {
  return generate(w, h, [&](int x, int y, float* p) {
    const int dx = x - shift - w / 2, dy = y - h / 2;
    if (dx * dx + dy * dy < 30 * 30) {
      // Gentle shading: neighbours differ by well under the mask's threshold.
      const float s = 0.45f + 0.4f * fl(dx + dy + 60) / 120.0f;
      p[0] = s;
      p[1] = 0.8f * s;
      p[2] = 0.3f + 0.2f * s;
    } else {
      p[0] = p[1] = p[2] = 0.3f;
    }
  });
}

// --- position_tolerant_mask -------------------------------------------------

TEST(PositionTolerantMask, OnePixelShiftOfASharpEdgeIsExcused) {
  auto edge = [](int at) {
    return generate(40, 30,
                    [at](int x, int, float* p) { std::fill_n(p, 3, x < at ? 0.0f : 1.0f); });
  };
  const Image ref = edge(20), test = edge(21);
  const auto mask = position_tolerant_mask(ref, test, kThreshold, 1);
  ASSERT_EQ(mask.size(), 40u * 30u);
  for (std::uint8_t m : mask) ASSERT_EQ(m, 1);
  // Two pixels is too far for radius 1: columns 20 and 21 are white in the
  // reference and black in the test; from 21 no black reference pixel is in
  // reach, and from 20 no white test pixel.
  const auto far = position_tolerant_mask(ref, edge(22), kThreshold, 1);
  EXPECT_EQ(excused_at(far, ref, 20, 5), 0);
  EXPECT_EQ(excused_at(far, ref, 21, 5), 0);
  EXPECT_EQ(excused_at(far, ref, 19, 5), 1);  // unchanged
  EXPECT_EQ(excused_at(far, ref, 22, 5), 1);
  // A radius of 2 reaches.
  for (std::uint8_t m : position_tolerant_mask(ref, edge(22), kThreshold, 2)) ASSERT_EQ(m, 1);
}

TEST(PositionTolerantMask, AShiftedOnePixelLineIsExcused) {
  auto line = [](int at) {
    return generate(20, 10,
                    [at](int x, int, float* p) { std::fill_n(p, 3, x == at ? 1.0f : 0.0f); });
  };
  const auto mask = position_tolerant_mask(line(10), line(11), kThreshold, 1);
  for (std::uint8_t m : mask) ASSERT_EQ(m, 1);
}

TEST(PositionTolerantMask, ARealColourChangeIsNotExcused) {
  const Image ref(30, 30, 0.8f);
  Image test = ref;
  for (int y = 10; y < 15; ++y) {
    for (int x = 10; x < 15; ++x) set(test, x, y, 0.8f, 0.2f, 0.2f);
  }
  const auto mask = position_tolerant_mask(ref, test, kThreshold, 1);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 30; ++x) {
      const bool changed = x >= 10 && x < 15 && y >= 10 && y < 15;
      ASSERT_EQ(excused_at(mask, ref, x, y), changed ? 0 : 1) << x << "," << y;
    }
  }
}

TEST(PositionTolerantMask, BothDirectionsAreChecked) {
  // A one-pixel highlight missing from the test. Looking only for the test
  // pixel (dark) in the reference's neighbourhood would excuse it, since the
  // reference is dark all around; the reverse look, for the bright reference
  // pixel in the test, finds nothing.
  const Image dark(9, 9, 0.1f);
  Image bright = dark;
  set(bright, 4, 4, 1.0f, 1.0f, 1.0f);
  const float* test_pixel = dark.pixel(4, 4);
  const float* ref_neighbour = bright.pixel(3, 4);
  ASSERT_LE(std::fabs(test_pixel[0] - ref_neighbour[0]), kThreshold);  // the one-way match

  const auto missing = position_tolerant_mask(bright, dark, kThreshold, 1);
  EXPECT_EQ(excused_at(missing, dark, 4, 4), 0);
  // And the mirror case: a highlight the test added, which only the other
  // direction catches.
  const auto added = position_tolerant_mask(dark, bright, kThreshold, 1);
  EXPECT_EQ(excused_at(added, dark, 4, 4), 0);
  EXPECT_EQ(excused_at(added, dark, 3, 4), 1);
}

TEST(PositionTolerantMask, ThresholdAppliesToEveryChannel) {
  const Image ref(3, 3, 0.5f);
  Image test = ref;
  set(test, 1, 1, 0.5f + 7.0f / 255.0f, 0.5f, 0.5f - 7.0f / 255.0f);  // within 8/255
  set(test, 2, 2, 0.5f, 0.5f, 0.5f + 9.0f / 255.0f);                  // one channel beyond
  const auto mask = position_tolerant_mask(ref, test, kThreshold, 0);
  EXPECT_EQ(excused_at(mask, ref, 1, 1), 1);
  EXPECT_EQ(excused_at(mask, ref, 2, 2), 0);
  EXPECT_EQ(excused_at(mask, ref, 0, 0), 1);
}

TEST(PositionTolerantMask, SizeMismatchGivesAnEmptyMask) {
  EXPECT_TRUE(position_tolerant_mask(Image(3, 3), Image(3, 4), kThreshold, 1).empty());
}

// --- compare_images ----------------------------------------------------------

TEST(CompareImages, IdenticalImagesPass) {
  const Image ref = shaded_disc(64, 64, 0);
  const Comparison c = compare_images(ref, ref, Tolerance{});
  EXPECT_TRUE(c.passed());
  EXPECT_FALSE(c.size_mismatch);
  EXPECT_EQ(c.differing_pixels, 0);
  EXPECT_TRUE(c.differing_region.empty());
  EXPECT_EQ(c.stats.max, 0.0);
  EXPECT_EQ(c.flip.width, 64);
  EXPECT_EQ(c.excused.size(), 64u * 64u);
}

// Asked for maps only when failing, a passing comparison has none, and
// one that fails keeps both.
TEST(CompareImages, MapsAreKeptOnlyForAFailureWhenAskedSo) {
  const Image ref = shaded_disc(64, 64, 0);
  const Comparison same = compare_images(ref, ref, Tolerance{}, {}, MapsKept::when_failing);
  EXPECT_TRUE(same.passed());
  EXPECT_TRUE(same.flip.values.empty());
  EXPECT_TRUE(same.excused.empty());
  Image near = ref;
  near.pixels[3 * (32 * 64 + 32)] += 1.0f / 255.0f;
  const Comparison close = compare_images(ref, near, Tolerance{}, {}, MapsKept::when_failing);
  EXPECT_TRUE(close.passed());
  EXPECT_GT(close.stats.max, 0.0);
  EXPECT_TRUE(close.flip.values.empty());
  const Image other = shaded_disc(64, 64, 20);
  const Comparison failing = compare_images(ref, other, Tolerance{}, {}, MapsKept::when_failing);
  ASSERT_FALSE(failing.passed());
  EXPECT_EQ(failing.flip.values.size(), 64u * 64u);
  EXPECT_EQ(failing.excused.size(), 64u * 64u);
  EXPECT_EQ(failing.stats.mean, compare_images(ref, other, Tolerance{}).stats.mean);
}

// compare_images skips the filters for identical images; what it returns
// must be what the full computation gives.
TEST(CompareImages, TheShortcutForIdenticalImagesIsExact) {
  const Image ref = shaded_disc(64, 64, 0);
  const FloatMap full = flip_error_map(ref, ref);
  EXPECT_EQ(*std::max_element(full.values.begin(), full.values.end()), 0.0f);
  const auto mask = position_tolerant_mask(ref, ref, 8.0 / 255.0, 1);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 64 * 64);
  const ErrorStatistics stats = error_statistics(full);
  const Comparison c = compare_images(ref, ref, Tolerance{});
  EXPECT_EQ(c.stats.mean, stats.mean);
  EXPECT_EQ(c.stats.weighted_median, stats.weighted_median);
  EXPECT_EQ(c.stats.max, stats.max);
}

TEST(CompareImages, AShiftedSilhouettePasses) {
  const Image ref = shaded_disc(128, 128, 0), test = shaded_disc(128, 128, 1);
  const Comparison c = compare_images(ref, test, Tolerance{});
  // FLIP alone sees the edges move...
  EXPECT_GT(c.stats.max, 0.2);
  // ...but every moved pixel is a rasterisation difference the mask excuses.
  EXPECT_EQ(c.differing_pixels, 0);
  EXPECT_TRUE(c.share_ok);
  EXPECT_TRUE(c.mean_ok);
  EXPECT_TRUE(c.passed());
}

TEST(CompareImages, AMissingHighlightFailsByShare) {
  Image ref = shaded_disc(128, 128, 0);
  const Image test = ref;
  for (int y = 50; y < 56; ++y) {
    for (int x = 70; x < 76; ++x) set(ref, x, y, 1.0f, 1.0f, 1.0f);
  }
  const Comparison c = compare_images(ref, test, Tolerance{});
  EXPECT_FALSE(c.share_ok);
  EXPECT_TRUE(c.mean_ok);  // a small blob hardly moves the mean: the share catches it
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.differing_pixels, 36);
  EXPECT_NEAR(c.differing_share, 36.0 / (128 * 128), 1e-12);
  EXPECT_EQ(c.differing_region.x0, 70);
  EXPECT_EQ(c.differing_region.x1, 75);
  EXPECT_EQ(c.differing_region.y0, 50);
  EXPECT_EQ(c.differing_region.y1, 55);
  // The student's image is darker there: the highlight is missing.
  EXPECT_LT(c.mean_luminance_delta, -0.2);
  for (double d : c.mean_channel_delta) EXPECT_LT(d, 0.0);

  // A looser share lets the same images through.
  Tolerance loose;
  loose.max_error_share = 0.01;
  EXPECT_TRUE(compare_images(ref, test, loose).passed());
}

TEST(CompareImages, AnExtraHighlightIsBrighter) {
  const Image ref = shaded_disc(128, 128, 0);
  Image test = ref;
  for (int y = 20; y < 24; ++y) {
    for (int x = 60; x < 65; ++x) set(test, x, y, 1.0f, 1.0f, 1.0f);
  }
  const Comparison c = compare_images(ref, test, Tolerance{});
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.differing_region.x0, 60);
  EXPECT_EQ(c.differing_region.x1, 64);
  EXPECT_EQ(c.differing_region.y0, 20);
  EXPECT_EQ(c.differing_region.y1, 23);
  EXPECT_GT(c.mean_luminance_delta, 0.2);
}

TEST(CompareImages, AGlobalDarkeningFailsByMean) {
  const Image ref = shaded_disc(96, 96, 0);
  Image test = ref;
  for (float& v : test.pixels) v *= 0.9f;
  const Comparison c = compare_images(ref, test, Tolerance{});
  EXPECT_FALSE(c.mean_ok);
  EXPECT_GT(c.stats.mean, Tolerance{}.max_mean_error);
  EXPECT_FALSE(c.passed());
  EXPECT_GT(c.differing_pixels, 0);
  EXPECT_LT(c.mean_luminance_delta, 0.0);
}

TEST(CompareImages, DisplayValuesAreClampedForTheDeltas) {
  // Values above 1 display as 1: a reference at 5.0 and a test at 1.0 look
  // the same, so nothing differs.
  const Image ref(16, 16, 5.0f), test(16, 16, 1.0f);
  const Comparison c = compare_images(ref, test, Tolerance{});
  EXPECT_EQ(c.stats.max, 0.0);
  EXPECT_TRUE(c.passed());
}

TEST(CompareImages, DifferentSizesFailWithoutCrashing) {
  const Comparison c = compare_images(Image(10, 10, 0.5f), Image(10, 11, 0.5f), Tolerance{});
  EXPECT_TRUE(c.size_mismatch);
  EXPECT_FALSE(c.passed());
  EXPECT_FALSE(c.share_ok);
  EXPECT_FALSE(c.mean_ok);
  EXPECT_EQ(c.differing_share, 1.0);
  EXPECT_TRUE(c.flip.values.empty());
  EXPECT_TRUE(compare_images(Image(), Image(), Tolerance{}).size_mismatch);
}

}  // namespace
}  // namespace sg
