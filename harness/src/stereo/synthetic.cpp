// Synthetic photos of a known height field (a small ray-caster) and the
// measures of how far reconstructed normals are from its true ones.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "shadergrade/parallel.hpp"
#include "shadergrade/stereo.hpp"

namespace sg {

namespace {

constexpr float kPi = 3.14159265358979f;

float linear_to_srgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// Bilinear, wrapped; (u, v) in surface units, row 0 at v = 1.
float sample(const FloatMap& m, float u, float v) {
  const float s = u * static_cast<float>(m.width) - 0.5f;
  const float t = (1.0f - v) * static_cast<float>(m.height) - 0.5f;
  const float fs = std::floor(s), ft = std::floor(t);
  const float a = s - fs, b = t - ft;
  auto at = [&](int x, int y) {
    x = ((x % m.width) + m.width) % m.width;
    y = ((y % m.height) + m.height) % m.height;
    return m.at(x, y);
  };
  const int x0 = static_cast<int>(fs), y0 = static_cast<int>(ft);
  return (1 - a) * (1 - b) * at(x0, y0) + a * (1 - b) * at(x0 + 1, y0) +
         (1 - a) * b * at(x0, y0 + 1) + a * b * at(x0 + 1, y0 + 1);
}

float surface_z(const SyntheticSurface& s, float u, float v) {
  return s.amplitude * sample(s.height, u, v);
}

glm::vec3 surface_normal(const SyntheticSurface& s, float u, float v) {
  const float e = 0.5f / static_cast<float>(s.height.width);
  const float dzdu = (surface_z(s, u + e, v) - surface_z(s, u - e, v)) / (2 * e);
  const float dzdv = (surface_z(s, u, v + e) - surface_z(s, u, v - e)) / (2 * e);
  return glm::normalize(glm::vec3(-dzdu, -dzdv, 1.0f));
}

struct CameraFrame {
  glm::vec3 right, up, forward;
};

CameraFrame frame_of(const SyntheticCamera& c) {
  const float yaw = glm::radians(c.yaw_degrees), roll = glm::radians(c.roll_degrees);
  // Looking down -z with +y up in the picture; yaw turns the view towards +x.
  glm::vec3 forward(std::sin(yaw), 0.0f, -std::cos(yaw));
  glm::vec3 right(std::cos(yaw), 0.0f, std::sin(yaw));
  glm::vec3 up(0.0f, 1.0f, 0.0f);
  const glm::vec3 r = std::cos(roll) * right + std::sin(roll) * up;
  const glm::vec3 u = -std::sin(roll) * right + std::cos(roll) * up;
  return {r, u, forward};
}

// Where the ray of pixel (x, y) meets the surface, as (u, v); false if it
// points away from it.
bool hit(const SyntheticSurface& s, const SyntheticCamera& c, const CameraFrame& f, int x, int y,
         glm::vec2& uv) {
  const float px = static_cast<float>(x) + 0.5f - 0.5f * static_cast<float>(c.width);
  const float py = 0.5f * static_cast<float>(c.height) - (static_cast<float>(y) + 0.5f);
  const glm::vec3 d = glm::normalize(px * f.right + py * f.up + c.focal * f.forward);
  if (d.z >= -1e-6f) return false;
  const glm::vec3 o = c.position;
  float t0 = (s.amplitude - o.z) / d.z, t1 = (0.0f - o.z) / d.z;
  t0 = std::max(t0, 0.0f);
  // Half a texel across the field a step, so that no bump is stepped over.
  const float texel = 1.0f / static_cast<float>(s.height.width);
  const float span = (t1 - t0) * std::sqrt(d.x * d.x + d.y * d.y);
  const int steps = std::clamp(static_cast<int>(std::ceil(span / (0.5f * texel))), 8, 4096);
  auto above = [&](float t) {
    const glm::vec3 p = o + t * d;
    return p.z - surface_z(s, p.x, p.y);
  };
  float prev = t0;
  float t = t0;
  for (int i = 1; i <= steps; ++i) {
    t = t0 + (t1 - t0) * static_cast<float>(i) / static_cast<float>(steps);
    if (above(t) <= 0.0f) break;
    prev = t;
  }
  float lo = prev, hi = t;
  for (int i = 0; i < 24; ++i) {
    const float mid = 0.5f * (lo + hi);
    (above(mid) > 0.0f ? lo : hi) = mid;
  }
  const glm::vec3 p = o + 0.5f * (lo + hi) * d;
  uv = {p.x, p.y};
  return true;
}

template <class Row>
void for_rows(int height, Row row) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 16);
  std::vector<std::function<void()>> interleaved;
  for (int t = 0; t < threads; ++t)
    interleaved.emplace_back([=] {
      for (int y = t; y < height; y += threads) row(y);
    });
  run_in_parallel(interleaved, threads);
}

