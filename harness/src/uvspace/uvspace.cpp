#include "shadergrade/uvspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>

namespace sg {

namespace {

glm::vec3 decode(const float* p) { return glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f; }

void encode(const glm::vec3& n, float* p) {
  const float len = glm::length(n);
  const glm::vec3 u = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
  for (int c = 0; c < 3; ++c) p[c] = u[c] * 0.5f + 0.5f;
}

// Any unit vector perpendicular to n, for frames whose T lies along N.
glm::vec3 any_perpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

}  // namespace

std::size_t SurfaceMap::covered_count() const {
  std::size_t n = 0;
  for (const SurfaceSample& s : samples) n += s.covered ? 1 : 0;
  return n;
}

SurfaceMap rasterize_uv(const Mesh& mesh, int width, int height) {
  SurfaceMap map;
  map.width = width;
  map.height = height;
  map.samples.resize(static_cast<std::size_t>(width) * height);
  const float fw = static_cast<float>(width), fh = static_cast<float>(height);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vertex& v0 = mesh.vertices[mesh.indices[t]];
    const Vertex& v1 = mesh.vertices[mesh.indices[t + 1]];
    const Vertex& v2 = mesh.vertices[mesh.indices[t + 2]];
    const glm::vec2 duv1 = v1.uv - v0.uv, duv2 = v2.uv - v0.uv;
    const float det = duv1.x * duv2.y - duv2.x * duv1.y;
    if (!(std::fabs(det) > 1e-12f)) continue;  // no area in UV space: no texel shows it
    const glm::vec3 dp1 = v1.position - v0.position, dp2 = v2.position - v0.position;
    const glm::vec3 T = (dp1 * duv2.y - dp2 * duv1.y) / det;
    const glm::vec3 B = (dp2 * duv1.x - dp1 * duv2.x) / det;
    const glm::vec3 TxB = glm::cross(T, B);

    // Texel coordinates in which texel centres are the integers.
    auto texel = [&](const glm::vec2& uv) {
      return glm::vec2(uv.x * fw - 0.5f, (1.0f - uv.y) * fh - 0.5f);
    };
    const glm::vec2 a = texel(v0.uv), b = texel(v1.uv), c = texel(v2.uv);
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(std::max({a.y, b.y, c.y}))));
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    // A texel centre on a shared edge belongs to both triangles; a small
    // allowance keeps rounding from dropping it from both.
    const float eps = 1e-6f * std::fabs(area);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(static_cast<float>(x), static_cast<float>(y));
        float w0 = (b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y);
        float w1 = (c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y);
        float w2 = (a.x - p.x) * (b.y - p.y) - (b.x - p.x) * (a.y - p.y);
        if (area < 0) {
          w0 = -w0;
          w1 = -w1;
          w2 = -w2;
        }
        if (w0 < -eps || w1 < -eps || w2 < -eps) continue;
        const float sum = w0 + w1 + w2;
        w0 /= sum;
        w1 /= sum;
        w2 /= sum;
        SurfaceSample& s = map.at(x, y);
        s.covered = true;
        s.triangle = static_cast<int>(t / 3);
        s.position = w0 * v0.position + w1 * v1.position + w2 * v2.position;
        glm::vec3 n = w0 * v0.normal + w1 * v1.normal + w2 * v2.normal;
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::normalize(glm::cross(dp1, dp2));
        s.normal = n;
        glm::vec3 tangent = T - n * glm::dot(n, T);
        const float tlen = glm::length(tangent);
        tangent = tlen > 1e-12f ? tangent / tlen : any_perpendicular(n);
        s.tangent = tangent;
        const float sign = glm::dot(n, TxB) < 0.0f ? -1.0f : 1.0f;
        s.bitangent = sign * glm::cross(n, tangent);
      }
  }
  return map;
}

void dilate(Image& image, const SurfaceMap& surface) {
  const int w = surface.width, h = surface.height;
  std::vector<std::int32_t> source(static_cast<std::size_t>(w) * h, -1);
  std::deque<std::int32_t> front;
  for (int i = 0; i < w * h; ++i)
    if (surface.samples[static_cast<std::size_t>(i)].covered) {
      source[static_cast<std::size_t>(i)] = i;
      front.push_back(i);
    }
  if (front.empty()) return;
  while (!front.empty()) {
    const std::int32_t i = front.front();
    front.pop_front();
    const int x = i % w, y = i / w;
    const int sx = source[static_cast<std::size_t>(i)] % w;
    const int sy = source[static_cast<std::size_t>(i)] / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
        if (source[j] >= 0) {
          continue;
        }
        source[j] = source[static_cast<std::size_t>(i)];
        front.push_back(static_cast<std::int32_t>(j));
        const float* from = image.pixel(sx, sy);
        float* to = image.pixel(nx, ny);
        for (int c = 0; c < 3; ++c) to[c] = from[c];
      }
  }
}

Image tangent_to_object(const Image& tangent_map, const SurfaceMap& surface) {
  Image out(surface.width, surface.height);
  for (int y = 0; y < surface.height; ++y)
    for (int x = 0; x < surface.width; ++x) {
      const SurfaceSample& s = surface.at(x, y);
      if (!s.covered) continue;
      const glm::vec3 t = decode(tangent_map.pixel(x, y));
      encode(s.tangent * t.x + s.bitangent * t.y + s.normal * t.z, out.pixel(x, y));
    }
  dilate(out, surface);
  return out;
}

Image object_to_tangent(const Image& object_map, const SurfaceMap& surface) {
  Image out(surface.width, surface.height);
  for (int y = 0; y < surface.height; ++y)
    for (int x = 0; x < surface.width; ++x) {
      const SurfaceSample& s = surface.at(x, y);
      if (!s.covered) continue;
      const glm::vec3 n = decode(object_map.pixel(x, y));
      encode(glm::vec3(glm::dot(s.tangent, n), glm::dot(s.bitangent, n), glm::dot(s.normal, n)),
             out.pixel(x, y));
    }
  dilate(out, surface);
  return out;
}

}  // namespace sg
