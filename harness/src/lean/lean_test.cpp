#include "shadergrade/lean.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "shadergrade/texture.hpp"

namespace sg {
namespace {

// Bumps of a few texels: a coarse level spans many slopes.
Image bumpy_normal_map(int w, int h) {
  FloatMap height(w, h);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  for (float& v : height.values) v = d(rng);
  NormalMapOptions o;
  o.strength = 0.3f;
  return normal_map_from_height(height, o);
}

Image flat_normal_map(int w, int h, float r, float g, float b) {
  Image m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      m.pixel(x, y)[0] = r;
      m.pixel(x, y)[1] = g;
      m.pixel(x, y)[2] = b;
    }
  return m;
}

TEST(Lean, LevelSizesAreOpenGLs) {
  const auto sizes = mip_sizes(5, 12);
  ASSERT_EQ(sizes.size(), 4u);
  EXPECT_EQ(sizes[1], std::make_pair(2, 6));
  EXPECT_EQ(sizes[2], std::make_pair(1, 3));
  EXPECT_EQ(sizes[3], std::make_pair(1, 1));
  const LeanTextures lean = make_lean_textures(bumpy_normal_map(5, 12));
  ASSERT_EQ(lean.first.size(), 4u);
  ASSERT_EQ(lean.second.size(), 4u);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    EXPECT_EQ(lean.first[k].width, sizes[k].first);
    EXPECT_EQ(lean.second[k].height, sizes[k].second);
  }
}

TEST(Lean, LevelZeroHoldsTheSlopesAndTheirSquares) {
  const Image n = bumpy_normal_map(16, 16);
  const LeanTextures lean = make_lean_textures(n);
  float max_slope = 0.0f;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const float* p = n.pixel(x, y);
      float v[3] = {2 * p[0] - 1, 2 * p[1] - 1, 2 * p[2] - 1};
      // The ratios do not depend on the normalisation.
      const float bx = v[0] / v[2], by = v[1] / v[2];
      max_slope = std::max({max_slope, std::fabs(bx), std::fabs(by)});
      const LeanMoments m = unpack_lean(lean, 0, x, y);
      const float tol = 4.0f * lean.scale / 65535.0f;
      ASSERT_NEAR(m.bx, bx, tol);
      ASSERT_NEAR(m.by, by, tol);
      ASSERT_NEAR(m.mxx, bx * bx, tol * lean.scale);
      ASSERT_NEAR(m.mxy, bx * by, tol * lean.scale);
      EXPECT_EQ(lean.first[0].pixel(x, y)[2], 0.0f);
    }
  EXPECT_NEAR(lean.scale, max_slope, 1e-5);
}

// Each level's packed values equal the mean of its footprint in the level
// below, within the rounding of both.
void expect_levels_are_means(const LeanTextures& lean, float lsb) {
  for (std::size_t k = 1; k < lean.first.size(); ++k) {
    for (const auto* chain : {&lean.first, &lean.second}) {
      const Image& fine = (*chain)[k - 1];
      const Image& coarse = (*chain)[k];
      for (int y = 0; y < coarse.height; ++y)
        for (int x = 0; x < coarse.width; ++x) {
          const int x0 = 2 * x, y0 = 2 * y;
          const int x1 =
              x == coarse.width - 1 ? fine.width - 1 : std::min(2 * x + 1, fine.width - 1);
          const int y1 =
              y == coarse.height - 1 ? fine.height - 1 : std::min(2 * y + 1, fine.height - 1);
          for (int c = 0; c < 3; ++c) {
            double sum = 0;
            int count = 0;
            for (int sy = std::min(y0, fine.height - 1); sy <= y1; ++sy)
              for (int sx = std::min(x0, fine.width - 1); sx <= x1; ++sx, ++count)
                sum += fine.pixel(sx, sy)[c];
            ASSERT_NEAR(coarse.pixel(x, y)[c], sum / count, lsb)
                << "level " << k << " texel " << x << "," << y << " channel " << c;
          }
        }
    }
  }
}

TEST(Lean, EachLevelIsTheMeanOfTheLevelBelow) {
  expect_levels_are_means(make_lean_textures(bumpy_normal_map(64, 64)), 1.0f / 65535.0f);
  expect_levels_are_means(make_lean_textures(bumpy_normal_map(13, 7)), 1.0f / 65535.0f);
  LeanOptions eight;
  eight.bits = 8;
  expect_levels_are_means(make_lean_textures(bumpy_normal_map(32, 32), eight), 1.0f / 255.0f);
}

