#include <algorithm>
#include <cmath>
#include <vector>

#include "shadergrade/compare.hpp"

namespace sg {

namespace {

// Display values: what a viewer sees of a float render.
double display(float v) { return std::clamp(static_cast<double>(v), 0.0, 1.0); }

bool same_colour(const float* a, const float* b) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(display(a[c]) - display(b[c])) > 1.0 / 512) return false;
  return true;
}

double luminance_of(const float* p) {
  return 0.2126 * display(p[0]) + 0.7152 * display(p[1]) + 0.0722 * display(p[2]);
}

// A pixel whose value the models can explain: lit in both images, neither
// the background nor clipped (a clipped channel says only "at least 1").
bool fitted(const float* r, const float* t, const float* background) {
  if (same_colour(r, background) || same_colour(t, background)) return false;
  for (int c = 0; c < 3; ++c)
    if (display(r[c]) >= 0.995 || display(t[c]) >= 0.995) return false;
  return std::max(luminance_of(r), luminance_of(t)) >= 0.02;
}

// Calls visit(r, t) with the two images' pixels wherever `fitted` holds;
// the background is the colour of the reference's corner.
template <typename Visit>
void for_each_fitted(const Image& reference, const Image& test, Visit&& visit) {
  const float* background = reference.pixel(0, 0);
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x) {
      const float* r = reference.pixel(x, y);
      const float* t = test.pixel(x, y);
      if (fitted(r, t, background)) visit(r, t);
    }
  }
}

// Which of `errors` (absolute values) lie within the smallest nine tenths:
// a fit's second pass leaves out the worst-fitting tenth, which a second
// mistake (a highlight of another size, say) may have spoilt.
std::vector<bool> best_nine_tenths(const std::vector<double>& errors) {
  std::vector<double> sorted = errors;
  const auto tenth = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() * 9 / 10);
  std::nth_element(sorted.begin(), tenth, sorted.end());
  std::vector<bool> keep(errors.size());
  for (std::size_t i = 0; i < errors.size(); ++i) keep[i] = errors[i] <= *tenth;
  return keep;
}

// Enough pixels for a fit to say something about the image.
constexpr std::int64_t kMinFittedPixels = 200;

}  // namespace

ImageRelation relate_images(const Image& reference, const Image& test) {
  ImageRelation rel;
  if (reference.empty() || reference.width != test.width || reference.height != test.height) {
    return rel;
  }
  // Least squares through the origin: k = sum(t r) / sum(r r), per channel
  // and over all; p = sum(ln t ln r) / sum(ln r ln r) for test = ref^p.
  double tr[3] = {0, 0, 0}, rr[3] = {0, 0, 0}, lnlr = 0, lnrr = 0;
  for_each_fitted(reference, test, [&](const float* r, const float* t) {
    ++rel.pixels;
    for (int c = 0; c < 3; ++c) {
      const double a = display(r[c]), b = display(t[c]);
      tr[c] += a * b;
      rr[c] += a * a;
      if (a > 0.004 && b > 0.004) {
        lnlr += std::log(a) * std::log(b);
        lnrr += std::log(a) * std::log(a);
      }
    }
  });
  if (rel.pixels < kMinFittedPixels) return rel;
  const double all_rr = rr[0] + rr[1] + rr[2];
  if (all_rr > 0) rel.gain = (tr[0] + tr[1] + tr[2]) / all_rr;
  for (int c = 0; c < 3; ++c) rel.channel_gain[c] = rr[c] > 0 ? tr[c] / rr[c] : 1;
  if (lnrr > 0) rel.exponent = lnlr / lnrr;

  double as_is = 0, gain = 0, channel = 0, power = 0, values = 0;
  for_each_fitted(reference, test, [&](const float* r, const float* t) {
    for (int c = 0; c < 3; ++c) {
      const double a = display(r[c]), b = display(t[c]);
      values += b * b;
      as_is += (b - a) * (b - a);
      gain += (b - rel.gain * a) * (b - rel.gain * a);
      channel += (b - rel.channel_gain[c] * a) * (b - rel.channel_gain[c] * a);
      const double p = std::pow(a, rel.exponent);
      power += (b - p) * (b - p);
    }
  });
  const double n = 3.0 * static_cast<double>(rel.pixels);
  rel.rms_test = std::sqrt(values / n);
  rel.rms_as_is = std::sqrt(as_is / n);
  rel.rms_gain = std::sqrt(gain / n);
  rel.rms_channel_gain = std::sqrt(channel / n);
  rel.rms_exponent = std::sqrt(power / n);
  return rel;
}

