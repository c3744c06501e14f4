// Baking a normal map from a detailed mesh onto a simpler one's UV layout:
// for each texel of the low-poly mesh, the normal of the high-poly surface
// found along the low-poly normal.
#pragma once

#include <cstddef>

#include "shadergrade/image.hpp"
#include "shadergrade/mesh.hpp"
#include "shadergrade/uvspace.hpp"

namespace sg {

enum class BakeSpace { tangent, object };

struct NormalBakeOptions {
  int size = 1024;  // width and height of the map
  BakeSpace space = BakeSpace::tangent;
  // How far from the low-poly surface, each way, a hit counts; 0: 5% of the
  // diagonal of the low-poly mesh's bounding box.
  float max_distance = 0.0f;
};

struct NormalBake {
  Image map;                  // encoded n * 0.5 + 0.5, not rounded; uncovered texels dilated
  std::size_t covered = 0;    // texels that some low-poly triangle covers
  std::size_t missed = 0;     // covered texels whose ray found no high-poly surface (they keep
                              // the low-poly normal)
  float max_distance = 0.0f;  // the distance used
};

// For each covered texel (see rasterize_uv) a ray through its low-poly point
// along the interpolated low-poly normal N, both ways; the hit nearest to the
// point within max_distance gives the high-poly normal there (interpolated
// from its vertex normals), stored in object space or in the low-poly
// tangent frame (T', B', N) of rasterize_uv. Triangles are searched through
// a bounding volume hierarchy.
NormalBake bake_normals(const Mesh& high, const Mesh& low, const NormalBakeOptions& options);

}  // namespace sg
