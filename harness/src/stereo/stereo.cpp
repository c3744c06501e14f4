// Two-view stereo: the OpenCV plugin finds the disparity, this side turns it
// into heights (holes filled, slant removed, normalised).
#include "shadergrade/stereo.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "shadergrade/shared_library.hpp"
#include "shadergrade/texture.hpp"
#include "stereo/stereo_plugin.h"

namespace sg {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginName = "libshadergrade_stereo.so";

struct Plugin {
  SgStereoDisparity disparity = nullptr;
  SgStereoFree free = nullptr;
  std::string error;  // why it could not be loaded
};

const Plugin& plugin() {
  static const Plugin loaded = [] {
    Plugin p;
    SharedLibrary plugin = SharedLibrary::plugin("SHADERGRADE_STEREO_PLUGIN", kPluginName,
                                                 SHADERGRADE_STEREO_PLUGIN, "the stereo plugin");
    p.disparity = plugin.function<SgStereoDisparity>("sg_stereo_disparity");
    p.free = plugin.function<SgStereoFree>("sg_stereo_free");
    if (!p.disparity || !p.free) {
      p.error = plugin.error();
      p.disparity = nullptr;
    }
    return p;
  }();
  return loaded;
}

// Holes (NaN) are filled by push-pull: the matched values are averaged down
// a pyramid until every cell has some, and each hole takes the bilinear value
// of the level above it. Unlike copying the nearest value along a row, this
// leaves no streaks, whose slopes the normals would show.
void fill_holes(FloatMap& m) {
  struct Level {
    int w, h;
    std::vector<float> v, weight;
  };
  std::vector<Level> levels;
  Level base{m.width, m.height, {}, {}};
  bool any_hole = false;
  for (float x : m.values) {
    const bool ok = !std::isnan(x);
    any_hole = any_hole || !ok;
    base.v.push_back(ok ? x : 0.0f);
    base.weight.push_back(ok ? 1.0f : 0.0f);
  }
  if (!any_hole) return;
  levels.push_back(std::move(base));
  while (levels.back().w > 1 || levels.back().h > 1) {
    const Level& f = levels.back();
    Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}, {}};
    c.v.assign(static_cast<std::size_t>(c.w) * c.h, 0.0f);
    c.weight.assign(c.v.size(), 0.0f);
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * f.w + x;
        const std::size_t j = static_cast<std::size_t>(y / 2) * c.w + x / 2;
        c.v[j] += f.weight[i] * f.v[i];
        c.weight[j] += f.weight[i];
      }
    for (std::size_t j = 0; j < c.v.size(); ++j) {
      if (c.weight[j] > 0.0f) c.v[j] /= c.weight[j];
      c.weight[j] = std::min(c.weight[j], 1.0f);
    }
    levels.push_back(std::move(c));
  }
  for (std::size_t k = levels.size() - 1; k-- > 0;) {
    Level& f = levels[k];
    const Level& c = levels[k + 1];
    auto coarse = [&](int x, int y) {
      x = std::clamp(x, 0, c.w - 1);
      y = std::clamp(y, 0, c.h - 1);
      return c.v[static_cast<std::size_t>(y) * c.w + x];
    };
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * f.w + x;
        if (f.weight[i] >= 1.0f) continue;
        const float cx = (static_cast<float>(x) + 0.5f) * 0.5f - 0.5f;
        const float cy = (static_cast<float>(y) + 0.5f) * 0.5f - 0.5f;
        const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
        const float a = cx - static_cast<float>(x0), b = cy - static_cast<float>(y0);
        const float up = (1 - a) * (1 - b) * coarse(x0, y0) + a * (1 - b) * coarse(x0 + 1, y0) +
                         (1 - a) * b * coarse(x0, y0 + 1) + a * b * coarse(x0 + 1, y0 + 1);
        f.v[i] = f.weight[i] * f.v[i] + (1.0f - f.weight[i]) * up;
      }
  }
  for (std::size_t i = 0; i < m.values.size(); ++i) m.values[i] = levels[0].v[i];
}

