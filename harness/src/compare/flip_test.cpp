#include "shadergrade/flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace sg {
namespace {

constexpr double kPi = 3.14159265358979323846;

float fl(int v) { return static_cast<float>(v); }

Image uniform(int w, int h, float r, float g, float b) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = im.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
    }
  }
  return im;
}

Image generate(int w, int h, const std::function<void(int, int, float*)>& f) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f(x, y, im.pixel(x, y));
  }
  return im;
}

Image noise(int w, int h, unsigned seed, bool quantize) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image im(w, h);
  for (float& v : im.pixels) v = quantize ? std::round(u(rng) * 255.0f) / 255.0f : u(rng);
  return im;
}

Image mirrored(const Image& im) {
  return generate(im.width, im.height, [&](int x, int y, float* p) {
    std::copy_n(im.pixel(im.width - 1 - x, y), 3, p);
  });
}

Image transposed(const Image& im) {
  return generate(im.height, im.width,
                  [&](int x, int y, float* p) { std::copy_n(im.pixel(y, x), 3, p); });
}

// ---------------------------------------------------------------------------
// A slow, literal LDR-FLIP in double precision, written from the paper: full
// 2D kernels (the contrast sensitivity functions evaluated at the radial
// distance, the feature detectors as 2D derivative-of-Gaussian kernels), a
// direct convolution per pixel, and straightforward colour conversions. It
// shares no code with the implementation under test.
namespace slow {

// sRGB (D65) to XYZ, the matrix the reference tool uses; its inverse and the
// white point are derived here.
const double kM[3][3] = {{10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
                         {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
                         {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}};

struct Mat3 {
  double m[3][3];
};

Mat3 inverse(const double a[3][3]) {
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      // Cofactor of a[j][i], cyclic form.
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      r.m[i][j] = (a[j1][i1] * a[j2][i2] - a[j1][i2] * a[j2][i1]) / det;
    }
  }
  return r;
}

void mul(const double m[3][3], const double in[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * in[0] + m[i][1] * in[1] + m[i][2] * in[2];
}

double white(int i) { return kM[i][0] + kM[i][1] + kM[i][2]; }

double decode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double lab_f(double t) {
  const double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

// Linear RGB -> Lab with the Hunt-adjusted a and b.
void hunt_lab(const double rgb[3], double lab[3]) {
  double xyz[3];
  mul(kM, rgb, xyz);
  const double fx = lab_f(xyz[0] / white(0)), fy = lab_f(xyz[1] / white(1)),
               fz = lab_f(xyz[2] / white(2));
  lab[0] = 116 * fy - 16;
  lab[1] = lab[0] / 100 * 500 * (fx - fy);
  lab[2] = lab[0] / 100 * 200 * (fy - fz);
}

double hyab(const double p[3], const double q[3]) {
  return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

double cmax() {
  const double green[3] = {0, 1, 0}, blue[3] = {0, 0, 1};
  double g[3], b[3];
  hunt_lab(green, g);
  hunt_lab(blue, b);
  return std::pow(hyab(g, b), 0.7);
}

using Plane = std::vector<double>;

// Correlates a plane with a (2r+1)^2 kernel, clamping coordinates at the border.
Plane convolve(const Plane& in, int w, int h, const std::vector<double>& k, int r) {
  Plane out(in.size(), 0.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double s = 0;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
          s += k[(dy + r) * (2 * r + 1) + (dx + r)] * in[yy * w + xx];
        }
      }
      out[y * w + x] = s;
    }
  }
  return out;
}

// The paper's spatial filter for one opponent channel: S(r) =
// sum_i a_i sqrt(pi / b_i) exp(-pi^2 r^2 / b_i) with r in degrees, sampled
// on the square and normalised to sum 1.
std::vector<double> csf_kernel(const std::vector<double>& a, const std::vector<double>& b,
                               double ppd, int r) {
  std::vector<double> k;
  double sum = 0;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const double r2 = (dx * dx + dy * dy) / (ppd * ppd);
      double v = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        v += a[i] * std::sqrt(kPi / b[i]) * std::exp(-kPi * kPi * r2 / b[i]);
      }
      k.push_back(v);
      sum += v;
    }
  }
  for (double& v : k) v /= sum;
  return k;
}