GlobalChange global_change(const ImageRelation& rel) {
  if (rel.pixels < kMinFittedPixels) return GlobalChange::none;
  // Small against the difference, small in itself, and small against the
  // image: a dark image is "explained" by anything in absolute terms.
  auto explains = [&](double rms) {
    return rms <= 0.3 * rel.rms_as_is && rms < 0.02 && rms <= 0.15 * rel.rms_test;
  };
  const double lowest = *std::min_element(rel.channel_gain, rel.channel_gain + 3);
  const double highest = *std::max_element(rel.channel_gain, rel.channel_gain + 3);
  struct Candidate {
    GlobalChange change;
    double rms;
    bool material;
  };
  const Candidate candidates[] = {
      {GlobalChange::intensity, rel.rms_gain, std::abs(rel.gain - 1) >= 0.04},
      {GlobalChange::power, rel.rms_exponent, std::abs(std::log(rel.exponent)) >= std::log(1.2)},
      // A tint needs the channels' own gains: what one gain explains is
      // no tint, whatever the fitted gains' spread.
      {GlobalChange::tint, rel.rms_channel_gain,
       lowest > 0 && highest / lowest >= 1.08 && !explains(rel.rms_gain)},
  };
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (!c.material || !explains(c.rms)) continue;
    if (best == nullptr || c.rms < best->rms) best = &c;
  }
  return best == nullptr ? GlobalChange::none : best->change;
}


namespace {

// Least squares of y = a + b d + c d^2 over the samples whose `keep` is set.
bool fit_quadratic(const std::vector<double>& d, const std::vector<double>& y,
                   const std::vector<bool>& keep, double& a, double& b, double& c) {
  double s[5] = {0, 0, 0, 0, 0}, t[3] = {0, 0, 0};
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!keep[i]) continue;
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      s[k] += p;
      if (k < 3) t[k] += p * y[i];
      p *= d[i];
    }
  }
  // Normal equations [s0 s1 s2; s1 s2 s3; s2 s3 s4] (a b c) = t, by Cramer.
  auto det3 = [](double m00, double m01, double m02, double m10, double m11, double m12,
                 double m20, double m21, double m22) {
    return m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20) +
           m02 * (m10 * m21 - m11 * m20);
  };
  const double D = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  if (std::abs(D) < 1e-12 * std::max(1.0, s[4] * s[4] * s[0])) return false;
  a = det3(t[0], s[1], s[2], t[1], s[2], s[3], t[2], s[3], s[4]) / D;
  b = det3(s[0], t[0], s[2], s[1], t[1], s[3], s[2], t[2], s[4]) / D;
  c = det3(s[0], s[1], t[0], s[1], s[2], t[1], s[2], s[3], t[2]) / D;
  return true;
}

}  // namespace