// Removes the least-squares plane a x + b y + c: a surface seen at a slant,
// or a pair whose rectification left a tilt, reads as flat.
void remove_plane(FloatMap& m) {
  double sxx = 0, sxy = 0, syy = 0, sx = 0, sy = 0, n = 0, sxz = 0, syz = 0, sz = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const double z = m.at(x, y);
      if (std::isnan(z)) continue;
      sxx += double(x) * x;
      sxy += double(x) * y;
      syy += double(y) * y;
      sx += x;
      sy += y;
      n += 1;
      sxz += x * z;
      syz += y * z;
      sz += z;
    }
  // Normal equations of [x y 1] (a b c)^T = z, solved by Cramer's rule.
  const double m00 = sxx, m01 = sxy, m02 = sx, m11 = syy, m12 = sy, m22 = n;
  const double det =
      m00 * (m11 * m22 - m12 * m12) - m01 * (m01 * m22 - m12 * m02) + m02 * (m01 * m12 - m11 * m02);
  if (std::fabs(det) < 1e-9) return;
  auto solve = [&](double r0, double r1, double r2) {
    const double a =
        (r0 * (m11 * m22 - m12 * m12) - m01 * (r1 * m22 - m12 * r2) + m02 * (r1 * m12 - m11 * r2)) /
        det;
    const double b =
        (m00 * (r1 * m22 - m12 * r2) - r0 * (m01 * m22 - m12 * m02) + m02 * (m01 * r2 - r1 * m02)) /
        det;
    const double c =
        (m00 * (m11 * r2 - r1 * m12) - m01 * (m01 * r2 - r1 * m02) + r0 * (m01 * m12 - m11 * m02)) /
        det;
    return std::array<double, 3>{a, b, c};
  };
  const auto p = solve(sxz, syz, sz);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) m.at(x, y) -= float(p[0] * x + p[1] * y + p[2]);
}

float percentile(std::vector<float> v, float p) {
  if (v.empty()) return 0.0f;
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<float>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

Result<StereoHeights> stereo_heights(const FloatMap& left, const FloatMap& right,
                                     const StereoOptions& options, const std::string& left_name,
                                     const std::string& right_name) {
  const std::string pair = left_name + " and " + right_name;
  if (left.width != right.width || left.height != right.height) {
    return single_error(right_name, 0,
                        "is " + std::to_string(right.width) + "x" + std::to_string(right.height) +
                            " but " + left_name + " is " + std::to_string(left.width) + "x" +
                            std::to_string(left.height) + ": a stereo pair needs one size");
  }
  if (left.width < 32 || left.height < 32) {
    return single_error(left_name, 0, "is too small for stereo (under 32 pixels a side)");
  }
  const Plugin& p = plugin();
  if (!p.disparity) return single_error(left_name, 0, p.error);
  StereoHeights out;
  out.height = FloatMap(left.width, left.height);
  SgStereoParams params{options.max_features, options.min_matches, options.block_size | 1};
  SgStereoReport report{};
  char* message = nullptr;
  if (!p.disparity(left.values.data(), right.values.data(), left.width, left.height, &params,
                   out.height.values.data(), &report, &message)) {
    const std::string text = message ? message : "stereo failed";
    if (message) p.free(message);
    return single_error(pair, 0, text);
  }
  out.report = {report.keypoints_left, report.keypoints_right, report.matches,
                report.inliers,        report.rectified != 0,  report.min_disparity,
                report.max_disparity,  report.valid_share,     report.parallax,
                report.rows_error};
  if (report.valid_share < 0.2f) {
    return single_error(pair, 0,
                        "semi-global matching found a disparity for only " +
                            std::to_string(static_cast<int>(report.valid_share * 100)) +
                            "% of the left photo; the photos overlap too little or lack texture");
  }
  FloatMap& h = out.height;
  out.matched.resize(h.values.size());
  std::vector<float> matched_values;
  for (std::size_t i = 0; i < h.values.size(); ++i) out.matched[i] = !std::isnan(h.values[i]);
  remove_plane(h);
  for (std::size_t i = 0; i < h.values.size(); ++i)
    if (out.matched[i]) matched_values.push_back(h.values[i]);
  fill_holes(h);
  const float sigma = options.smoothing * static_cast<float>(std::max(h.width, h.height));
  if (sigma > 0.0f) h = gaussian_blur(h, sigma, EdgeMode::clamp);
  const float lo = percentile(matched_values, 0.01f);
  const float hi = percentile(matched_values, 0.99f);
  const float scale = hi > lo ? 1.0f / (hi - lo) : 1.0f;
  for (float& v : h.values) v = (v - lo) * scale;
  return out;
}

void add_photo_detail(FloatMap& height, const FloatMap& luminance, float detail, float sigma) {
  if (detail == 0.0f) return;
  const FloatMap low = gaussian_blur(luminance, sigma, EdgeMode::clamp);
  for (std::size_t i = 0; i < height.values.size(); ++i)
    height.values[i] += detail * (luminance.values[i] - low.values[i]);
}

}  // namespace sg
