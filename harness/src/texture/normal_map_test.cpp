#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shadergrade/texture.hpp"

namespace sg {
namespace {

float decode(float stored) { return stored * 2.0f - 1.0f; }

TEST(NormalMap, FlatHeightGivesStraightUpNormal) {
  FloatMap flat(8, 8, 0.5f);
  Image n = normal_map_from_height(flat, 2.5f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_NEAR(n.pixel(x, y)[0], 128.0f / 255.0f, 1e-6);
      EXPECT_NEAR(n.pixel(x, y)[1], 128.0f / 255.0f, 1e-6);
      EXPECT_NEAR(n.pixel(x, y)[2], 1.0f, 1e-6);
    }
}

TEST(NormalMap, RampRisingToTheRightTiltsTowardsMinusX) {
  // h = x / 64: Sobel sx = -8 / 64 everywhere away from the wrapped edge.
  FloatMap ramp(64, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 64; ++x) ramp.at(x, y) = static_cast<float>(x) / 64.0f;
  const float strength = 4.0f;
  Image n = normal_map_from_height(ramp, strength);
  const float sx = -8.0f / 64.0f * strength;
  const float len = std::sqrt(sx * sx + 1.0f);
  EXPECT_NEAR(decode(n.pixel(30, 2)[0]), sx / len, 1.5f / 255.0f);
  EXPECT_NEAR(decode(n.pixel(30, 2)[1]), 0.0f, 1.5f / 255.0f);
  EXPECT_NEAR(decode(n.pixel(30, 2)[2]), 1.0f / len, 1.5f / 255.0f);
}

TEST(NormalMap, HeightRisingTowardsTheTopTiltsTowardsMinusY) {
  // Row 0 is the top of the image, v = 1: height grows upwards in v.
  FloatMap ramp(4, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 4; ++x) ramp.at(x, y) = static_cast<float>(63 - y) / 64.0f;
  Image n = normal_map_from_height(ramp, 4.0f);
  EXPECT_LT(decode(n.pixel(2, 30)[1]), -0.2f);
}

TEST(NormalMap, HeightFromImageUsesLuminance) {
  Image img(1, 1);
  img.pixel(0, 0)[1] = 1.0f;
  EXPECT_NEAR(height_from_image(img).at(0, 0), 0.7152f, 1e-6);
}

// The function as it was before the options existed, verbatim: Sheet 1's
// baked reference images were made with it, so the options' defaults must
// reproduce it bit for bit.
Image original_normal_map_from_height(const FloatMap& height, float strength) {
  const int w = height.width, hgt = height.height;
  Image out(w, hgt);
  auto at = [&](int x, int y) {
    x = ((x % w) + w) % w;
    y = ((y % hgt) + hgt) % hgt;
    return height.at(x, y);
  };
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const float tl = at(x - 1, y - 1), t = at(x, y - 1), tr = at(x + 1, y - 1);
      const float l = at(x - 1, y), r = at(x + 1, y);
      const float bl = at(x - 1, y + 1), b = at(x, y + 1), br = at(x + 1, y + 1);
      const float sx = (tl + 2 * l + bl) - (tr + 2 * r + br);
      const float sy = (bl + 2 * b + br) - (tl + 2 * t + tr);
      float n[3] = {strength * sx, strength * sy, 1.0f};
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      float* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = std::round((n[c] / len * 0.5f + 0.5f) * 255.0f) / 255.0f;
    }
  return out;
}

FloatMap random_heights(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  FloatMap m(w, h);
  for (float& v : m.values) v = d(rng);
  return m;
}

void expect_identical(const Image& a, const Image& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    ASSERT_EQ(a.pixels[i], b.pixels[i]) << "value " << i;
}

TEST(NormalMapOptions, DefaultsReproduceTheSheetsMapsBitForBit) {
  for (float strength : {0.0f, 0.5f, 2.5f, 3.5f, 17.0f}) {
    const FloatMap h = random_heights(37, 23, 7);
    NormalMapOptions o;
    o.strength = strength;
    expect_identical(normal_map_from_height(h, o), original_normal_map_from_height(h, strength));
    expect_identical(normal_map_from_height(h, strength),
                     original_normal_map_from_height(h, strength));
  }
  // Smooth heights as well, where neighbours nearly cancel.
  FloatMap smooth(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      smooth.at(x, y) = 0.5f + 0.5f * std::sin(0.3f * static_cast<float>(x)) *
                                   std::cos(0.2f * static_cast<float>(y));
  expect_identical(normal_map_from_height(smooth, NormalMapOptions{}),
                   original_normal_map_from_height(smooth, 2.5f));
  // And the sheet's own height map, at the strengths its scenes use.
  auto asset = read_image(SHADERGRADE_SOURCE_DIR "/exercises/sheet1/assets/bumps-height.png");
  ASSERT_TRUE(asset) << asset.diagnostics().to_string();
  const FloatMap bumps = height_from_image(*asset);
  for (float strength : {2.5f, 3.5f})
    expect_identical(normal_map_from_height(bumps, strength),
                     original_normal_map_from_height(bumps, strength));
}

// A ramp rising along +x by a per texel, away from the wrapped edge.
FloatMap ramp_x(int w, int h, float a) {
  FloatMap m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = a * static_cast<float>(x);
  return m;
}

TEST(NormalMapOptions, RampGivesTheDocumentedTiltWithEveryFilter) {
  const float a = 1.0f / 128.0f;
  const FloatMap ramp = ramp_x(128, 8, a);
  for (SlopeFilter f : {SlopeFilter::sobel, SlopeFilter::scharr, SlopeFilter::central}) {
    NormalMapOptions o;
    o.filter = f;
    o.strength = 3.0f;
    o.bits = 0;
    o.edges = EdgeMode::clamp;
    const Image n = normal_map_from_height(ramp, o);
    const float expected = -std::sin(std::atan(8.0f * o.strength * a));
    for (int y = 0; y < 8; ++y)
      for (int x = 1; x < 127; ++x) {
        ASSERT_NEAR(decode(n.pixel(x, y)[0]), expected, 1e-5) << static_cast<int>(f) << " " << x;
        ASSERT_NEAR(decode(n.pixel(x, y)[1]), 0.0f, 1e-6);
      }
  }
}

TEST(NormalMapOptions, StrengthAndLevelScaleTheSlopeAsDocumented) {
  const float a = 1.0f / 256.0f;
  const FloatMap ramp = ramp_x(64, 4, a);
  auto slope = [&](float strength, float level) {
    NormalMapOptions o;
    o.strength = strength;
    o.level = level;
    o.bits = 0;
    const Image map = normal_map_from_height(ramp, o);  // kept: p points into it
    const float* p = map.pixel(30, 2);
    return -decode(p[0]) / decode(p[2]);  // -nx / nz = 8 k a
  };
  EXPECT_NEAR(slope(1.0f, 0.0f), 8.0f * a, 1e-5);
  EXPECT_NEAR(slope(4.0f, 0.0f), 4.0f * slope(1.0f, 0.0f), 1e-5);
  EXPECT_NEAR(slope(4.0f, 3.0f), 8.0f * a * 2.0f * 4.0f / 9.0f, 1e-5);
}

TEST(NormalMapOptions, InvertingGreenIsTheOtherConvention) {
  const FloatMap h = random_heights(32, 32, 3);
  NormalMapOptions gl, dx, green;
  dx.convention = NormalConvention::directx;
  green.invert_green = true;
  const Image a = normal_map_from_height(h, gl);
  const Image b = normal_map_from_height(h, dx);
  expect_identical(b, normal_map_from_height(h, green));
  for (std::size_t i = 0; i < a.pixels.size(); i += 3) {
    ASSERT_EQ(a.pixels[i], b.pixels[i]);
    ASSERT_NEAR(b.pixels[i + 1], 1.0f - a.pixels[i + 1], 1.01f / 255.0f);
    ASSERT_EQ(a.pixels[i + 2], b.pixels[i + 2]);
  }
  // Both together cancel.
  dx.invert_green = true;
  expect_identical(a, normal_map_from_height(h, dx));
}

TEST(NormalMapOptions, InvertRedAndHeight) {
  const FloatMap h = random_heights(16, 16, 5);
  NormalMapOptions plain, red, height;
  plain.bits = red.bits = height.bits = 0;
  red.invert_red = true;
  height.invert_height = true;
  const Image a = normal_map_from_height(h, plain);
  const Image r = normal_map_from_height(h, red);
  const Image d = normal_map_from_height(h, height);
  for (std::size_t i = 0; i < a.pixels.size(); i += 3) {
    EXPECT_NEAR(r.pixels[i], 1.0f - a.pixels[i], 1e-6);
    EXPECT_NEAR(d.pixels[i], 1.0f - a.pixels[i], 1e-5);
    EXPECT_NEAR(d.pixels[i + 1], 1.0f - a.pixels[i + 1], 1e-5);
  }
}

TEST(NormalMapOptions, TileableHeightsGiveATileableMap) {
  // A periodic height field: shifting it by half a tile shifts the map.
  const int n = 64;
  FloatMap h(n, n), shifted(n, n);
  auto f = [&](int x, int y) {
    const float u = 6.2831853f * static_cast<float>(x) / n,
                v = 6.2831853f * static_cast<float>(y) / n;
    return 0.5f + 0.25f * std::sin(u) + 0.25f * std::cos(2.0f * v + u);
  };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) h.at(x, y) = f(x, y);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) shifted.at(x, y) = h.at((x + n / 2) % n, (y + n / 3) % n);
  for (float blur : {0.0f, 1.5f, -1.0f}) {
    NormalMapOptions o;
    o.blur_sharpen = blur;
    const Image a = normal_map_from_height(h, o);
    const Image b = normal_map_from_height(shifted, o);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(b.pixel(x, y)[c], a.pixel((x + n / 2) % n, (y + n / 3) % n)[c], 1e-6)
              << blur << " at " << x << "," << y;
    // The seam is no seam: the jump across it is like the jumps elsewhere.
    float seam = 0.0f, inside = 0.0f;
    for (int y = 0; y < n; ++y) {
      seam = std::max(seam, std::fabs(a.pixel(0, y)[0] - a.pixel(n - 1, y)[0]));
      inside = std::max(inside, std::fabs(a.pixel(n / 2, y)[0] - a.pixel(n / 2 - 1, y)[0]));
    }
    EXPECT_LE(seam, inside + 2.0f / 255.0f);
  }
  // Clamped edges do make a seam on a map that is not flat at its border.
  NormalMapOptions clamp;
  clamp.edges = EdgeMode::clamp;
  const Image wrapped = normal_map_from_height(ramp_x(16, 4, 1.0f / 16), NormalMapOptions{});
  const Image clamped = normal_map_from_height(ramp_x(16, 4, 1.0f / 16), clamp);
  EXPECT_NE(wrapped.pixel(0, 1)[0], clamped.pixel(0, 1)[0]);
  EXPECT_EQ(wrapped.pixel(8, 1)[0], clamped.pixel(8, 1)[0]);
}

TEST(NormalMapOptions, BlurFlattensAndSharpeningSteepens) {
  const FloatMap h = random_heights(32, 32, 11);
  auto roughness = [&](float blur) {
    NormalMapOptions o;
    o.blur_sharpen = blur;
    o.bits = 0;
    const Image n = normal_map_from_height(h, o);
    double sum = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) sum += 1.0 - decode(n.pixel(x, y)[2]);
    return sum;
  };
  EXPECT_LT(roughness(2.0f), roughness(0.0f));
  EXPECT_GT(roughness(-1.0f), roughness(0.0f));
}

TEST(NormalMapOptions, SixteenBitsRoundsToSixteenBits) {
  const FloatMap h = random_heights(8, 8, 13);
  NormalMapOptions o;
  o.bits = 16;
  const Image n = normal_map_from_height(h, o);
  bool finer = false;
  for (float v : n.pixels) {
    EXPECT_NEAR(v * 65535.0f, std::round(v * 65535.0f), 1e-2);
    finer = finer || std::fabs(v * 255.0f - std::round(v * 255.0f)) > 0.01f;
  }
  EXPECT_TRUE(finer);
}

}  // namespace
}  // namespace sg
