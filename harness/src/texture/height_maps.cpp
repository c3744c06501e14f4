// The maps besides the normal map that a height-map tool writes: displacement,
// ambient occlusion and specular.
#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>
#include <vector>

#include "shadergrade/parallel.hpp"
#include "shadergrade/texture.hpp"

namespace sg {

namespace {

int edge_index(int i, int n, EdgeMode edges) {
  return edges == EdgeMode::wrap ? ((i % n) + n) % n : std::clamp(i, 0, n - 1);
}

float clamp_unit(float v) { return std::clamp(v, 0.0f, 1.0f); }

// The field grown by `pad` texels on every side as the edge mode says, so
// that the horizon search reads plain offsets with no index arithmetic.
struct PaddedField {
  int pad = 0;
  int stride = 0;
  std::vector<float> z;
  float at(int x, int y) const { return z[static_cast<std::size_t>(y + pad) * stride + (x + pad)]; }
};

PaddedField pad_field(const FloatMap& h, float scale, int pad, EdgeMode edges) {
  PaddedField f;
  f.pad = pad;
  f.stride = h.width + 2 * pad;
  f.z.resize(static_cast<std::size_t>(f.stride) * (h.height + 2 * pad));
  for (int y = -pad; y < h.height + pad; ++y)
    for (int x = -pad; x < h.width + pad; ++x)
      f.z[static_cast<std::size_t>(y + pad) * f.stride + (x + pad)] =
          scale * h.at(edge_index(x, h.width, edges), edge_index(y, h.height, edges));
  return f;
}

struct Sample {
  int dx, dy;
  float inverse_distance;
};

// The texel offsets along one direction out to `radius`, each texel once.
std::vector<Sample> direction_samples(float angle, float radius, int steps) {
  std::vector<Sample> out;
  const float cx = std::cos(angle), cy = std::sin(angle);
  for (int i = 1; i <= steps; ++i) {
    const float t = radius * static_cast<float>(i) / static_cast<float>(steps);
    const int dx = static_cast<int>(std::lround(t * cx));
    const int dy = static_cast<int>(std::lround(t * cy));
    if (dx == 0 && dy == 0) continue;
    if (!out.empty() && out.back().dx == dx && out.back().dy == dy) continue;
    const float d = std::sqrt(static_cast<float>(dx * dx + dy * dy));
    out.push_back({dx, dy, 1.0f / d});
  }
  return out;
}

}  // namespace

float height_scale_in_texels(const NormalMapOptions& options) {
  return 8.0f * 2.0f * options.strength / (1.0f + std::exp2(options.level));
}

Image grey_image(const FloatMap& map) {
  Image out(map.width, map.height);
  for (std::size_t i = 0; i < map.values.size(); ++i)
    for (int c = 0; c < 3; ++c) out.pixels[i * 3 + c] = map.values[i];
  return out;
}

Image displacement_map(const FloatMap& height) {
  FloatMap clamped = height;
  for (float& v : clamped.values) v = clamp_unit(v);
  return grey_image(clamped);
}

FloatMap ambient_occlusion(const FloatMap& height, float scale, const AmbientOcclusionOptions& ao,
                           EdgeMode edges) {
  const int w = height.width, h = height.height;
  FloatMap out(w, h, 1.0f);
  if (w <= 0 || h <= 0 || ao.radius <= 0.0f || ao.directions <= 0) return out;
  const int steps = std::max(1, std::min(ao.steps, static_cast<int>(std::ceil(ao.radius))));
  std::vector<std::vector<Sample>> directions;
  for (int d = 0; d < ao.directions; ++d) {
    const float angle =
        2.0f * 3.14159265f * static_cast<float>(d) / static_cast<float>(ao.directions);
    directions.push_back(direction_samples(angle, ao.radius, steps));
  }
  const int pad = static_cast<int>(std::ceil(ao.radius)) + 1;
  const PaddedField field = pad_field(height, scale, pad, edges);
  const float weight = ao.strength / static_cast<float>(ao.directions);

  auto rows = [&](int first, int last) {
    for (int y = first; y < last; ++y)
      for (int x = 0; x < w; ++x) {
        const float z0 = field.at(x, y);
        float hidden = 0.0f;
        for (const std::vector<Sample>& samples : directions) {
          // The steepest rise seen, as tan(theta); sin follows from it once.
          float tan_max = 0.0f;
          for (const Sample& s : samples)
            tan_max = std::max(tan_max, (field.at(x + s.dx, y + s.dy) - z0) * s.inverse_distance);
          hidden += tan_max / std::sqrt(1.0f + tan_max * tan_max);
        }
        out.at(x, y) = clamp_unit(1.0f - weight * hidden);
      }
  };
  // Rows are independent; a 2048x2048 map is worth the cores.
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 16);
  const int band = (h + threads - 1) / threads;
  std::vector<std::function<void()>> bands;
  for (int y0 = 0; y0 < h; y0 += band)
    bands.emplace_back([&, y0] { rows(y0, std::min(h, y0 + band)); });
  run_in_parallel(bands, threads);
  return out;
}

FloatMap specular_map(const FloatMap& source, const SpecularOptions& options) {
  FloatMap out = source;
  for (float& v : out.values)
    v = clamp_unit(options.contrast * (v - 0.5f) + 0.5f + options.brightness);
  return out;
}

}  // namespace sg
