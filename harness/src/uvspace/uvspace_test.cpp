#include "shadergrade/uvspace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sg {
namespace {

glm::vec3 decode(const float* p) { return glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f; }

Image flat_tangent_map(int w, int h) {
  Image m(w, h);
  for (int i = 0; i < w * h; ++i) {
    m.pixels[static_cast<std::size_t>(i) * 3] = 0.5f;
    m.pixels[static_cast<std::size_t>(i) * 3 + 1] = 0.5f;
    m.pixels[static_cast<std::size_t>(i) * 3 + 2] = 1.0f;
  }
  return m;
}

void round_to_8_bits(Image& image) {
  for (float& v : image.pixels) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
}

TEST(UvSpace, SphereIsCoveredAndItsFramesAreOrthonormal) {
  const SurfaceMap map = rasterize_uv(make_sphere(32, 16), 128, 64);
  // The pole cells are triangles that leave half of each pole row (one ring
  // of 16) uncovered: 1/16 of the map.
  EXPECT_GT(map.covered_count(), map.samples.size() * 92 / 100);
  for (const SurfaceSample& s : map.samples) {
    if (!s.covered) continue;
    ASSERT_NEAR(glm::length(s.normal), 1.0f, 1e-5);
    ASSERT_NEAR(glm::length(s.tangent), 1.0f, 1e-5);
    ASSERT_NEAR(glm::length(s.bitangent), 1.0f, 1e-5);
    ASSERT_NEAR(glm::dot(s.normal, s.tangent), 0.0f, 1e-5);
    ASSERT_NEAR(glm::dot(s.normal, s.bitangent), 0.0f, 1e-5);
    // The unit sphere's normal is its position, nearly, between the vertices.
    ASSERT_GT(glm::dot(s.normal, glm::normalize(s.position)), 0.99f);
  }
}

// The frame follows the texture: T along increasing u (to the right in the
// image), B along increasing v (up the image), also where the UVs are mirrored.
TEST(UvSpace, FrameFollowsUAndVAlsoWhereMirrored) {
  for (bool mirror : {false, true}) {
    const Mesh sphere = make_sphere(32, 16, mirror);
    const SurfaceMap map = rasterize_uv(sphere, 128, 64);
    int checked = 0, mirrored = 0;
    for (int y = 4; y < 60; ++y)
      for (int x = 0; x + 1 < 128; ++x) {
        const SurfaceSample& s = map.at(x, y);
        const SurfaceSample& right = map.at(x + 1, y);
        const SurfaceSample& up = map.at(x, y - 1);
        if (!s.covered || !right.covered || !up.covered) continue;
        ASSERT_GT(glm::dot(right.position - s.position, s.tangent), 0.0f) << x << "," << y;
        ASSERT_GT(glm::dot(up.position - s.position, s.bitangent), 0.0f) << x << "," << y;
        mirrored += glm::dot(glm::cross(s.tangent, s.bitangent), s.normal) < 0.0f ? 1 : 0;
        ++checked;
      }
    EXPECT_GT(checked, 5000);
    if (mirror) {
      // Each texel holds one half of the sphere; the other half folds back onto it.
      EXPECT_GT(mirrored, checked / 4);
    } else {
      EXPECT_EQ(mirrored, 0);
    }
  }
}

TEST(UvSpace, FlatTangentMapIsTheInterpolatedNormalInObjectSpace) {
  const SurfaceMap map = rasterize_uv(make_sphere(24, 12), 96, 48);
  const Image object = tangent_to_object(flat_tangent_map(96, 48), map);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 96; ++x) {
      const SurfaceSample& s = map.at(x, y);
      if (!s.covered) continue;
      const glm::vec3 n = decode(object.pixel(x, y));
      ASSERT_NEAR(n.x, s.normal.x, 1e-5);
      ASSERT_NEAR(n.y, s.normal.y, 1e-5);
      ASSERT_NEAR(n.z, s.normal.z, 1e-5);
    }
}

TEST(UvSpace, ToObjectAndBackRoundTripsWithinEightBits) {
  for (bool mirror : {false, true}) {
    const SurfaceMap map = rasterize_uv(make_sphere(32, 16, mirror), 128, 64);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> d(-0.6f, 0.6f);
    Image tangent(128, 64);
    for (int i = 0; i < 128 * 64; ++i) {
      glm::vec3 n = glm::normalize(glm::vec3(d(rng), d(rng), 1.0f));
      for (int c = 0; c < 3; ++c)
        tangent.pixels[static_cast<std::size_t>(i) * 3 + c] = n[c] * 0.5f + 0.5f;
    }
    round_to_8_bits(tangent);
    Image object = tangent_to_object(tangent, map);
    round_to_8_bits(object);
    Image back = object_to_tangent(object, map);
    round_to_8_bits(back);
    float worst = 0.0f;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 128; ++x) {
        if (!map.at(x, y).covered) continue;
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::fabs(back.pixel(x, y)[c] - tangent.pixel(x, y)[c]));
      }
    // One rounding on the way there and one back: two steps of 1/255 at most.
    EXPECT_LE(worst, 2.0f / 255.0f + 1e-6f) << (mirror ? "mirrored" : "plain");
  }
}

TEST(UvSpace, UncoveredTexelsTakeTheNearestCoveredValue) {
  // One triangle in the lower left half of the UV square.
  Mesh mesh;
  for (const glm::vec2 uv : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1)})
    mesh.vertices.push_back({glm::vec3(uv, 0.0f), glm::vec3(0, 0, 1), uv});
  mesh.indices = {0, 1, 2};
  const SurfaceMap map = rasterize_uv(mesh, 16, 16);
  Image image(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      if (map.at(x, y).covered) image.pixel(x, y)[0] = static_cast<float>(x + 1);
  dilate(image, map);
  // The covered texels are those with x <= y; the nearest one to an
  // uncovered (x, y) lies on the diagonal, near ((x + y) / 2, (x + y) / 2).
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      ASSERT_EQ(map.at(x, y).covered, x <= y) << x << "," << y;
      if (x <= y) continue;
      const float from = image.pixel(x, y)[0] - 1.0f;
      EXPECT_GE(from, static_cast<float>(y) - 0.5f) << x << "," << y;
      EXPECT_LE(from, static_cast<float>(x) + 0.5f) << x << "," << y;
    }
}

TEST(UvSpace, TangentFrameOfAPlaneIsUAndV) {
  const SurfaceMap map = rasterize_uv(make_plane(2.0f, 2), 8, 8);
  ASSERT_EQ(map.covered_count(), 64u);
  const SurfaceSample& s = map.at(3, 3);
  EXPECT_NEAR(s.tangent.x, 1.0f, 1e-6);     // u along +x
  EXPECT_NEAR(s.bitangent.z, -1.0f, 1e-6);  // v along -z
  EXPECT_NEAR(s.normal.y, 1.0f, 1e-6);
}

}  // namespace
}  // namespace sg
