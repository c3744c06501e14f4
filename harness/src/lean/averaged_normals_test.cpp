// The mip chain of averaged normals that Toksvig's filtering reads.
#include <gtest/gtest.h>

#include <cmath>

#include "shadergrade/lean.hpp"

namespace sg {
namespace {

float length_at(const Image& level, int x, int y) {
  const float* p = level.pixel(x, y);
  float sum = 0.0f;
  for (int c = 0; c < 3; ++c) sum += (p[c] * 2.0f - 1.0f) * (p[c] * 2.0f - 1.0f);
  return std::sqrt(sum);
}

// Columns alternate between two normals tilted 30 degrees either way about v.
Image striped(int w, int h) {
  Image m(w, h);
  const float s = std::sin(0.5236f), c = std::cos(0.5236f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = m.pixel(x, y);
      p[0] = ((x % 2) ? s : -s) * 0.5f + 0.5f;
      p[1] = 0.5f;
      p[2] = c * 0.5f + 0.5f;
    }
  return m;
}

TEST(AveragedNormals, LevelZeroIsUnitLengthAndCoarserLevelsShortenWhereNormalsSpread) {
  const auto chain = averaged_normal_chain(striped(8, 8), 16);
  ASSERT_EQ(chain.size(), 4u);
  EXPECT_EQ(chain[1].width, 4);
  EXPECT_NEAR(length_at(chain[0], 3, 3), 1.0f, 1e-4f);
  // The average of the two tilted normals is (0, 0, cos 30°).
  EXPECT_NEAR(length_at(chain[1], 1, 2), std::cos(0.5236f), 1e-4f);
  EXPECT_NEAR(length_at(chain[3], 0, 0), std::cos(0.5236f), 1e-4f);
}

TEST(AveragedNormals, ShortStoredNormalsAreRenormalisedAtLevelZero) {
  Image m(2, 2, 0.5f);  // (0, 0, 0) decoded: no direction, taken as +z
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) m.pixel(x, y)[2] = 0.75f;  // (0, 0, 0.5)
  const auto chain = averaged_normal_chain(m, 16);
  EXPECT_NEAR(length_at(chain[0], 1, 1), 1.0f, 1e-4f);
  EXPECT_NEAR(chain[1].pixel(0, 0)[2], 1.0f, 1e-4f);
}

TEST(AveragedNormals, LevelsAreRoundedToTheirBits) {
  const auto chain = averaged_normal_chain(striped(4, 4), 8);
  for (const Image& level : chain)
    for (float v : level.pixels) EXPECT_NEAR(v * 255.0f, std::round(v * 255.0f), 1e-3f);
}

}  // namespace
}  // namespace sg