// Scales positive weights to sum 1 and negative weights to sum -1.
void normalise_signed(std::vector<double>& k) {
  double pos = 0, neg = 0;
  for (double v : k) (v > 0 ? pos : neg) += v;
  for (double& v : k) v = v > 0 ? v / pos : (v < 0 ? v / -neg : 0.0);
}

FloatMap flip(const Image& ref, const Image& test, double ppd) {
  const int w = ref.width, h = ref.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const Mat3 inv = inverse(kM);

  // YCxCz planes, and luminance (Y rescaled to [0, 1]) for the features.
  auto opponent = [&](const Image& im, Plane(&c)[3], Plane& lum) {
    for (auto& p : c) p.assign(n, 0.0);
    lum.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double rgb[3] = {decode(im.pixels[i * 3]), decode(im.pixels[i * 3 + 1]),
                             decode(im.pixels[i * 3 + 2])};
      double xyz[3];
      mul(kM, rgb, xyz);
      const double x = xyz[0] / white(0), y = xyz[1] / white(1), z = xyz[2] / white(2);
      c[0][i] = 116 * y - 16;
      c[1][i] = 500 * (x - y);
      c[2][i] = 200 * (y - z);
      lum[i] = (c[0][i] + 16) / 116;
    }
  };
  Plane rc[3], tc[3], rl, tl;
  opponent(ref, rc, rl);
  opponent(test, tc, tl);

  const int r = static_cast<int>(std::ceil(3 * std::sqrt(0.04 / (2 * kPi * kPi)) * ppd));
  const std::vector<double> kernels[3] = {csf_kernel({1.0}, {0.0047}, ppd, r),
                                          csf_kernel({1.0}, {0.0053}, ppd, r),
                                          csf_kernel({34.1, 13.5}, {0.04, 0.025}, ppd, r)};
  for (int c = 0; c < 3; ++c) {
    rc[c] = convolve(rc[c], w, h, kernels[c], r);
    tc[c] = convolve(tc[c], w, h, kernels[c], r);
  }

  const double sigma = 0.5 * 0.082 * ppd;
  const int fr = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> ex, ey, px, py;
  for (int dy = -fr; dy <= fr; ++dy) {
    for (int dx = -fr; dx <= fr; ++dx) {
      const double g = std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
      ex.push_back(-dx * g);
      ey.push_back(-dy * g);
      px.push_back((dx * dx / (sigma * sigma) - 1) * g);
      py.push_back((dy * dy / (sigma * sigma) - 1) * g);
    }
  }
  for (auto* k : {&ex, &ey, &px, &py}) normalise_signed(*k);
  auto magnitude = [&](const Plane& lum, const std::vector<double>& kx,
                       const std::vector<double>& ky) {
    const Plane gx = convolve(lum, w, h, kx, fr), gy = convolve(lum, w, h, ky, fr);
    Plane m(n);
    for (std::size_t i = 0; i < n; ++i) m[i] = std::hypot(gx[i], gy[i]);
    return m;
  };
  const Plane re = magnitude(rl, ex, ey), te = magnitude(tl, ex, ey);
  const Plane rp = magnitude(rl, px, py), tp = magnitude(tl, px, py);

  const double cm = cmax();
  FloatMap out(w, h);
  for (std::size_t i = 0; i < n; ++i) {
    double lab_r[3], lab_t[3];
    for (int side = 0; side < 2; ++side) {
      const Plane* c = side == 0 ? rc : tc;
      const double ycc[3] = {c[0][i], c[1][i], c[2][i]};
      const double y = (ycc[0] + 16) / 116;
      const double xyz[3] = {(y + ycc[1] / 500) * white(0), y * white(1),
                             (y - ycc[2] / 200) * white(2)};
      double rgb[3];
      mul(inv.m, xyz, rgb);
      for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
      hunt_lab(rgb, side == 0 ? lab_r : lab_t);
    }
    double color = std::pow(hyab(lab_r, lab_t), 0.7);
    color = color < 0.4 * cm ? color * 0.95 / (0.4 * cm)
                             : 0.95 + (color - 0.4 * cm) / (cm - 0.4 * cm) * 0.05;
    const double feature =
        std::sqrt(std::max(std::fabs(re[i] - te[i]), std::fabs(rp[i] - tp[i])) / std::sqrt(2.0));
    out.values[i] = static_cast<float>(std::pow(color, 1 - feature));
  }
  return out;
}

}  // namespace slow