glm::vec3 decode(const float* p) { return glm::vec3(p[0] * 2 - 1, p[1] * 2 - 1, p[2] * 2 - 1); }

float pearson(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(a.size());
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? static_cast<float>(sab / std::sqrt(saa * sbb)) : 0.0f;
}

NormalError summarise(const std::vector<glm::vec3>& got, const std::vector<glm::vec3>& want) {
  NormalError e;
  std::vector<float> angles, gx, gy, wx, wy;
  double sum = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const glm::vec3 g = glm::normalize(got[i]);
    const float c = std::clamp(glm::dot(g, glm::normalize(want[i])), -1.0f, 1.0f);
    const float a = glm::degrees(std::acos(c));
    angles.push_back(a);
    sum += a;
    gx.push_back(g.x);
    gy.push_back(g.y);
    wx.push_back(want[i].x);
    wy.push_back(want[i].y);
  }
  if (angles.empty()) return e;
  e.mean_degrees = static_cast<float>(sum / static_cast<double>(angles.size()));
  std::sort(angles.begin(), angles.end());
  e.median_degrees = angles[angles.size() / 2];
  e.p95_degrees = angles[std::min(angles.size() - 1, angles.size() * 95 / 100)];
  e.correlation_x = pearson(gx, wx);
  e.correlation_y = pearson(gy, wy);
  return e;
}

}  // namespace

SyntheticSurface example_surface(int resolution, unsigned seed) {
  SyntheticSurface s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> phase(0.0f, 2.0f * kPi);
  const int n = resolution;
  s.height = FloatMap(n, n);
  // Waves of whole periods (so the field tiles), larger ones taller.
  struct Wave {
    int fu, fv;
    float amp, ph;
  };
  std::vector<Wave> waves;
  for (int fu = -5; fu <= 5; ++fu)
    for (int fv = 0; fv <= 5; ++fv) {
      if (fv == 0 && fu <= 0) continue;
      const float f = std::sqrt(static_cast<float>(fu * fu + fv * fv));
      waves.push_back({fu, fv, 1.0f / (f * f), phase(rng)});
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(n);
      const float v = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(n);
      float z = 0.0f;
      for (const Wave& w : waves)
        z += w.amp *
             std::sin(2.0f * kPi * (static_cast<float>(w.fu) * u + static_cast<float>(w.fv) * v) +
                      w.ph);
      s.height.at(x, y) = z;
    }
  const auto [lo, hi] = std::minmax_element(s.height.values.begin(), s.height.values.end());
  const float low = *lo, range = *hi - *lo;
  for (float& v : s.height.values) v = (v - low) / range;

  // Speckle: value noise of three octaves, then pebbles of random shades
  // (discs, wrapped), whose rims give the feature detector corners.
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  s.albedo = FloatMap(n, n, 0.0f);
  float weight = 0.5f;
  for (int cells : {n / 32, n / 8, n / 2}) {
    cells = std::max(cells, 2);
    FloatMap grid(cells, cells);
    for (float& v : grid.values) v = unit(rng);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(n);
        const float v = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(n);
        s.albedo.at(x, y) += weight * sample(grid, u, v);
      }
    weight *= 0.75f;
  }
  const auto [alo, ahi] = std::minmax_element(s.albedo.values.begin(), s.albedo.values.end());
  const float amin = *alo, arange = *ahi - *alo;
  for (float& v : s.albedo.values) v = (v - amin) / arange;
  const int pebbles = n * n / 200;
  for (int i = 0; i < pebbles; ++i) {
    const int cx = static_cast<int>(unit(rng) * static_cast<float>(n));
    const int cy = static_cast<int>(unit(rng) * static_cast<float>(n));
    const float r = static_cast<float>(n) * (0.002f + 0.008f * unit(rng));
    const float shade = unit(rng);
    const int reach = static_cast<int>(std::ceil(r));
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        if (static_cast<float>(dx * dx + dy * dy) > r * r) continue;
        s.albedo.at(((cx + dx) % n + n) % n, ((cy + dy) % n + n) % n) = shade;
      }
  }
  for (float& v : s.albedo.values) v = 0.15f + 0.85f * v;
  return s;
}

