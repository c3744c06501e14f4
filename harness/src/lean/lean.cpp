#include "shadergrade/lean.hpp"

#include <algorithm>
#include <cmath>

namespace sg {

namespace {

// The decoded, normalised normal of an encoded texel.
void decode_normal(const float* p, float n[3]) {
  float len = 0.0f;
  for (int c = 0; c < 3; ++c) {
    n[c] = p[c] * 2.0f - 1.0f;
    len += n[c] * n[c];
  }
  len = std::sqrt(len);
  if (len > 0.0f) {
    for (int c = 0; c < 3; ++c) n[c] /= len;
  } else {
    n[0] = n[1] = 0.0f;
    n[2] = 1.0f;
  }
}

// Slopes B = (nx / nz, ny / nz), nz clamped so that grazing normals stay finite.
void slopes(const float n[3], float& bx, float& by) {
  const float z = std::max(n[2], 1e-3f);
  bx = n[0] / z;
  by = n[1] / z;
}

void pack(float bx, float by, float s, float* first, float* second) {
  first[0] = bx / (2.0f * s) + 0.5f;
  first[1] = by / (2.0f * s) + 0.5f;
  first[2] = 0.0f;
  const float s2 = s * s;
  second[0] = bx * bx / s2;
  second[1] = by * by / s2;
  second[2] = bx * by / (2.0f * s2) + 0.5f;
}

// The source range [lo, hi] of destination index i: two texels, three for
// the last one of an odd size, one where the size is already 1.
void footprint(int i, int src, int dst, int& lo, int& hi) {
  lo = std::min(2 * i, src - 1);
  hi = (i == dst - 1) ? src - 1 : 2 * i + 1;
}

// One level down: the box average of each texel's footprint.
Image box_down(const Image& in, int w, int h) {
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    int y0, y1;
    footprint(y, in.height, h, y0, y1);
    for (int x = 0; x < w; ++x) {
      int x0, x1;
      footprint(x, in.width, w, x0, x1);
      float sum[3] = {0, 0, 0};
      for (int sy = y0; sy <= y1; ++sy)
        for (int sx = x0; sx <= x1; ++sx) {
          const float* p = in.pixel(sx, sy);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      const float count = static_cast<float>((x1 - x0 + 1) * (y1 - y0 + 1));
      float* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = sum[c] / count;
    }
  }
  return out;
}

Image rounded(const Image& in, int bits) {
  Image out = in;
  const float levels = bits <= 8 ? 255.0f : 65535.0f;
  for (float& v : out.pixels) v = std::round(std::clamp(v, 0.0f, 1.0f) * levels) / levels;
  return out;
}

}  // namespace

std::vector<std::pair<int, int>> mip_sizes(int width, int height) {
  std::vector<std::pair<int, int>> sizes{{width, height}};
  while (width > 1 || height > 1) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    sizes.emplace_back(width, height);
  }
  return sizes;
}

LeanTextures make_lean_textures(const Image& normal_map, const LeanOptions& options) {
  LeanTextures lean;
  if (normal_map.empty()) return lean;
  const int w = normal_map.width, h = normal_map.height;
  const std::size_t count = static_cast<std::size_t>(w) * h;

  // Level 0's normals (kept for the averaged-normals chain) and slopes.
  Image normals(w, h);
  std::vector<float> bx(count), by(count);
  float max_slope = 0.0f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* n = normals.pixel(x, y);
      decode_normal(normal_map.pixel(x, y), n);
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      slopes(n, bx[i], by[i]);
      max_slope = std::max({max_slope, std::fabs(bx[i]), std::fabs(by[i])});
    }
  const float s = max_slope < 1e-6f ? 1.0f : max_slope;
  lean.scale = s;

  const auto sizes = mip_sizes(w, h);
  Image first(w, h), second(w, h);
  for (std::size_t i = 0; i < count; ++i)
    pack(bx[i], by[i], s, &first.pixels[i * 3], &second.pixels[i * 3]);

  for (std::size_t level = 0; level < sizes.size(); ++level) {
    if (level > 0) {
      const auto [lw, lh] = sizes[level];
      if (options.average_normals) {
        // The mistake: the moments of the averaged, renormalised normal,
        // whose spread is lost. (Renormalised in place: the next level
        // averages these, as a mip chain of normals would.)
        normals = box_down(normals, lw, lh);
        first = Image(lw, lh);
        second = Image(lw, lh);
        for (int y = 0; y < lh; ++y)
          for (int x = 0; x < lw; ++x) {
            float* n = normals.pixel(x, y);
            const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len > 0.0f)
              for (int c = 0; c < 3; ++c) n[c] /= len;
            float sx, sy;
            slopes(n, sx, sy);
            pack(sx, sy, s, first.pixel(x, y), second.pixel(x, y));
          }
      } else {
        first = box_down(first, lw, lh);
        second = box_down(second, lw, lh);
      }
    }
    lean.first.push_back(rounded(first, options.bits));
    lean.second.push_back(rounded(second, options.bits));
  }
  return lean;
}

std::vector<Image> averaged_normal_chain(const Image& normal_map, int bits) {
  std::vector<Image> chain;
  if (normal_map.empty()) return chain;
  // Encoding is affine, so averaging encoded unit normals averages the normals.
  Image level(normal_map.width, normal_map.height);
  for (int y = 0; y < level.height; ++y)
    for (int x = 0; x < level.width; ++x) {
      float n[3];
      decode_normal(normal_map.pixel(x, y), n);
      float* q = level.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = n[c] * 0.5f + 0.5f;
    }
  const auto sizes = mip_sizes(level.width, level.height);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (i > 0) level = box_down(level, sizes[i].first, sizes[i].second);
    chain.push_back(rounded(level, bits));
  }
  return chain;
}

LeanMoments unpack_lean(const LeanTextures& lean, int level, int x, int y) {
  const float s = lean.scale;
  const float* f = lean.first[static_cast<std::size_t>(level)].pixel(x, y);
  const float* m = lean.second[static_cast<std::size_t>(level)].pixel(x, y);
  LeanMoments out;
  out.bx = (f[0] - 0.5f) * 2.0f * s;
  out.by = (f[1] - 0.5f) * 2.0f * s;
  out.mxx = m[0] * s * s;
  out.myy = m[1] * s * s;
  out.mxy = (m[2] - 0.5f) * 2.0f * s * s;
  return out;
}

}  // namespace sg