double mean(const FloatMap& m) {
  double s = 0;
  for (float v : m.values) s += v;
  return s / static_cast<double>(m.values.size());
}

double max_abs_difference(const FloatMap& a, const FloatMap& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    d = std::max(d, static_cast<double>(std::fabs(a.values[i] - b.values[i])));
  }
  return d;
}

// ---------------------------------------------------------------------------

TEST(Flip, PixelsPerDegreeOfTheDefaultViewer) {
  EXPECT_NEAR(pixels_per_degree(0.7, 0.7, 3840), 67.0206, 1e-4);
  EXPECT_NEAR(pixels_per_degree(0.7, 0.7, 3840), kDefaultPixelsPerDegree, 1e-4);
  EXPECT_NEAR(pixels_per_degree(1.4, 0.7, 1920), kDefaultPixelsPerDegree, 1e-4);
}

TEST(Flip, IdenticalImagesHaveNoError) {
  const Image a = noise(37, 29, 3, false);
  const FloatMap m = flip_error_map(a, a);
  ASSERT_EQ(m.width, 37);
  ASSERT_EQ(m.height, 29);
  for (float v : m.values) ASSERT_EQ(v, 0.0f);
}

TEST(Flip, GreenAgainstBlueIsTheMaximumError) {
  // cmax is defined as the distance between pure green and pure blue.
  const FloatMap m = flip_error_map(uniform(24, 20, 0, 1, 0), uniform(24, 20, 0, 0, 1));
  for (float v : m.values) ASSERT_NEAR(v, 1.0, 1e-4);
}

TEST(Flip, BlackAgainstWhiteMatchesTheFormulas) {
  // Derivation. A constant image filtered with kernels that sum to one, with
  // clamped borders, stays constant, and its edge and point responses are zero,
  // so ΔE_f = 0 and ΔE = ΔE_c.
  //  black: linear RGB 0 -> XYZ 0 -> f(0) = 4/29 -> L = 116 * 4/29 - 16 = 0, a = b = 0.
  //  white: linear RGB 1 -> XYZ = the white point -> f(1) = 1 -> L = 100, a = b = 0.
  // HyAB = |100 - 0| + 0 = 100, raised to q_c = 0.7: 100^0.7 = 25.1189.
  // cmax: pure green and pure blue in Hunt-adjusted Lab (computed below by
  // hand from the sRGB matrix columns), about 41.276.
  const double column_green[3] = {8788810.0 / 24577794, 8788810.0 / 12288897, 8788810.0 / 73733382};
  const double column_blue[3] = {4435075.0 / 24577794, 887015.0 / 12288897, 70074185.0 / 73733382};
  const double white[3] = {0.950428545, 1.0, 1.088900371};
  auto lab_hunt = [&](const double* xyz, double* lab) {
    double f[3];
    for (int i = 0; i < 3; ++i) {
      const double t = xyz[i] / white[i];
      f[i] = t > 216.0 / 24389.0 ? std::cbrt(t) : t * 841.0 / 108.0 + 4.0 / 29.0;
    }
    lab[0] = 116 * f[1] - 16;
    lab[1] = 0.01 * lab[0] * 500 * (f[0] - f[1]);
    lab[2] = 0.01 * lab[0] * 200 * (f[1] - f[2]);
  };
  double g[3], b[3];
  lab_hunt(column_green, g);
  lab_hunt(column_blue, b);
  const double cmax = std::pow(std::fabs(g[0] - b[0]) + std::sqrt((g[1] - b[1]) * (g[1] - b[1]) +
                                                                  (g[2] - b[2]) * (g[2] - b[2])),
                               0.7);
  ASSERT_NEAR(cmax, 41.276, 0.01);
  const double distance = std::pow(100.0, 0.7);
  ASSERT_GT(distance, 0.4 * cmax);  // above the cutoff: the upper, linear segment
  const double expected = 0.95 + (distance - 0.4 * cmax) / (0.6 * cmax) * 0.05;  // ≈ 0.9674

  const FloatMap m = flip_error_map(uniform(30, 30, 0, 0, 0), uniform(30, 30, 1, 1, 1));
  for (float v : m.values) ASSERT_NEAR(v, expected, 1e-5);
}