Image render_surface(const SyntheticSurface& surface, const SyntheticCamera& camera,
                     glm::vec3 light, float ambient) {
  Image out(camera.width, camera.height);
  const CameraFrame f = frame_of(camera);
  const glm::vec3 l = glm::normalize(light);
  for_rows(camera.height, [&](int y) {
    for (int x = 0; x < camera.width; ++x) {
      glm::vec2 uv;
      if (!hit(surface, camera, f, x, y, uv)) continue;
      const float lambert = std::max(0.0f, glm::dot(surface_normal(surface, uv.x, uv.y), l));
      const float y_lin = sample(surface.albedo, uv.x, uv.y) * (ambient + (1 - ambient) * lambert);
      float* p = out.pixel(x, y);
      p[0] = p[1] = p[2] = linear_to_srgb(y_lin);
    }
  });
  return out;
}

Image true_normals(const SyntheticSurface& surface, const SyntheticCamera& camera) {
  Image out(camera.width, camera.height, 0.5f);
  const CameraFrame f = frame_of(camera);
  for_rows(camera.height, [&](int y) {
    for (int x = 0; x < camera.width; ++x) {
      glm::vec2 uv;
      if (!hit(surface, camera, f, x, y, uv)) continue;
      const glm::vec3 n = surface_normal(surface, uv.x, uv.y);
      float* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = n[c] * 0.5f + 0.5f;
    }
  });
  return out;
}

NormalError height_normal_error(const FloatMap& height, const Image& truth, int margin,
                                const std::vector<unsigned char>& mask) {
  const int w = height.width, h = height.height;
  std::vector<glm::vec2> slopes;
  std::vector<glm::vec3> want;
  for (int y = std::max(margin, 1); y < h - std::max(margin, 1); ++y)
    for (int x = std::max(margin, 1); x < w - std::max(margin, 1); ++x) {
      if (!mask.empty() && !mask[static_cast<std::size_t>(y) * w + x]) continue;
      auto at = [&](int dx, int dy) { return height.at(x + dx, y + dy); };
      // The normal map's Sobel (texture.hpp): n = normalize(k sx, k sy, 1).
      const float sx =
          (at(-1, -1) + 2 * at(-1, 0) + at(-1, 1)) - (at(1, -1) + 2 * at(1, 0) + at(1, 1));
      const float sy =
          (at(-1, 1) + 2 * at(0, 1) + at(1, 1)) - (at(-1, -1) + 2 * at(0, -1) + at(1, -1));
      const glm::vec3 n = decode(truth.pixel(x, y));
      if (n.z <= 0.05f) continue;
      slopes.emplace_back(sx, sy);
      want.push_back(n);
    }
  // An uncalibrated pair cannot tell a tilted surface from a tilted camera,
  // so both sides are compared about their mean slope over the pixels used.
  glm::dvec2 mean_s(0.0), mean_t(0.0);
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    mean_s += glm::dvec2(slopes[i]);
    mean_t += glm::dvec2(want[i].x / want[i].z, want[i].y / want[i].z);
  }
  if (!slopes.empty()) {
    mean_s /= static_cast<double>(slopes.size());
    mean_t /= static_cast<double>(slopes.size());
  }
  double num = 0, den = 0;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const glm::dvec2 s = glm::dvec2(slopes[i]) - mean_s;
    const glm::dvec2 t = glm::dvec2(want[i].x / want[i].z, want[i].y / want[i].z) - mean_t;
    num += glm::dot(s, t);
    den += glm::dot(s, s);
    want[i] = glm::vec3(glm::normalize(glm::dvec3(t.x, t.y, 1.0)));
  }
  const float k = den > 0 ? static_cast<float>(num / den) : 0.0f;
  std::vector<glm::vec3> got;
  for (const glm::vec2& s : slopes)
    got.emplace_back(k * (s.x - static_cast<float>(mean_s.x)),
                     k * (s.y - static_cast<float>(mean_s.y)), 1.0f);
  NormalError e = summarise(got, want);
  e.fitted_strength = k;
  return e;
}

NormalError normal_map_error(const Image& normals, const Image& truth, int margin) {
  std::vector<glm::vec3> got, want;
  for (int y = margin; y < normals.height - margin; ++y)
    for (int x = margin; x < normals.width - margin; ++x) {
      got.push_back(decode(normals.pixel(x, y)));
      want.push_back(decode(truth.pixel(x, y)));
    }
  NormalError e = summarise(got, want);
  e.fitted_strength = 1.0f;
  return e;
}

}  // namespace sg
