#include "shadergrade/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace sg {
namespace {

const std::filesystem::path kMeshes =
    std::filesystem::path(SHADERGRADE_SOURCE_DIR) / "tests" / "data" / "meshes";

struct Triangle {
  const Vertex* v[3];
};

Triangle triangle(const Mesh& mesh, std::size_t t) {
  return {{&mesh.vertices[mesh.indices[3 * t]], &mesh.vertices[mesh.indices[3 * t + 1]],
           &mesh.vertices[mesh.indices[3 * t + 2]]}};
}

glm::vec3 face_normal(const Triangle& t) {
  return glm::cross(t.v[1]->position - t.v[0]->position, t.v[2]->position - t.v[0]->position);
}

glm::vec3 mean_normal(const Triangle& t) {
  return t.v[0]->normal + t.v[1]->normal + t.v[2]->normal;
}

glm::vec3 centroid(const Triangle& t) {
  return (t.v[0]->position + t.v[1]->position + t.v[2]->position) / 3.0f;
}

// cross(dP/du, dP/dv) of the triangle: the solution of [e1 e2] = [T B] M with
// M the uv edge matrix is cross(e1, e2) / det(M).
glm::vec3 uv_frame_normal(const Triangle& t) {
  const glm::vec3 e1 = t.v[1]->position - t.v[0]->position;
  const glm::vec3 e2 = t.v[2]->position - t.v[0]->position;
  const glm::vec2 d1 = t.v[1]->uv - t.v[0]->uv;
  const glm::vec2 d2 = t.v[2]->uv - t.v[0]->uv;
  const float det = d1.x * d2.y - d2.x * d1.y;
  return glm::cross(e1, e2) / det;
}

void expect_well_formed(const Mesh& mesh) {
  ASSERT_FALSE(mesh.indices.empty());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
  for (const Vertex& v : mesh.vertices) {
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
  }
}

// Face normal (from the winding) and vertex normals agree on every triangle,
// and none is degenerate.
void expect_ccw_from_outside(const Mesh& mesh) {
  const std::size_t count = mesh.indices.size() / 3;
  for (std::size_t t = 0; t < count; ++t) {
    const Triangle tri = triangle(mesh, t);
    const glm::vec3 n = face_normal(tri);
    ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle " << t;
    EXPECT_GT(glm::dot(glm::normalize(n), glm::normalize(mean_normal(tri))), 0.5f)
        << "triangle " << t << " winds clockwise seen from outside";
  }
}

// cross(dP/du, dP/dv) . N > 0 on every triangle (< 0 where `mirrored` says so).
template <class Mirrored>
void expect_uv_frame(const Mesh& mesh, Mirrored mirrored) {
  const std::size_t count = mesh.indices.size() / 3;
  int checked = 0;
  for (std::size_t t = 0; t < count; ++t) {
    const Triangle tri = triangle(mesh, t);
    const glm::vec3 frame = uv_frame_normal(tri);
    ASSERT_TRUE(std::isfinite(frame.x)) << "triangle " << t << " has degenerate uvs";
    const float side = glm::dot(frame, mean_normal(tri));
    if (mirrored(tri)) {
      EXPECT_LT(side, 0.0f) << "triangle " << t << " should have a mirrored uv frame";
    } else {
      EXPECT_GT(side, 0.0f) << "triangle " << t << " has a left-handed uv frame";
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

void expect_uv_frame(const Mesh& mesh) {
  expect_uv_frame(mesh, [](const Triangle&) { return false; });
}

// No triangle spans a uv jump: its uv edges are small against the full range.
void expect_no_uv_jump(const Mesh& mesh, float max_du, float max_dv) {
  const std::size_t count = mesh.indices.size() / 3;
  for (std::size_t t = 0; t < count; ++t) {
    const Triangle tri = triangle(mesh, t);
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 d = tri.v[(k + 1) % 3]->uv - tri.v[k]->uv;
      EXPECT_LE(std::abs(d.x), max_du + 1e-6f) << "triangle " << t;
      EXPECT_LE(std::abs(d.y), max_dv + 1e-6f) << "triangle " << t;
    }
  }
}

TEST(Sphere, CountsFollowSegmentsAndRings) {
  for (auto [segments, rings] : {std::pair{64, 32}, {3, 2}, {7, 5}}) {
    const Mesh mesh = make_sphere(segments, rings);
    EXPECT_EQ(mesh.vertices.size(), static_cast<std::size_t>((segments + 1) * (rings + 1)));
    // Two triangles per cell except one at each pole.
    EXPECT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * segments * (rings - 1)));
  }
}

TEST(Sphere, NormalsAreUnitPositions) {
  const Mesh mesh = make_sphere(64, 32);
  expect_well_formed(mesh);
  for (const Vertex& v : mesh.vertices) {
    EXPECT_EQ(v.normal, v.position);
    EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
  }
}

TEST(Sphere, UvRunsAroundAndPoleToPole) {
  const Mesh mesh = make_sphere(16, 8);
  float min_v = 1, max_v = 0, min_u = 1, max_u = 0;
  for (const Vertex& v : mesh.vertices) {
    min_u = std::min(min_u, v.uv.x);
    max_u = std::max(max_u, v.uv.x);
    min_v = std::min(min_v, v.uv.y);
    max_v = std::max(max_v, v.uv.y);
    if (v.uv.y == 0.0f) {
      EXPECT_EQ(v.position.y, -1.0f);  // v = 0 at the south pole
    }
    if (v.uv.y == 1.0f) {
      EXPECT_EQ(v.position.y, 1.0f);
    }
  }
  EXPECT_EQ(min_u, 0.0f);
  EXPECT_EQ(max_u, 1.0f);
  EXPECT_EQ(min_v, 0.0f);
  EXPECT_EQ(max_v, 1.0f);
  expect_no_uv_jump(mesh, 1.0f / 16, 1.0f / 8);
}

TEST(Sphere, WindsCounterClockwiseWithRightHandedUv) {
  const Mesh mesh = make_sphere(24, 12);
  expect_ccw_from_outside(mesh);
  expect_uv_frame(mesh);
}

TEST(Sphere, MirroredHalfHasLeftHandedUv) {
  for (int segments : {24, 7}) {  // odd counts are rounded up to keep the fold on a column
    const Mesh mesh = make_sphere(segments, 12, /*mirror_u=*/true);
    expect_well_formed(mesh);
    expect_ccw_from_outside(mesh);
    float max_u = 0;
    for (const Vertex& v : mesh.vertices) max_u = std::max(max_u, v.uv.x);
    EXPECT_EQ(max_u, 1.0f);
    // u = 0 on both sides of the seam: no triangle sees a jump.
    expect_no_uv_jump(mesh, 2.0f / 8, 1.0f / 12);
    // u rises on the -z half and falls on the +z half.
    expect_uv_frame(mesh, [](const Triangle& t) { return centroid(t).z > 0.0f; });
  }
}

TEST(Torus, CountsWindingAndUv) {
  const Mesh mesh = make_torus(1.0f, 0.3f, 32, 16);
  expect_well_formed(mesh);
  EXPECT_EQ(mesh.vertices.size(), 33u * 17u);
  EXPECT_EQ(mesh.indices.size(), 6u * 32u * 16u);
  expect_ccw_from_outside(mesh);
  expect_uv_frame(mesh);
  expect_no_uv_jump(mesh, 1.0f / 32, 1.0f / 16);
  for (const Vertex& v : mesh.vertices) {
    // The normal points from the tube's centre line to the surface.
    const glm::vec3 ring = glm::normalize(glm::vec3(v.position.x, 0, v.position.z));
    EXPECT_NEAR(glm::length(v.position - (ring + 0.3f * v.normal)), 0.0f, 1e-5f);
  }
}

TEST(Plane, FacesUpWithUAlongXAndVAlongMinusZ) {
  const Mesh mesh = make_plane(2.0f, 4, 3.0f);
  expect_well_formed(mesh);
  EXPECT_EQ(mesh.vertices.size(), 25u);
  EXPECT_EQ(mesh.indices.size(), 6u * 16u);
  expect_ccw_from_outside(mesh);
  expect_uv_frame(mesh);
  for (const Vertex& v : mesh.vertices) {
    EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    EXPECT_EQ(v.position.y, 0.0f);
    EXPECT_NEAR(v.uv.x, (v.position.x + 1.0f) / 2.0f * 3.0f, 1e-5f);
    EXPECT_NEAR(v.uv.y, (1.0f - v.position.z) / 2.0f * 3.0f, 1e-5f);
  }
  // Winding seen from above (+y): counter-clockwise means face normal +y.
  EXPECT_GT(face_normal(triangle(mesh, 0)).y, 0.0f);
}

TEST(Cube, TwentyFourVerticesTwelveTriangles) {
  const Mesh mesh = make_cube(2.0f);
  expect_well_formed(mesh);
  EXPECT_EQ(mesh.vertices.size(), 24u);
  EXPECT_EQ(mesh.indices.size(), 36u);
  expect_ccw_from_outside(mesh);
  expect_uv_frame(mesh);
  for (const Vertex& v : mesh.vertices) {
    EXPECT_TRUE(v.uv.x == 0.0f || v.uv.x == 1.0f);
    EXPECT_TRUE(v.uv.y == 0.0f || v.uv.y == 1.0f);
    EXPECT_EQ(std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}),
              1.0f);
    // Face normal: the axis on which the vertex sits on the surface.
    EXPECT_EQ(glm::dot(v.position, v.normal), 1.0f);
  }
  // Six distinct face normals.
  int faces_seen = 0;
  for (std::size_t f = 0; f < 6; ++f) {
    for (std::size_t g = 0; g < f; ++g)
      EXPECT_NE(mesh.vertices[4 * f].normal, mesh.vertices[4 * g].normal);
    ++faces_seen;
  }
  EXPECT_EQ(faces_seen, 6);
}