TEST(Flip, SinglePixelChangeStaysLocal) {
  const Image a = uniform(64, 64, 0.5f, 0.5f, 0.5f);
  Image b = a;
  std::fill_n(b.pixel(32, 32), 3, 1.0f);
  const FloatMap m = flip_error_map(a, b);
  // The colour filter reaches 10 pixels and the feature filter 9 at the
  // default viewing distance; beyond that the images filter identically.
  float peak = 0;
  int peak_x = -1, peak_y = -1;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const int d = std::max(std::abs(x - 32), std::abs(y - 32));
      if (d > 10) {
        ASSERT_EQ(m.at(x, y), 0.0f) << x << "," << y;
      }
      if (m.at(x, y) > peak) {
        peak = m.at(x, y);
        peak_x = x;
        peak_y = y;
      }
    }
  }
  EXPECT_GT(peak, 0.3f);
  EXPECT_EQ(peak_x, 32);
  EXPECT_EQ(peak_y, 32);
  EXPECT_GT(m.at(32 + 5, 32), 0.0f);  // the footprint is more than the pixel itself
}

TEST(Flip, SymmetricInItsArguments) {
  // HyAB and the feature difference are symmetric, and each image is filtered
  // on its own, so swapping the images gives the same map bit for bit.
  const Image a = noise(45, 31, 1, true), b = noise(45, 31, 2, false);
  const FloatMap ab = flip_error_map(a, b), ba = flip_error_map(b, a);
  EXPECT_EQ(ab.values, ba.values);
}

TEST(Flip, MirroringBothImagesMirrorsTheMap) {
  // The kernels are even (or odd, with the sign lost in the magnitude), so a
  // mirrored pair gives the mirrored map exactly. The odd width also puts
  // mirrored pixels on the other side of the four-pixel blocks.
  const Image a = noise(63, 21, 5, true), b = noise(63, 21, 6, true);
  const FloatMap m = flip_error_map(a, b), mm = flip_error_map(mirrored(a), mirrored(b));
  for (int y = 0; y < 21; ++y) {
    for (int x = 0; x < 63; ++x) {
      ASSERT_EQ(m.at(x, y), mm.at(62 - x, y)) << x << "," << y;
    }
  }
}

TEST(Flip, TransposingBothImagesTransposesTheMap) {
  // Rows and columns are filtered in a different order, so only rounding differs.
  const Image a = noise(40, 27, 7, true), b = noise(40, 27, 8, true);
  const FloatMap m = flip_error_map(a, b), mt = flip_error_map(transposed(a), transposed(b));
  ASSERT_EQ(mt.width, 27);
  for (int y = 0; y < 27; ++y) {
    for (int x = 0; x < 40; ++x) ASSERT_NEAR(m.at(x, y), mt.at(y, x), 1e-5);
  }
}

TEST(Flip, InputIsClampedToTheUnitRange) {
  const Image a = noise(20, 20, 9, false), b = noise(20, 20, 10, false);
  Image a_out = a, b_out = b;
  for (float& v : a_out.pixels) v = v > 0.5f ? v * 3.0f : v - 0.6f;
  for (float& v : b_out.pixels) v = v > 0.5f ? v * 3.0f : v - 0.6f;
  Image a_clamped = a_out, b_clamped = b_out;
  clamp_to_unit(a_clamped);
  clamp_to_unit(b_clamped);
  EXPECT_EQ(flip_error_map(a_out, b_out).values, flip_error_map(a_clamped, b_clamped).values);
}

TEST(Flip, ThreadsDoNotChangeTheResult) {
  const Image a = noise(50, 47, 11, true), b = noise(50, 47, 12, false);
  FlipOptions one, many;
  many.threads = 3;
  EXPECT_EQ(flip_error_map(a, b, one).values, flip_error_map(a, b, many).values);
  many.threads = 1000;  // more threads than rows
  EXPECT_EQ(flip_error_map(a, b, one).values, flip_error_map(a, b, many).values);
}