FalloffFit fit_falloff(const Image& reference, const Image& test,
                       const std::vector<float>& distance) {
  FalloffFit fit;
  const std::size_t n = static_cast<std::size_t>(reference.width) * reference.height;
  if (reference.empty() || test.width != reference.width || test.height != reference.height ||
      distance.size() != n) {
    return fit;
  }
  std::vector<double> d, ratio, ref_lum;
  for (std::size_t i = 0; i < n; ++i) {
    if (distance[i] < 0) continue;
    const float* r = &reference.pixels[3 * i];
    const float* t = &test.pixels[3 * i];
    bool clipped = false;
    for (int c = 0; c < 3; ++c) clipped = clipped || display(r[c]) >= 0.995 || display(t[c]) >= 0.995;
    const double lit = luminance_of(r);
    // Well lit: the ambient term, which no falloff dims, is small beside the light.
    if (clipped || lit < 0.08) continue;
    d.push_back(distance[i]);
    ratio.push_back(luminance_of(t) / lit);
    ref_lum.push_back(lit);
  }
  fit.pixels = static_cast<std::int64_t>(d.size());
  if (d.size() < kMinFittedPixels) return fit;

  double mean = 0;
  for (double x : ratio) mean += x;
  mean /= static_cast<double>(ratio.size());
  double var = 0;
  for (double x : ratio) var += (x - mean) * (x - mean);
  fit.spread = std::sqrt(var / static_cast<double>(ratio.size())) / mean;

  std::vector<double> inverse(ratio.size());
  for (std::size_t i = 0; i < ratio.size(); ++i) inverse[i] = 1 / std::max(ratio[i], 1e-3);
  std::vector<bool> keep(ratio.size(), true);
  auto residuals = [&](std::vector<double>& out) {
    out.resize(ratio.size());
    for (std::size_t i = 0; i < ratio.size(); ++i) {
      const double q = fit.a + fit.b * d[i] + fit.c * d[i] * d[i];
      out[i] = q > 0 ? ratio[i] - 1 / q : 1e9;
    }
  };
  std::vector<double> res;
  for (int pass = 0; pass < 2; ++pass) {
    if (!fit_quadratic(d, inverse, keep, fit.a, fit.b, fit.c)) return fit;
    residuals(res);
    if (pass == 1) break;
    std::vector<double> errors(res.size());
    for (std::size_t i = 0; i < res.size(); ++i) errors[i] = std::abs(res[i]);
    keep = best_nine_tenths(errors);
  }
  double sum = 0, lowest = 1e30, highest = 0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (!keep[i]) continue;
    ++kept;
    sum += res[i] * res[i];
    const double q = fit.a + fit.b * d[i] + fit.c * d[i] * d[i];
    if (q <= 0) return fit;  // not a falloff
    lowest = std::min(lowest, 1 / q);
    highest = std::max(highest, 1 / q);
  }
  fit.relative_rms = std::sqrt(sum / static_cast<double>(kept)) / mean;
  fit.falloff = highest / lowest;
  // Darker farther away: 1 / ratio grows with the distance over the range.
  double near = 1e30, far = 0;
  for (std::size_t i = 0; i < d.size(); ++i) near = std::min(near, d[i]), far = std::max(far, d[i]);
  const bool growing = fit.b + 2 * fit.c * near > 0 && fit.b + 2 * fit.c * far > 0;
  // A term left out or added everywhere (the ambient, say) also darkens the
  // dim parts most, and they tend to lie far from the light: when a ratio
  // depending on the brightness alone (k + m / L: the reference's light less
  // or plus a constant, fitted the same way) fits as well, the distance
  // explains nothing.
  std::vector<double> inverse_lum(ref_lum.size());
  for (std::size_t i = 0; i < ref_lum.size(); ++i) inverse_lum[i] = 1 / ref_lum[i];
  double offset_rms = 1e30;
  {
    std::vector<bool> kept_offset(ratio.size(), true);
    double k = 0, m = 0;
    std::vector<double> err(ratio.size());
    for (int pass = 0; pass < 2; ++pass) {
      // Least squares of ratio = k + m x over the kept samples.
      double count = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (std::size_t i = 0; i < ratio.size(); ++i) {
        if (!kept_offset[i]) continue;
        const double x = inverse_lum[i];
        count += 1, sx += x, sy += ratio[i], sxx += x * x, sxy += x * ratio[i];
      }
      const double det = count * sxx - sx * sx;
      if (std::abs(det) < 1e-12) break;
      m = (count * sxy - sx * sy) / det;
      k = (sy - m * sx) / count;
      for (std::size_t i = 0; i < ratio.size(); ++i)
        err[i] = std::abs(ratio[i] - (k + m * inverse_lum[i]));
      if (pass == 0) {
        kept_offset = best_nine_tenths(err);
        continue;
      }
      double sq = 0;
      std::size_t used = 0;
      for (std::size_t i = 0; i < err.size(); ++i)
        if (kept_offset[i]) sq += err[i] * err[i], ++used;
      offset_rms = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(used, 1))) / mean;
    }
  }
  fit.explains = growing && fit.relative_rms < 0.04 && fit.relative_rms < 0.5 * fit.spread &&
                 fit.falloff >= 1.2 && fit.relative_rms < 0.7 * offset_rms;
  return fit;
}