TEST(Obj, LoadsQuadWithNormalsAndUvs) {
  const Result<Mesh> mesh = load_obj(kMeshes / "quad_with_normals.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.diagnostics().to_string();
  EXPECT_TRUE(mesh.diagnostics().empty()) << mesh.diagnostics().to_string();
  EXPECT_EQ(mesh->vertices.size(), 4u);
  EXPECT_EQ(mesh->indices.size(), 6u);  // the quad is fanned into two triangles
  for (const Vertex& v : mesh->vertices) {
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));  // normalised from (0, 0, 2)
    EXPECT_EQ(v.uv, glm::vec2(v.position.x, v.position.y));
  }
  expect_ccw_from_outside(*mesh);
  expect_uv_frame(*mesh);
}

TEST(Obj, ComputesMissingNormals) {
  const Result<Mesh> mesh = load_obj(kMeshes / "tetra_no_normals.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.diagnostics().to_string();
  expect_well_formed(*mesh);
  EXPECT_EQ(mesh->vertices.size(), 4u);  // shared corners stay shared
  EXPECT_EQ(mesh->indices.size(), 12u);
  expect_ccw_from_outside(*mesh);
  const glm::vec3 center(0.25f);
  for (const Vertex& v : mesh->vertices) {
    EXPECT_EQ(v.uv, glm::vec2(0.0f));
    EXPECT_GT(glm::dot(v.normal, v.position - center), 0.0f) << "normal points inwards";
  }
  // The apex at the origin touches three right triangles of equal area, whose
  // normals are -x, -y, -z: the average is along -(1, 1, 1).
  for (const Vertex& v : mesh->vertices) {
    if (v.position == glm::vec3(0.0f)) {
      EXPECT_NEAR(glm::distance(v.normal, glm::vec3(-1.0f) / std::sqrt(3.0f)), 0.0f, 1e-6f);
    }
  }
}

TEST(Obj, LoadsTheExerciseKnot) {
  const Result<Mesh> mesh =
      load_obj(std::filesystem::path(SHADERGRADE_SOURCE_DIR) / "exercises/sheet1/assets/knot.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.diagnostics().to_string();
  expect_well_formed(*mesh);
  EXPECT_GT(mesh->indices.size(), 3000u);
}

TEST(Obj, MissingFileNamesThePath) {
  const std::filesystem::path path = kMeshes / "does_not_exist.obj";
  const Result<Mesh> mesh = load_obj(path);
  ASSERT_FALSE(mesh.ok());
  ASSERT_TRUE(mesh.diagnostics().has_errors());
  EXPECT_EQ(mesh.diagnostics().items()[0].file, path.string());
  EXPECT_NE(mesh.diagnostics().items()[0].message.find("No such file"), std::string::npos)
      << mesh.diagnostics().to_string();
}

TEST(Obj, MalformedFaceGivesPathAndLine) {
  const std::filesystem::path path = kMeshes / "bad_zero_index.obj";
  const Result<Mesh> mesh = load_obj(path);
  ASSERT_FALSE(mesh.ok());
  ASSERT_FALSE(mesh.diagnostics().empty());
  const Diagnostic& d = mesh.diagnostics().items()[0];
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.file, path.string());
  EXPECT_EQ(d.line, 6) << d.to_string();
}

TEST(Obj, IndexPastTheEndGivesPathAndLine) {
  const std::filesystem::path path = kMeshes / "bad_index_out_of_range.obj";
  const Result<Mesh> mesh = load_obj(path);
  ASSERT_FALSE(mesh.ok());
  ASSERT_EQ(mesh.diagnostics().size(), 1u) << mesh.diagnostics().to_string();
  const Diagnostic& d = mesh.diagnostics().items()[0];
  EXPECT_EQ(d.file, path.string());
  EXPECT_EQ(d.line, 7) << d.to_string();
  EXPECT_NE(d.message.find("vertex 4"), std::string::npos) << d.message;
}

TEST(Obj, FileWithoutFacesIsAnError) {
  const std::filesystem::path path =
      std::filesystem::path(testing::TempDir()) / "sg_mesh_test_no_faces.obj";
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\n";
  }
  const Result<Mesh> mesh = load_obj(path);
  EXPECT_FALSE(mesh.ok());
  ASSERT_FALSE(mesh.diagnostics().empty());
  EXPECT_EQ(mesh.diagnostics().items()[0].file, path.string());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sg
