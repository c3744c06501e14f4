#include "shadergrade/normalbake.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace sg {

namespace {

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{std::numeric_limits<float>::lowest()};
  void grow(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
};

// A binary BVH over the triangles, split at the median of the longest axis
// of the centroids: simple, and fast enough for meshes of millions of
// triangles at a few rays per texel.
class Bvh {
 public:
  explicit Bvh(const Mesh& mesh) : mesh_(mesh) {
    const std::size_t n = mesh.indices.size() / 3;
    order_.resize(n);
    centroids_.resize(n);
    boxes_.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      order_[t] = static_cast<std::uint32_t>(t);
      for (int k = 0; k < 3; ++k) boxes_[t].grow(corner(t, k));
      centroids_[t] = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0f;
    }
    if (n > 0) build(0, static_cast<std::uint32_t>(n));
  }

  struct Hit {
    bool found = false;
    float t = 0.0f;  // along the ray from its origin
    std::uint32_t triangle = 0;
    float b1 = 0.0f, b2 = 0.0f;  // barycentrics of corners 1 and 2
  };

  // The hit whose t is nearest to `target` within [t_min, t_max].
  Hit nearest(const glm::vec3& origin, const glm::vec3& dir, float t_min, float t_max,
              float target) const {
    Hit best;
    float best_gap = std::numeric_limits<float>::max();
    if (nodes_.empty()) return best;
    const glm::vec3 inv = 1.0f / dir;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      float t0 = t_min, t1 = t_max;
      if (!slab(node.box, origin, inv, t0, t1)) continue;
      // The nearest this box can come to the target.
      const float gap = target < t0 ? t0 - target : target > t1 ? target - t1 : 0.0f;
      if (gap >= best_gap) continue;
      if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
          float t, b1, b2;
          if (!intersect(order_[i], origin, dir, t, b1, b2)) continue;
          if (t < t_min || t > t_max) continue;
          const float g = std::fabs(t - target);
          if (g < best_gap) {
            best_gap = g;
            best = {true, t, order_[i], b1, b2};
          }
        }
      } else if (top + 2 <= 64) {
        stack[top++] = node.left;
        stack[top++] = node.right;
      }
    }
    return best;
  }

 private:
  struct Node {
    Box box;
    std::uint32_t first = 0;            // a leaf's triangles: order_[first, first + count)
    std::uint32_t count = 0;            // 0 for an inner node
    std::uint32_t left = 0, right = 0;  // an inner node's children
  };

  glm::vec3 corner(std::size_t t, int k) const {
    return mesh_.vertices[mesh_.indices[t * 3 + static_cast<std::size_t>(k)]].position;
  }

  std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Box box, centres;
    for (std::uint32_t i = begin; i < end; ++i) {
      box.grow(boxes_[order_[i]]);
      centres.grow(centroids_[order_[i]]);
    }
    nodes_[index].box = box;
    const glm::vec3 extent = centres.hi - centres.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    // Depth stays under the stack's 64 levels: the median split halves the count.
    if (end - begin <= 4 || extent[axis] <= 0.0f) {
      nodes_[index].first = begin;
      nodes_[index].count = end - begin;
      return index;
    }
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return centroids_[a][axis] < centroids_[b][axis];
                     });
    const std::uint32_t left = build(begin, mid);
    const std::uint32_t right = build(mid, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
  }

  static bool slab(const Box& b, const glm::vec3& o, const glm::vec3& inv, float& t0, float& t1) {
    for (int a = 0; a < 3; ++a) {
      float near = (b.lo[a] - o[a]) * inv[a];
      float far = (b.hi[a] - o[a]) * inv[a];
      if (near > far) std::swap(near, far);
      // NaN (a zero direction component on the slab's plane) leaves the interval as it is.
      if (near > t0) t0 = near;
      if (far < t1) t1 = far;
      if (t0 > t1) return false;
    }
    return true;
  }

  // Möller-Trumbore, both faces.
  bool intersect(std::uint32_t tri, const glm::vec3& o, const glm::vec3& d, float& t, float& b1,
                 float& b2) const {
    const glm::vec3 p0 = corner(tri, 0), e1 = corner(tri, 1) - p0, e2 = corner(tri, 2) - p0;
    const glm::vec3 q = glm::cross(d, e2);
    const float det = glm::dot(e1, q);
    if (std::fabs(det) < 1e-20f) return false;
    const float inv = 1.0f / det;
    const glm::vec3 s = o - p0;
    b1 = glm::dot(s, q) * inv;
    if (b1 < 0.0f || b1 > 1.0f) return false;
    const glm::vec3 r = glm::cross(s, e1);
    b2 = glm::dot(d, r) * inv;
    if (b2 < 0.0f || b1 + b2 > 1.0f) return false;
    t = glm::dot(e2, r) * inv;
    return true;
  }

  const Mesh& mesh_;
  std::vector<std::uint32_t> order_;
  std::vector<glm::vec3> centroids_;
  std::vector<Box> boxes_;
  std::vector<Node> nodes_;
};

}  // namespace

NormalBake bake_normals(const Mesh& high, const Mesh& low, const NormalBakeOptions& options) {
  NormalBake bake;
  const int size = options.size;
  bake.map = Image(size, size);
  Box bounds;
  for (const Vertex& v : low.vertices) bounds.grow(v.position);
  float max_distance = options.max_distance;
  if (max_distance <= 0.0f) max_distance = 0.05f * glm::length(bounds.hi - bounds.lo);
  bake.max_distance = max_distance;

  const SurfaceMap surface = rasterize_uv(low, size, size);
  const Bvh bvh(high);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const SurfaceSample& s = surface.at(x, y);
      if (!s.covered) continue;
      ++bake.covered;
      glm::vec3 n = s.normal;
      const glm::vec3 origin = s.position - s.normal * max_distance;
      const Bvh::Hit hit = bvh.nearest(origin, s.normal, 0.0f, 2.0f * max_distance, max_distance);
      if (hit.found) {
        const std::size_t t = hit.triangle * std::size_t{3};
        const glm::vec3 hn = (1.0f - hit.b1 - hit.b2) * high.vertices[high.indices[t]].normal +
                             hit.b1 * high.vertices[high.indices[t + 1]].normal +
                             hit.b2 * high.vertices[high.indices[t + 2]].normal;
        if (glm::length(hn) > 0.0f) n = glm::normalize(hn);
      } else {
        ++bake.missed;
      }
      if (options.space == BakeSpace::tangent)
        n = glm::normalize(
            glm::vec3(glm::dot(s.tangent, n), glm::dot(s.bitangent, n), glm::dot(s.normal, n)));
      float* p = bake.map.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = n[c] * 0.5f + 0.5f;
    }
  dilate(bake.map, surface);
  return bake;
}

}  // namespace sg