GainFit fit_light_gain(const Image& reference, const Image& test) {
  GainFit fit;
  if (reference.empty() || reference.width != test.width || reference.height != test.height) {
    return fit;
  }
  // One pass for the moments per channel; every fit and residual below
  // follows from them.
  double sr[3] = {0, 0, 0}, st[3] = {0, 0, 0}, srr[3] = {0, 0, 0}, stt[3] = {0, 0, 0},
         srt[3] = {0, 0, 0};
  for_each_fitted(reference, test, [&](const float* r, const float* t) {
    ++fit.pixels;
    for (int c = 0; c < 3; ++c) {
      const double a = display(r[c]), b = display(t[c]);
      sr[c] += a, st[c] += b, srr[c] += a * a, stt[c] += b * b, srt[c] += a * b;
    }
  });
  if (fit.pixels < kMinFittedPixels) return fit;
  const double n = static_cast<double>(fit.pixels);
  // One gain, an intercept per channel: g from the centred moments.
  double centred_rt = 0, centred_rr = 0, all_rr = 0, all_rt = 0, all_tt = 0;
  for (int c = 0; c < 3; ++c) {
    centred_rt += srt[c] - sr[c] * st[c] / n;
    centred_rr += srr[c] - sr[c] * sr[c] / n;
    all_rr += srr[c], all_rt += srt[c], all_tt += stt[c];
  }
  if (centred_rr <= 0 || all_rr <= 0) return fit;
  // The squared residual of t - (g r + h) summed over a channel.
  auto left_by = [&](double g, const double* h) {
    double sum = 0;
    for (int c = 0; c < 3; ++c)
      sum += stt[c] + g * g * srr[c] + n * h[c] * h[c] - 2 * g * srt[c] - 2 * h[c] * st[c] +
             2 * g * h[c] * sr[c];
    return std::max(sum, 0.0);
  };
  fit.gain = centred_rt / centred_rr;
  for (int c = 0; c < 3; ++c) fit.offset[c] = (st[c] - fit.gain * sr[c]) / n;
  double left = left_by(fit.gain, fit.offset);
  // And, the ambient scaled with the rest, the gain through the origin.
  const double origin_gain = all_rt / all_rr;
  const double no_offset[3] = {0, 0, 0};
  const double origin_left = left_by(origin_gain, no_offset);
  // An offset is an unscaled ambient only when (1 - g) a with a in [0, 0.5]
  // gives it; otherwise the fit through the origin stands.
  bool offset_is_ambient = true;
  for (int c = 0; c < 3; ++c) {
    const double ambient = std::abs(1 - fit.gain) > 1e-6 ? fit.offset[c] / (1 - fit.gain) : 0;
    offset_is_ambient = offset_is_ambient && ambient >= -0.01 && ambient <= 0.5;
  }
  if (!offset_is_ambient || origin_left <= left) {
    fit.gain = origin_gain;
    for (double& h : fit.offset) h = 0;
    left = origin_left;
  }
  fit.rms = std::sqrt(left / (3 * n));
  fit.rms_as_is = std::sqrt(std::max(all_tt - 2 * all_rt + all_rr, 0.0) / (3 * n));
  const double rms_test = std::sqrt(all_tt / (3 * n));
  // The shading must carry over: a flat image is "a gain" of any image
  // whose lit part is about flat too. So the test image varies (by 0.02 at
  // least), and the fit explains 90% of that variation.
  double varied = 0;
  for (int c = 0; c < 3; ++c) varied += stt[c] - st[c] * st[c] / n;
  const double spread_test = std::sqrt(std::max(varied, 0.0) / (3 * n));
  fit.explains = fit.gain > 0 && std::abs(std::log(fit.gain)) >= std::log(1.15) &&
                 fit.rms <= 0.3 * fit.rms_as_is && fit.rms < 0.02 && fit.rms <= 0.15 * rms_test &&
                 spread_test >= 0.02 && left <= 0.1 * varied;
  return fit;
}

DifferenceMeasures measure_difference(const Image& reference, const Image& test) {
  DifferenceMeasures m{relate_images(reference, test), std::nullopt};
  if (global_change(m.relation) == GlobalChange::none)
    m.highlight = compare_highlights(reference, test);
  return m;
}

}  // namespace sg
