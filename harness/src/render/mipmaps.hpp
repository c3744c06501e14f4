// Mipmap levels computed on the CPU for 8- and 16-bit RGB textures.
//
// glGenerateMipmap would do, but llvmpipe runs it through its blitter, whose
// shaders are JIT-compiled on first use (about 130 ms of CPU, more than a
// whole scene), and each driver filters in its own way. Computing the levels
// here costs about a millisecond for 256x256 and gives llvmpipe and softpipe
// the same texels.
#pragma once

#include <cstdint>
#include <vector>

namespace sg::render {

template <class Texel>
struct BasicMipLevel {
  int width = 0;
  int height = 0;
  std::vector<Texel> texels;  // RGB, rows bottom-up like level 0
};
using MipLevel = BasicMipLevel<unsigned char>;
using MipLevel16 = BasicMipLevel<std::uint16_t>;

// Levels 1 to n (down to 1x1) below an RGB8 base level of width x height.
// Each level halves the previous one (rounding down, at least 1), and each
// texel is the exact box-filter average of the area it covers in the level
// above: two texels per axis for even sizes, a weighted three for odd ones.
// Levels are filtered from each other in float and rounded to 8 bits each.
std::vector<MipLevel> build_mip_chain(const unsigned char* base, int width, int height);

// The same for a 16-bit (GL_RGB16) base level, each level rounded to 16 bits.
std::vector<MipLevel16> build_mip_chain(const std::uint16_t* base, int width, int height);

}  // namespace sg::render