TEST(Lean, FlatMapHasNoVarianceAtAnyLevel) {
  // Straight up as a PNG stores it (128 is not quite 0) and a tilted one.
  for (const Image& map : {flat_normal_map(32, 32, 128.0f / 255, 128.0f / 255, 1.0f),
                           flat_normal_map(32, 16, 0.7f, 0.4f, 0.8f)}) {
    const LeanTextures lean = make_lean_textures(map);
    for (std::size_t k = 0; k < lean.first.size(); ++k)
      for (int y = 0; y < lean.first[k].height; ++y)
        for (int x = 0; x < lean.first[k].width; ++x) {
          const LeanMoments m = unpack_lean(lean, static_cast<int>(k), x, y);
          const float tol = 4.0f * lean.scale * lean.scale / 65535.0f;
          ASSERT_NEAR(m.var_x(), 0.0f, tol);
          ASSERT_NEAR(m.var_y(), 0.0f, tol);
          ASSERT_NEAR(m.cov_xy(), 0.0f, tol);
        }
  }
}

// The mean variance (trace of Sigma) of a level, in units of s².
double mean_variance(const LeanTextures& lean, std::size_t level) {
  const Image& img = lean.first[level];
  double sum = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const LeanMoments m = unpack_lean(lean, static_cast<int>(level), x, y);
      sum += m.var_x() + m.var_y();
    }
  return sum / (img.width * img.height) / (lean.scale * lean.scale);
}

TEST(Lean, BumpsBecomeVarianceOnlyWhenTheMomentsAreAveraged) {
  const Image map = bumpy_normal_map(64, 64);
  const LeanTextures moments = make_lean_textures(map);
  LeanOptions mistake;
  mistake.average_normals = true;
  const LeanTextures normals = make_lean_textures(map, mistake);
  ASSERT_EQ(moments.scale, normals.scale);
  EXPECT_NEAR(mean_variance(moments, 0), 0.0, 1e-4);
  for (std::size_t k = 3; k < moments.first.size(); ++k) {
    EXPECT_GT(mean_variance(moments, k), 0.01) << "level " << k;
    EXPECT_LT(mean_variance(normals, k), 1e-4) << "level " << k;
  }
  // Level 0 is the same either way.
  for (std::size_t i = 0; i < moments.first[0].pixels.size(); ++i) {
    ASSERT_EQ(moments.first[0].pixels[i], normals.first[0].pixels[i]);
    ASSERT_EQ(moments.second[0].pixels[i], normals.second[0].pixels[i]);
  }
}

TEST(Lean, EightBitsReallyRoundsToEightBits) {
  const Image map = bumpy_normal_map(32, 32);
  LeanOptions eight;
  eight.bits = 8;
  const LeanTextures lean8 = make_lean_textures(map, eight);
  const LeanTextures lean16 = make_lean_textures(map);
  bool differs = false;
  for (std::size_t k = 0; k < lean8.first.size(); ++k)
    for (const auto* chain : {&lean8.first, &lean8.second})
      for (float v : (*chain)[k].pixels) ASSERT_NEAR(v * 255.0f, std::round(v * 255.0f), 1e-3);
  for (std::size_t k = 0; k < lean16.first.size(); ++k)
    for (float v : lean16.second[k].pixels) {
      ASSERT_NEAR(v * 65535.0f, std::round(v * 65535.0f), 1e-2);
      differs = differs || std::fabs(v * 255.0f - std::round(v * 255.0f)) > 0.01f;
    }
  EXPECT_TRUE(differs);
}

TEST(Lean, FlatUpMapHasScaleOne) {
  const LeanTextures lean = make_lean_textures(flat_normal_map(4, 4, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(lean.scale, 1.0f);
  // 0.5 is 32768 / 65535 in 16 bits.
  EXPECT_NEAR(lean.first[0].pixel(1, 1)[0], 0.5f, 1.0f / 65535);
  EXPECT_EQ(lean.second[0].pixel(1, 1)[0], 0.0f);
  EXPECT_NEAR(lean.second[0].pixel(1, 1)[2], 0.5f, 1.0f / 65535);
}

}  // namespace
}  // namespace sg
