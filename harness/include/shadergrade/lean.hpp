// LEAN mapping textures (Olano & Baker, I3D 2010): the first and second
// moments of the normal map's slopes, with a mip chain built by averaging
// the moments, so that a coarse level knows how much the normals below it
// vary (the variance Sigma = M - B B^T) instead of forgetting it.
#pragma once

#include <utility>
#include <vector>

#include "shadergrade/image.hpp"

namespace sg {

struct LeanOptions {
  int bits = 16;                 // every stored level is rounded to this many bits (16 or 8)
  bool average_normals = false;  // the classic mistake: build the chain by averaging the normals
                                 // (renormalised) and taking moments per level
};

struct LeanTextures {
  float scale = 1.0f;         // s, see packing below
  std::vector<Image> first;   // level 0..n (full chain down to 1x1)
  std::vector<Image> second;  // level 0..n
};

// `normal_map` is an encoded tangent-space normal map (n * 0.5 + 0.5 per channel, as read from a
// PNG or as returned by normal_map_from_height). Packing (affine, so averaging packed values
// averages moments):
//   first:  R = Bx / (2 s) + 0.5,  G = By / (2 s) + 0.5,  B = 0
//   second: R = Bx² / s²,  G = By² / s²,  B = Bx·By / (2 s²) + 0.5
// with B = (nx / nz, ny / nz) of the decoded, normalised normal (nz clamped to >= 1e-3),
// s = max over level 0 of max(|Bx|, |By|), or 1 when that is below 1e-6.
// Level k+1 is the 2x2 box average of level k computed in float (odd sizes: average what the
// footprint covers); each level is then rounded to `bits`.
//
// Level sizes are OpenGL's, max(1, floor(size / 2)), so the chain can be
// uploaded as a complete mipmap. Where level k has an odd width, the last
// column of level k+1 averages three columns of level k (likewise rows), so
// every texel of level k counts. The chain is averaged from the unrounded
// levels, so rounding does not accumulate down the chain.
LeanTextures make_lean_textures(const Image& normal_map, const LeanOptions& options = {});

// The moments of one texel, unpacked: B and M = (Bx², By², Bx·By).
struct LeanMoments {
  float bx = 0, by = 0;
  float mxx = 0, myy = 0, mxy = 0;
  // Sigma = M - B B^T.
  float var_x() const { return mxx - bx * bx; }
  float var_y() const { return myy - by * by; }
  float cov_xy() const { return mxy - bx * by; }
};
LeanMoments unpack_lean(const LeanTextures& lean, int level, int x, int y);

// The mip chain of a normal map that Toksvig's filtering reads: level 0 the
// decoded normals renormalised to unit length, each coarser level the box
// average of the level below (not renormalised, so the normals shorten
// where they spread), all encoded as n * 0.5 + 0.5 and rounded to `bits`.
// Sizes as in make_lean_textures.
std::vector<Image> averaged_normal_chain(const Image& normal_map, int bits = 16);

// The sizes of the mip chain below width x height, OpenGL's rule, level 0 first.
std::vector<std::pair<int, int>> mip_sizes(int width, int height);

}  // namespace sg
