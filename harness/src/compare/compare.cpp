#include "shadergrade/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shadergrade/parallel.hpp"

namespace sg {
namespace {

bool matches(const float* a, const float* b, float threshold) {
  return std::fabs(a[0] - b[0]) <= threshold && std::fabs(a[1] - b[1]) <= threshold &&
         std::fabs(a[2] - b[2]) <= threshold;
}

// Whether `image` has a pixel matching `color` within Chebyshev `radius` of (x, y).
bool match_nearby(const Image& image, int x, int y, const float* color, float threshold,
                  int radius) {
  if (matches(image.pixel(x, y), color, threshold)) return true;  // by far the common case
  const int x0 = std::max(0, x - radius), x1 = std::min(image.width - 1, x + radius);
  const int y0 = std::max(0, y - radius), y1 = std::min(image.height - 1, y + radius);
  for (int yy = y0; yy <= y1; ++yy) {
    for (int xx = x0; xx <= x1; ++xx) {
      if (matches(image.pixel(xx, yy), color, threshold)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::uint8_t> position_tolerant_mask(const Image& reference, const Image& test,
                                                 double threshold, int radius) {
  if (reference.width != test.width || reference.height != test.height || reference.empty()) {
    return {};
  }
  const float t = static_cast<float>(threshold);
  radius = std::max(radius, 0);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(reference.width) * reference.height, 0);
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x) {
      // Both ways: a test pixel found somewhere nearby in the reference is not
      // enough if the reference pixel here is missing from the test (a lost
      // highlight one pixel wide would otherwise be excused).
      const bool excused = match_nearby(reference, x, y, test.pixel(x, y), t, radius) &&
                           match_nearby(test, x, y, reference.pixel(x, y), t, radius);
      mask[static_cast<std::size_t>(y) * reference.width + x] = excused ? 1 : 0;
    }
  }
  return mask;
}

Comparison compare_images(const Image& reference, const Image& test, const Tolerance& tolerance,
                          const FlipOptions& flip_options, MapsKept maps) {
  Comparison c;
  if (reference.empty() || test.empty() || reference.width != test.width ||
      reference.height != test.height) {
    c.size_mismatch = true;
    c.differing_share = 1.0;
    c.share_ok = false;
    c.mean_ok = false;
    return c;
  }
  // Identical images have FLIP 0 everywhere and every pixel matches itself:
  // the result is known without filtering. Most correct submissions render
  // exactly the reference, so a batch skips most of its FLIP work here.
  // Compared as bytes, which is several times faster than as floats: images
  // equal as floats but not as bytes (+0 and -0) get FLIP's zeros below.
  if (reference.pixels.size() == test.pixels.size() &&
      std::memcmp(reference.pixels.data(), test.pixels.data(),
                  reference.pixels.size() * sizeof(float)) == 0) {
    c.stats = ErrorStatistics{};
    if (maps == MapsKept::always) {
      c.flip = FloatMap(reference.width, reference.height);
      c.excused.assign(static_cast<std::size_t>(reference.width) * reference.height, 1);
    }
    return c;
  }
  c.flip = flip_error_map(reference, test, flip_options);
  // The mask and the statistics are independent and each takes about a
  // millisecond: with a second thread to spare they are made at once.
  run_in_parallel({[&] { c.stats = error_statistics(c.flip); },
                   [&] {
                     c.excused = position_tolerant_mask(
                         reference, test, tolerance.mask_color_threshold, tolerance.mask_radius);
                   }},
                  flip_options.threads);

  const int w = reference.width, h = reference.height;
  double sum[3] = {0, 0, 0};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (c.excused[i] || !(c.flip.values[i] > tolerance.error_threshold)) continue;
      ++c.differing_pixels;
      PixelRegion& r = c.differing_region;
      if (r.empty()) {
        r = {x, y, x, y};
      } else {
        r.x0 = std::min(r.x0, x);
        r.x1 = std::max(r.x1, x);
        r.y1 = y;  // rows are visited in order
      }
      const float* tp = test.pixel(x, y);
      const float* rp = reference.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) sum[ch] += display_value(tp[ch]) - display_value(rp[ch]);
    }
  }
  const double total = static_cast<double>(w) * h;
  c.differing_share = static_cast<double>(c.differing_pixels) / total;
  if (c.differing_pixels > 0) {
    const double n = static_cast<double>(c.differing_pixels);
    for (int ch = 0; ch < 3; ++ch) c.mean_channel_delta[ch] = sum[ch] / n;
    // Rec. 709 luma weights on the display values.
    c.mean_luminance_delta = 0.2126 * c.mean_channel_delta[0] + 0.7152 * c.mean_channel_delta[1] +
                             0.0722 * c.mean_channel_delta[2];
  }
  c.share_ok = c.differing_share <= tolerance.max_error_share;
  c.mean_ok = c.stats.mean <= tolerance.max_mean_error;
  if (maps == MapsKept::when_failing && c.passed()) {
    c.flip = FloatMap();
    c.excused = {};
  }
  return c;
}

}  // namespace sg
