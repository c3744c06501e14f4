#include "shadergrade/normalbake.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sg {
namespace {

glm::vec3 decode(const float* p) { return glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f; }

// The square [-1, 1]² of the xz plane facing +y with a round bump of height
// 0.1 at the origin, `n` cells per side, with the surface's exact normals.
float bump(float x, float z) { return 0.1f * std::exp(-(x * x + z * z) / 0.08f); }

Mesh bumpy_plane(int n) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(n);
      const float z = 1.0f - 2.0f * static_cast<float>(j) / static_cast<float>(n);
      const float h = bump(x, z);
      const float dx = h * (-2.0f * x / 0.08f), dz = h * (-2.0f * z / 0.08f);
      const glm::vec2 uv((x + 1.0f) / 2.0f, (z - 1.0f) / -2.0f);
      mesh.vertices.push_back({glm::vec3(x, h, z), glm::normalize(glm::vec3(-dx, 1.0f, -dz)), uv});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(n + 1) + 1,
                 d = a + static_cast<std::uint32_t>(n + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  return mesh;
}

TEST(NormalBake, SphereOntoSphereGivesTheSmoothSphere) {
  const Mesh high = make_sphere(128, 64);
  const Mesh low = make_sphere(12, 6);
  NormalBakeOptions o;
  o.size = 64;
  o.space = BakeSpace::object;
  const NormalBake object = bake_normals(high, low, o);
  // Half of each pole ring (one in six) lies outside the pole triangles.
  EXPECT_GT(object.covered, 64u * 64u * 8 / 10);
  EXPECT_EQ(object.missed, 0u);
  const SurfaceMap surface = rasterize_uv(low, 64, 64);
  o.space = BakeSpace::tangent;
  const NormalBake tangent = bake_normals(high, low, o);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const SurfaceSample& s = surface.at(x, y);
      if (!s.covered) continue;
      // The high sphere's normal is its point's direction; the ray from the
      // low sphere's point along its normal meets it nearly straight out.
      const glm::vec3 n = decode(object.map.pixel(x, y));
      const glm::vec3 hit =
          glm::normalize(s.position + s.normal * (1.0f - glm::length(s.position)));
      ASSERT_GT(glm::dot(n, hit), 0.999f) << x << "," << y;
      // In tangent space that is close to straight up, tilting where the low
      // sphere's interpolated normal strays from the point's direction.
      const glm::vec3 t = decode(tangent.map.pixel(x, y));
      ASSERT_GT(t.z, 0.97f) << x << "," << y;
      // The two spaces hold the same normal.
      const glm::vec3 back = s.tangent * t.x + s.bitangent * t.y + s.normal * t.z;
      ASSERT_GT(glm::dot(back, n), 0.9999f);
    }
}

TEST(NormalBake, BumpOnAPlaneTiltsAwayFromItsTop) {
  const Mesh high = bumpy_plane(128);
  const Mesh low = make_plane(2.0f, 1);
  NormalBakeOptions o;
  o.size = 64;
  const NormalBake bake = bake_normals(high, low, o);
  EXPECT_EQ(bake.covered, 64u * 64u);
  EXPECT_EQ(bake.missed, 0u);
  // Texel centres at x = 0 (the top), x = 0.2 (the slope towards +x, where
  // the bump falls), and far out.
  const glm::vec3 top = decode(bake.map.pixel(32, 32));
  EXPECT_GT(top.z, 0.95f);
  const glm::vec3 east = decode(bake.map.pixel(38, 31));  // x = 0.2, z = 0
  // The bump's normal there: normalize(0.303, 1, 0).
  EXPECT_NEAR(east.x, 0.29f, 0.02f);
  EXPECT_NEAR(east.y, 0.0f, 0.1f);
  const glm::vec3 north = decode(bake.map.pixel(32, 25));  // v up the image is -z on the plane
  EXPECT_NEAR(north.y, 0.29f, 0.02f);
  const glm::vec3 far = decode(bake.map.pixel(2, 2));
  EXPECT_GT(far.z, 0.999f);
}

TEST(NormalBake, NothingWithinReachKeepsTheLowNormal) {
  Mesh high = make_plane(2.0f, 4);
  for (Vertex& v : high.vertices) {
    v.position.y += 1.0f;  // a metre above the low plane
    v.normal = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
  }
  const Mesh low = make_plane(2.0f, 1);
  NormalBakeOptions o;
  o.size = 16;
  o.max_distance = 0.5f;
  const NormalBake missed = bake_normals(high, low, o);
  EXPECT_EQ(missed.missed, missed.covered);
  EXPECT_NEAR(decode(missed.map.pixel(8, 8)).z, 1.0f, 1e-6);
  o.max_distance = 1.5f;
  const NormalBake reached = bake_normals(high, low, o);
  EXPECT_EQ(reached.missed, 0u);
  EXPECT_NEAR(decode(reached.map.pixel(8, 8)).x, std::sqrt(0.5f), 1e-5);
}

}  // namespace
}  // namespace sg
