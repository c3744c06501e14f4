// A mesh's surface laid out in its UV space: per texel the point, normal and
// tangent frame that the texel stands for, for converting normal maps
// between tangent and object space and for baking them.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "shadergrade/image.hpp"
#include "shadergrade/mesh.hpp"

namespace sg {

// What one texel of a texture shows on the mesh.
struct SurfaceSample {
  bool covered = false;  // some triangle holds the texel's centre
  int triangle = -1;     // its first index in Mesh::indices / 3
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};     // interpolated vertex normal, renormalised
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};    // unit, perpendicular to normal, along increasing u
  glm::vec3 bitangent{0.0f, 1.0f, 0.0f};  // sign * cross(normal, tangent), along increasing v
};

struct SurfaceMap {
  int width = 0;
  int height = 0;
  std::vector<SurfaceSample> samples;
  SurfaceSample& at(int x, int y) { return samples[static_cast<std::size_t>(y) * width + x]; }
  const SurfaceSample& at(int x, int y) const {
    return samples[static_cast<std::size_t>(y) * width + x];
  }
  std::size_t covered_count() const;
};

// Rasterises every triangle in UV space: texel (x, y) stands for its centre,
// uv = ((x + 0.5) / width, 1 - (y + 0.5) / height) (row 0 at v = 1, as image
// files and Sheet 1's normal maps have it). UVs outside [0, 1] are not
// wrapped; where triangles overlap in UV space the later one wins.
//
// The tangent frame: per triangle, with edges dp1 = p1 - p0, dp2 = p2 - p0
// and their uv differences (du1, dv1), (du2, dv2), det = du1 dv2 - du2 dv1,
//   T = (dp1 dv2 - dp2 dv1) / det,  B = (dp2 du1 - dp1 du2) / det
// (the derivatives dp/du and dp/dv). Per texel, with N the interpolated
// vertex normal, T' = normalize(T - N (N.T)) and B' = sign cross(N, T'),
// sign = sign(N . (T x B)): negative where the UVs wind the other way round
// than the positions, i.e. where they are mirrored.
SurfaceMap rasterize_uv(const Mesh& mesh, int width, int height);

// Decodes (2 rgb - 1) a normal map in one frame and encodes (n * 0.5 + 0.5)
// it in the other, texel by texel: object = normalize(T' x + B' y + N z),
// tangent = normalize(T'.n, B'.n, N.n). Texels no triangle covers are filled
// by dilate(). Values are not rounded. The map must have the surface map's
// size.
Image tangent_to_object(const Image& tangent_map, const SurfaceMap& surface);
Image object_to_tangent(const Image& object_map, const SurfaceMap& surface);

// Gives each texel no triangle covers the value of the nearest covered one
// (nearest along a breadth-first front over the 8 neighbours), so that
// bilinear and mip filtering near a UV seam do not blend in the background.
// Does nothing when no texel is covered.
void dilate(Image& image, const SurfaceMap& surface);

}  // namespace sg
