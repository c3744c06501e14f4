#include "render/mipmaps.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sg::render {

namespace {

struct Tap {
  int index;
  float weight;
};

// For each destination coordinate, the source coordinates its cell covers
// and the fraction of the cell each contributes.
std::vector<std::vector<Tap>> box_taps(int source, int destination) {
  std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(destination));
  const double scale = static_cast<double>(source) / destination;
  for (int d = 0; d < destination; ++d) {
    const double begin = d * scale;
    const double end = (d + 1) * scale;
    for (int s = static_cast<int>(std::floor(begin)); s < source && s < end; ++s) {
      const double overlap = std::min<double>(end, s + 1) - std::max<double>(begin, s);
      if (overlap > 0.0)
        taps[static_cast<std::size_t>(d)].push_back({s, static_cast<float>(overlap / scale)});
    }
  }
  return taps;
}

// One level from the previous, both float RGB.
std::vector<float> downsample(const std::vector<float>& source, int sw, int sh, int dw, int dh) {
  const auto x_taps = box_taps(sw, dw);
  const auto y_taps = box_taps(sh, dh);
  // Separable: rows first (sh x dw), then columns.
  std::vector<float> rows(static_cast<std::size_t>(sh) * dw * 3, 0.0f);
  for (int y = 0; y < sh; ++y) {
    for (int x = 0; x < dw; ++x) {
      float* out = &rows[(static_cast<std::size_t>(y) * dw + x) * 3];
      for (const Tap& tap : x_taps[static_cast<std::size_t>(x)]) {
        const float* in = &source[(static_cast<std::size_t>(y) * sw + tap.index) * 3];
        for (int c = 0; c < 3; ++c) out[c] += tap.weight * in[c];
      }
    }
  }
  std::vector<float> result(static_cast<std::size_t>(dh) * dw * 3, 0.0f);
  for (int y = 0; y < dh; ++y) {
    for (const Tap& tap : y_taps[static_cast<std::size_t>(y)]) {
      const float* in = &rows[static_cast<std::size_t>(tap.index) * dw * 3];
      float* out = &result[static_cast<std::size_t>(y) * dw * 3];
      for (int i = 0; i < dw * 3; ++i) out[i] += tap.weight * in[i];
    }
  }
  return result;
}

template <class Texel>
std::vector<BasicMipLevel<Texel>> build_chain(const Texel* base, int width, int height,
                                              float max_value) {
  std::vector<BasicMipLevel<Texel>> levels;
  if (base == nullptr || width < 1 || height < 1) return levels;
  std::vector<float> current(base, base + static_cast<std::size_t>(width) * height * 3);
  int w = width, h = height;
  while (w > 1 || h > 1) {
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    current = downsample(current, w, h, nw, nh);
    BasicMipLevel<Texel> level;
    level.width = nw;
    level.height = nh;
    level.texels.resize(current.size());
    for (std::size_t i = 0; i < current.size(); ++i) {
      // Values stay within [0, max_value]: the weights sum to one.
      level.texels[i] = static_cast<Texel>(std::min(max_value, current[i] + 0.5f));
    }
    levels.push_back(std::move(level));
    w = nw;
    h = nh;
  }
  return levels;
}

}  // namespace

std::vector<MipLevel> build_mip_chain(const unsigned char* base, int width, int height) {
  return build_chain(base, width, height, 255.0f);
}

std::vector<MipLevel16> build_mip_chain(const std::uint16_t* base, int width, int height) {
  return build_chain(base, width, height, 65535.0f);
}

}  // namespace sg::render
