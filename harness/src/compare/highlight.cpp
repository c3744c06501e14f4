#include <algorithm>
#include <cmath>

#include "shadergrade/compare.hpp"

namespace sg {

namespace {

// Rec. 709 luminance of display values (clamped to [0, 1]).
double display_luminance(const float* p) {
  auto d = [](float v) { return static_cast<double>(std::clamp(v, 0.0f, 1.0f)); };
  return 0.2126 * d(p[0]) + 0.7152 * d(p[1]) + 0.0722 * d(p[2]);
}

}  // namespace

double max_luminance(const Image& image) {
  double best = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      best = std::max(best, display_luminance(image.pixel(x, y)));
  return best;
}

BrightRegion bright_region(const Image& image, double threshold) {
  BrightRegion r;
  double sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (display_luminance(image.pixel(x, y)) < threshold) continue;
      ++r.pixels;
      sx += x;
      sy += y;
    }
  }
  if (r.pixels > 0) {
    r.x = sx / static_cast<double>(r.pixels);
    r.y = sy / static_cast<double>(r.pixels);
  }
  return r;
}

HighlightChange compare_highlights(const Image& reference, const Image& test) {
  HighlightChange change;
  if (reference.empty() || reference.width != test.width || reference.height != test.height) {
    return change;
  }
  // A highlight is what is nearly as bright as the brightest pixel. An image
  // whose brightest pixel is dim, or whose "bright" part covers a large share
  // of it, has no highlight worth describing.
  const double peak = max_luminance(reference);
  if (peak < 0.35) return change;
  const double threshold = 0.85 * peak;
  change.reference = bright_region(reference, threshold);
  const double all = static_cast<double>(reference.width) * reference.height;
  if (change.reference.pixels < 8 || static_cast<double>(change.reference.pixels) > 0.08 * all) {
    return change;
  }
  change.test = bright_region(test, threshold);
  change.has_highlight = true;
  return change;
}

}  // namespace sg