TEST(Flip, TinyImagesWork) {
  // Constant images of any size give the same value; 1x1 exercises borders
  // much wider than the image.
  const float expected =
      flip_error_map(uniform(30, 30, 0, 0, 0), uniform(30, 30, 1, 1, 1)).at(0, 0);
  const FloatMap one = flip_error_map(uniform(1, 1, 0, 0, 0), uniform(1, 1, 1, 1, 1));
  ASSERT_EQ(one.values.size(), 1u);
  EXPECT_NEAR(one.at(0, 0), expected, 1e-6);
  const FloatMap strip = flip_error_map(noise(3, 1, 1, true), noise(3, 1, 2, true));
  for (float v : strip.values) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(Flip, WideImagesAreSeamless) {
  // Wide images are computed in column tiles; mirroring moves every tile
  // boundary, so an exact mirror shows the tiles join without seams.
  const Image a = noise(601, 23, 13, true), b = noise(601, 23, 14, true);
  const FloatMap m = flip_error_map(a, b), mm = flip_error_map(mirrored(a), mirrored(b));
  for (int y = 0; y < 23; ++y) {
    for (int x = 0; x < 601; ++x) {
      ASSERT_EQ(m.at(x, y), mm.at(600 - x, y)) << x << "," << y;
    }
  }
}

TEST(Flip, MismatchedOrEmptyInputGivesAnEmptyMap) {
  EXPECT_TRUE(flip_error_map(Image(4, 4), Image(4, 5)).values.empty());
  EXPECT_TRUE(flip_error_map(Image(), Image()).values.empty());
}

TEST(Flip, ViewingDistanceWidensTheFilters) {
  // At a lower ppd the filters are narrower, so the footprint of a single
  // pixel shrinks. A blue pixel changes the blue-yellow channel, whose filter
  // is the widest, so the footprint reaches the filter's radius.
  const Image a = uniform(48, 48, 0.2f, 0.2f, 0.2f);
  Image b = a;
  b.pixel(24, 24)[2] = 1.0f;
  FlipOptions near_viewer;
  near_viewer.pixels_per_degree = 20;  // colour radius ceil(3 * 0.045 * 20) = 3
  const FloatMap m = flip_error_map(a, b, near_viewer);
  EXPECT_EQ(m.at(24 + 4, 24), 0.0f);
  EXPECT_GT(m.at(24 + 3, 24), 0.0f);
  EXPECT_GT(flip_error_map(a, b).at(24 + 4, 24), 0.0f);  // the default viewer sees further
}

// ---------------------------------------------------------------------------
// Agreement with the slow literal implementation.

struct Pair {
  const char* name;
  Image reference, test;
};

std::vector<Pair> structured_pairs() {
  const int w = 64, h = 64;
  std::vector<Pair> pairs;
  pairs.push_back({"gradients",
                   generate(w, h,
                            [](int x, int y, float* p) {
                              p[0] = fl(x) / 63.0f;
                              p[1] = fl(y) / 63.0f;
                              p[2] = 1.0f - fl(x + y) / 126.0f;
                            }),
                   generate(w, h, [](int x, int y, float* p) {
                     p[0] = 0.9f * fl(x) / 63.0f + 0.05f;
                     p[1] = fl(y) / 63.0f;
                     p[2] = 1.0f - 0.8f * fl(x + y) / 126.0f;
                   })});
  auto edge = [](int shift) {
    return [shift](int x, int y, float* p) {
      const bool inside = (x - 32 - shift) * (x - 32 - shift) + (y - 30) * (y - 30) < 300;
      p[0] = inside ? 0.95f : 0.05f;
      p[1] = inside ? 0.9f : 0.1f;
      p[2] = inside ? 0.2f : 0.4f;
    };
  };
  pairs.push_back({"shifted disc edge", generate(w, h, edge(0)), generate(w, h, edge(1))});
  pairs.push_back({"noise", noise(w, h, 21, true), noise(w, h, 22, false)});
  Image textured = noise(w + 2, h, 23, true);
  pairs.push_back(
      {"shifted noise",
       generate(w, h, [&](int x, int y, float* p) { std::copy_n(textured.pixel(x, y), 3, p); }),
       generate(w, h,
                [&](int x, int y, float* p) { std::copy_n(textured.pixel(x + 2, y), 3, p); })});
  // Blue-yellow stripes exercise the Cz channel's two-Gaussian filter.
  pairs.push_back({"blue-yellow stripes",
                   generate(w, h,
                            [](int x, int, float* p) {
                              const bool s = (x / 3) % 2 == 0;
                              p[0] = s ? 0.9f : 0.1f;
                              p[1] = s ? 0.9f : 0.1f;
                              p[2] = s ? 0.1f : 0.9f;
                            }),
                   generate(w, h, [](int x, int, float* p) {
                     const bool s = (x / 4) % 2 == 0;
                     p[0] = s ? 0.8f : 0.2f;
                     p[1] = s ? 0.85f : 0.15f;
                     p[2] = s ? 0.1f : 1.0f;
                   })});
  // Odd sizes: the four-pixel blocks leave a scalar tail.
  pairs.push_back({"odd size", noise(61, 35, 24, false), noise(61, 35, 25, true)});
  // Out-of-gamut results of filtering (saturated colours next to each other)
  // exercise the clamp to linear RGB.
  pairs.push_back({"saturated checker",
                   generate(w, h,
                            [](int x, int y, float* p) {
                              const int c = ((x / 2) + (y / 2)) % 3;
                              p[0] = c == 0 ? 1.0f : 0.0f;
                              p[1] = c == 1 ? 1.0f : 0.0f;
                              p[2] = c == 2 ? 1.0f : 0.0f;
                            }),
                   generate(w, h, [](int x, int y, float* p) {
                     const int c = ((x / 2) + (y / 2) + 1) % 3;
                     p[0] = c == 0 ? 1.0f : 0.0f;
                     p[1] = c == 1 ? 1.0f : 0.0f;
                     p[2] = c == 2 ? 1.0f : 0.0f;
                   })});
  return pairs;
}

TEST(FlipAgainstSlowReference, MeanAndPixelsAgree) {
  for (const Pair& pair : structured_pairs()) {
    const FloatMap fast = flip_error_map(pair.reference, pair.test);
    const FloatMap slow = slow::flip(pair.reference, pair.test, kDefaultPixelsPerDegree);
    const double mf = mean(fast), ms = mean(slow);
    EXPECT_GT(ms, 0.01) << pair.name;  // a real difference, not a trivial agreement
    // Float against double: the brief asks for 1e-3 on the mean; they agree far closer.
    EXPECT_NEAR(mf, ms, 2e-5) << pair.name;
    EXPECT_LT(max_abs_difference(fast, slow), 2e-4) << pair.name;
  }
}

TEST(FlipAgainstSlowReference, AgreesAcrossColumnTiles) {
  const Image a = generate(520, 24, [](int x, int y, float* p) {
    p[0] = 0.5f + 0.5f * std::sin(fl(x) * 0.21f + fl(y) * 0.1f);
    p[1] = fl(x % 37) / 36.0f;
    p[2] = (x / 5 + y / 3) % 2 == 0 ? 0.9f : 0.2f;
  });
  Image b = a;
  for (int x = 200; x < 320; ++x) std::fill_n(b.pixel(x, 12), 3, 0.5f);  // across a boundary
  b.pixel(519, 0)[1] = 0.0f;  // the last, partial tile's corner
  const FloatMap fast = flip_error_map(a, b), slow = slow::flip(a, b, kDefaultPixelsPerDegree);
  EXPECT_NEAR(mean(fast), mean(slow), 2e-5);
  EXPECT_LT(max_abs_difference(fast, slow), 2e-4);
}

TEST(FlipAgainstSlowReference, AgreesAtAnotherViewingDistance) {
  const Pair pair = structured_pairs()[1];
  FlipOptions options;
  options.pixels_per_degree = 30;
  const FloatMap fast = flip_error_map(pair.reference, pair.test, options);
  const FloatMap slow = slow::flip(pair.reference, pair.test, 30);
  EXPECT_NEAR(mean(fast), mean(slow), 2e-5);
  EXPECT_LT(max_abs_difference(fast, slow), 2e-4);
}

// ---------------------------------------------------------------------------

TEST(ErrorStatistics, WeightedPercentilesFollowTheErrorMass) {
  FloatMap m(4, 1);
  m.values = {0.7f, 0.0f, 0.2f, 0.1f};
  const ErrorStatistics s = error_statistics(m);
  EXPECT_NEAR(s.mean, 0.25, 1e-7);
  EXPECT_EQ(s.min, 0.0);
  EXPECT_NEAR(s.max, 0.7, 1e-7);
  // Sorted: 0, 0.1, 0.2, 0.7 with running sums 0, 0.1, 0.3, 1.0 (total 1.0).
  // The weighted percentile is the first value whose running sum passes the
  // share of the total: 25% -> 0.2 (0.3 > 0.25), 50% and 75% -> 0.7.
  EXPECT_NEAR(s.first_weighted_quartile, 0.2, 1e-7);
  EXPECT_NEAR(s.weighted_median, 0.7, 1e-7);
  EXPECT_NEAR(s.third_weighted_quartile, 0.7, 1e-7);
}

TEST(ErrorStatistics, WeightedMedianDiffersFromThePlainMedian) {
  // Nine small errors and one large one: the plain median is small, but the
  // small ones hold only 0.09 of the 0.99 total, less than even a quarter.
  FloatMap m(10, 1, 0.01f);
  m.values[3] = 0.9f;
  const ErrorStatistics s = error_statistics(m);
  EXPECT_NEAR(s.weighted_median, 0.9, 1e-7);
  EXPECT_NEAR(s.first_weighted_quartile, 0.9, 1e-7);
  EXPECT_NEAR(s.third_weighted_quartile, 0.9, 1e-7);
  // With 99 small errors they hold 0.99 of 1.89: more than half, less than 3/4.
  FloatMap many(100, 1, 0.01f);
  many.values[50] = 0.9f;
  const ErrorStatistics t = error_statistics(many);
  EXPECT_NEAR(t.first_weighted_quartile, 0.01, 1e-7);
  EXPECT_NEAR(t.weighted_median, 0.01, 1e-7);
  EXPECT_NEAR(t.third_weighted_quartile, 0.9, 1e-7);
}

// The statistics as their definition gives them, with std::sort over every
// value, zeros included: what the faster sort of the non-zero values must
// reproduce exactly.
ErrorStatistics statistics_by_definition(const FloatMap& m) {
  std::vector<float> v(m.values.begin(), m.values.end());
  std::sort(v.begin(), v.end());
  ErrorStatistics s;
  double sum = 0;
  for (float x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.min = v.front();
  s.max = v.back();
  double running = 0;
  double* found[3] = {&s.first_weighted_quartile, &s.weighted_median, &s.third_weighted_quartile};
  const double shares[3] = {0.25, 0.5, 0.75};
  int next = 0;
  for (float x : v) {
    running += x;
    while (next < 3 && running > shares[next] * sum) *found[next++] = x;
  }
  return s;
}

TEST(ErrorStatistics, ManyErrorsGiveTheFiguresOfAFullSort) {
  // Enough values for the counting sort, spread over many exponents (tiny
  // errors next to large ones), with zeros, ties, 1.0 and subnormals.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  FloatMap m(300, 200);
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    const float u = unit(random);
    switch (i % 7) {
      case 0:
        m.values[i] = 0.0f;
        break;
      case 1:
        m.values[i] = u * u * u * u * u * u;
        break;
      case 2:
        m.values[i] = 0.25f;
        break;
      case 3:
        m.values[i] = i % 1000 == 3 ? 1.0f : u;
        break;
      case 4:
        m.values[i] = i % 500 == 4 ? 1e-40f : u * 1e-3f;
        break;
      default:
        m.values[i] = u;
        break;
    }
  }
  const ErrorStatistics fast = error_statistics(m);
  const ErrorStatistics exact = statistics_by_definition(m);
  EXPECT_EQ(fast.min, exact.min);
  EXPECT_EQ(fast.max, exact.max);
  EXPECT_NEAR(fast.mean, exact.mean, 1e-12);
  EXPECT_EQ(fast.first_weighted_quartile, exact.first_weighted_quartile);
  EXPECT_EQ(fast.weighted_median, exact.weighted_median);
  EXPECT_EQ(fast.third_weighted_quartile, exact.third_weighted_quartile);

  // A negative value is no FLIP error, but the figures stay those of a sort.
  m.values[11] = -0.5f;
  const ErrorStatistics with_negative = error_statistics(m);
  const ErrorStatistics exact_negative = statistics_by_definition(m);
  EXPECT_EQ(with_negative.min, -0.5);
  EXPECT_EQ(with_negative.weighted_median, exact_negative.weighted_median);
  EXPECT_EQ(with_negative.third_weighted_quartile, exact_negative.third_weighted_quartile);
}

TEST(ErrorStatistics, ZeroAndEmptyMaps) {
  const ErrorStatistics zero = error_statistics(FloatMap(5, 5, 0.0f));
  EXPECT_EQ(zero.mean, 0.0);
  EXPECT_EQ(zero.weighted_median, 0.0);
  EXPECT_EQ(zero.max, 0.0);
  const ErrorStatistics empty = error_statistics(FloatMap());
  EXPECT_EQ(empty.mean, 0.0);
}

// ---------------------------------------------------------------------------

TEST(Magma, EndpointsAreThePublishedOnes) {
  const auto& map = magma_colormap();
  EXPECT_FLOAT_EQ(map[0][0], 0.001462f);
  EXPECT_FLOAT_EQ(map[0][1], 0.000466f);
  EXPECT_FLOAT_EQ(map[0][2], 0.013866f);
  EXPECT_FLOAT_EQ(map[255][0], 0.987053f);
  EXPECT_FLOAT_EQ(map[255][1], 0.991438f);
  EXPECT_FLOAT_EQ(map[255][2], 0.749504f);
  EXPECT_FLOAT_EQ(map[128][0], 0.716387f);  // the middle of the table
  // Magma runs from dark to light: luminance rises along the table.
  auto luma = [](const std::array<float, 3>& c) {
    return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
  };
  for (std::size_t i = 1; i < 256; ++i) ASSERT_GT(luma(map[i]), luma(map[i - 1])) << i;
}

TEST(Magma, HeatmapIndexesByRoundedError) {
  FloatMap m(5, 1);
  m.values = {0.0f, 1.0f, 0.5f, -3.0f, 7.0f};
  const Image h = magma_heatmap(m);
  ASSERT_EQ(h.width, 5);
  const auto& map = magma_colormap();
  EXPECT_EQ(h.pixel(0, 0)[0], map[0][0]);
  EXPECT_EQ(h.pixel(0, 0)[2], map[0][2]);
  EXPECT_EQ(h.pixel(1, 0)[0], map[255][0]);
  EXPECT_EQ(h.pixel(1, 0)[1], map[255][1]);
  EXPECT_EQ(h.pixel(2, 0)[1], map[128][1]);  // round(127.5) = 128
  EXPECT_EQ(h.pixel(3, 0)[0], map[0][0]);    // below range: the first entry
  EXPECT_EQ(h.pixel(4, 0)[0], map[255][0]);  // above range: the last entry
}

TEST(Magma, LegendRunsFromZeroToOne) {
  const Image legend = magma_legend(256, 3);
  ASSERT_EQ(legend.width, 256);
  ASSERT_EQ(legend.height, 3);
  const auto& map = magma_colormap();
  for (int x = 0; x < 256; ++x) {
    for (int y = 0; y < 3; ++y) {
      ASSERT_EQ(legend.pixel(x, y)[1], map[static_cast<std::size_t>(x)][1]) << x;
    }
  }
  const Image small = magma_legend(2, 1);
  EXPECT_EQ(small.pixel(0, 0)[0], map[0][0]);
  EXPECT_EQ(small.pixel(1, 0)[0], map[255][0]);
  EXPECT_TRUE(magma_legend(0, 4).empty());
}

}  // namespace
}  // namespace sg
