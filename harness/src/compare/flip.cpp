#include "shadergrade/flip.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "shadergrade/parallel.hpp"

namespace sg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// LDR-FLIP's constants (paper, section 4).
constexpr float kColorExponent = 0.7f;    // q_c
constexpr float kColorCutoff = 0.4f;      // p_c
constexpr float kColorCutoffMap = 0.95f;  // p_t
constexpr double kFeatureWidthDeg = 0.082;
// Scale parameters (b) and amplitudes (a) of the contrast sensitivity
// functions, in degrees; Y and Cx are single Gaussians.
constexpr double kBY = 0.0047, kBCx = 0.0053;
constexpr double kACz1 = 34.1, kBCz1 = 0.04, kACz2 = 13.5, kBCz2 = 0.025;

// D65 white as the matrix below maps linear RGB (1, 1, 1), so white is exactly
// L = 100, a = b = 0.
constexpr float kWhite[3] = {0.950428545f, 1.0f, 1.088900371f};
constexpr float kInvWhite[3] = {1.052156925f, 1.0f, 0.918357670f};

constexpr float kRgbToXyz[9] = {
    10135552.0f / 24577794.0f, 8788810.0f / 24577794.0f, 4435075.0f / 24577794.0f,
    2613072.0f / 12288897.0f,  8788810.0f / 12288897.0f, 887015.0f / 12288897.0f,
    1425312.0f / 73733382.0f,  8788810.0f / 73733382.0f, 70074185.0f / 73733382.0f};
constexpr float kXyzToRgb[9] = {3.241003275f,  -1.537398934f, -0.498615861f,
                                -0.969224334f, 1.875930071f,  0.041554224f,
                                0.055639423f,  -0.204011202f, 1.057148933f};

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Renders and PNGs hold multiples of 1/255; decoding those from a table is
// exact because the table holds the same function of the same float.
struct Srgb8Table {
  std::array<float, 256> input;   // k / 255.0f, as read_image produces it
  std::array<float, 256> linear;  // srgb_to_linear(input[k])
};

const Srgb8Table& srgb8_table() {
  static const Srgb8Table table = [] {
    Srgb8Table t{};
    for (std::size_t k = 0; k < 256; ++k) {
      t.input[k] = static_cast<float>(k) / 255.0f;
      t.linear[k] = srgb_to_linear(t.input[k]);
    }
    return t;
  }();
  return table;
}

// The per-pixel colour and feature terms are written once, as templates over
// a lane type: float, and where SSE2 is there (every x86-64) four floats at a
// time, or sixteen as four groups of four. GCC does not vectorise these loops by itself: with its
// default floating-point exception and errno semantics it keeps the selects and square roots as
// branches. Both lane types do the same IEEE operations in the same order, so a pixel's value does
// not depend on which one computed it.
inline float max_v(float a, float b) { return a > b ? a : b; }
inline float min_v(float a, float b) { return a < b ? a : b; }
inline float abs_v(float a) { return std::fabs(a); }
inline float sqrt_v(float a) { return std::sqrt(a); }
inline float select_gt(float a, float b, float if_greater, float otherwise) {
  return a > b ? if_greater : otherwise;
}
// First guess for the cube root: the float's bits, read as an integer, divided by 3.
inline float cube_root_guess(float t) {
  const auto bits = static_cast<float>(std::bit_cast<std::int32_t>(t));
  return std::bit_cast<float>(static_cast<std::int32_t>(bits * (1.0f / 3.0f)) + 709921077);
}
template <class F>
F load_lanes(const float* p);
template <>
inline float load_lanes<float>(const float* p) {
  return *p;
}
inline void store(float* p, float v) { *p = v; }
// x = m * 2^e with m in [0.5, 1), for positive normal x; e is returned as a float.
inline void split_float(float x, float& e, float& m) {
  const auto bits = std::bit_cast<std::uint32_t>(x);
  e = static_cast<float>(static_cast<int>((bits >> 23) & 0xffu) - 126);
  m = std::bit_cast<float>((bits & 0x807fffffu) | 0x3f000000u);
}
inline float round_v(float x) { return std::nearbyint(x); }  // to nearest, ties to even
// 2^n for an integral n in [-126, 127].
inline float pow2_v(float n) {
  return std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<int>(n) + 127) << 23);
}

#if defined(__SSE2__)
struct Vec4 {
  __m128 v;
  Vec4() : v(_mm_setzero_ps()) {}
  Vec4(float c) : v(_mm_set1_ps(c)) {}  // NOLINT(runtime/explicit): constants broadcast
  explicit Vec4(__m128 x) : v(x) {}
};
inline Vec4 operator+(Vec4 a, Vec4 b) { return Vec4(_mm_add_ps(a.v, b.v)); }
inline Vec4 operator-(Vec4 a, Vec4 b) { return Vec4(_mm_sub_ps(a.v, b.v)); }
inline Vec4 operator*(Vec4 a, Vec4 b) { return Vec4(_mm_mul_ps(a.v, b.v)); }
inline Vec4 operator/(Vec4 a, Vec4 b) { return Vec4(_mm_div_ps(a.v, b.v)); }
// maxps and minps are exactly a > b ? a : b and a < b ? a : b, NaNs included.
inline Vec4 max_v(Vec4 a, Vec4 b) { return Vec4(_mm_max_ps(a.v, b.v)); }
inline Vec4 min_v(Vec4 a, Vec4 b) { return Vec4(_mm_min_ps(a.v, b.v)); }
inline Vec4 abs_v(Vec4 a) { return Vec4(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)); }
inline Vec4 sqrt_v(Vec4 a) { return Vec4(_mm_sqrt_ps(a.v)); }
inline Vec4 select_gt(Vec4 a, Vec4 b, Vec4 if_greater, Vec4 otherwise) {
  const __m128 m = _mm_cmpgt_ps(a.v, b.v);
  return Vec4(_mm_or_ps(_mm_and_ps(m, if_greater.v), _mm_andnot_ps(m, otherwise.v)));
}
inline Vec4 cube_root_guess(Vec4 t) {
  const __m128 bits = _mm_cvtepi32_ps(_mm_castps_si128(t.v));
  const __m128i third = _mm_cvttps_epi32(_mm_mul_ps(bits, _mm_set1_ps(1.0f / 3.0f)));
  return Vec4(_mm_castsi128_ps(_mm_add_epi32(third, _mm_set1_epi32(709921077))));
}
template <>
inline Vec4 load_lanes<Vec4>(const float* p) {
  return Vec4(_mm_loadu_ps(p));
}
inline void split_float(Vec4 x, Vec4& e, Vec4& m) {
  const __m128i bits = _mm_castps_si128(x.v);
  const __m128i biased = _mm_and_si128(_mm_srli_epi32(bits, 23), _mm_set1_epi32(0xff));
  e = Vec4(_mm_cvtepi32_ps(_mm_sub_epi32(biased, _mm_set1_epi32(126))));
  const __m128i mantissa = _mm_and_si128(bits, _mm_set1_epi32(static_cast<int>(0x807fffffu)));
  m = Vec4(_mm_castsi128_ps(_mm_or_si128(mantissa, _mm_set1_epi32(0x3f000000))));
}
// cvtps2dq rounds as the default mode does: to nearest, ties to even.
inline Vec4 round_v(Vec4 x) { return Vec4(_mm_cvtepi32_ps(_mm_cvtps_epi32(x.v))); }
inline Vec4 pow2_v(Vec4 n) {
  const __m128i biased = _mm_add_epi32(_mm_cvttps_epi32(n.v), _mm_set1_epi32(127));
  return Vec4(_mm_castsi128_ps(_mm_slli_epi32(biased, 23)));
}
inline void store(float* p, Vec4 v) { _mm_storeu_ps(p, v.v); }

// Four Vec4s side by side. The polynomials are long chains of dependent
// operations; issuing four independent chains together keeps the pipelines
// busy where one chain would mostly wait.
struct Vec16 {
  Vec4 q[4];
  Vec16() = default;
  Vec16(float c) : q{c, c, c, c} {}  // NOLINT(runtime/explicit): constants broadcast
};
template <class Op>
inline Vec16 each(const Vec16& a, const Vec16& b, Op op) {
  Vec16 r;
  for (int i = 0; i < 4; ++i) r.q[i] = op(a.q[i], b.q[i]);
  return r;
}
inline Vec16 operator+(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return x + y; });
}
inline Vec16 operator-(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return x - y; });
}
inline Vec16 operator*(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return x * y; });
}
inline Vec16 operator/(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return x / y; });
}
inline Vec16 max_v(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return max_v(x, y); });
}
inline Vec16 min_v(const Vec16& a, const Vec16& b) {
  return each(a, b, [](Vec4 x, Vec4 y) { return min_v(x, y); });
}
inline Vec16 select_gt(const Vec16& a, const Vec16& b, const Vec16& if_greater,
                       const Vec16& otherwise) {
  Vec16 r;
  for (int i = 0; i < 4; ++i) r.q[i] = select_gt(a.q[i], b.q[i], if_greater.q[i], otherwise.q[i]);
  return r;
}
inline void split_float(const Vec16& x, Vec16& e, Vec16& m) {
  for (int i = 0; i < 4; ++i) split_float(x.q[i], e.q[i], m.q[i]);
}
inline Vec16 round_v(const Vec16& x) {
  return each(x, x, [](Vec4 v, Vec4) { return round_v(v); });
}
inline Vec16 pow2_v(const Vec16& n) {
  return each(n, n, [](Vec4 v, Vec4) { return pow2_v(v); });
}
template <>
inline Vec16 load_lanes<Vec16>(const float* p) {
  Vec16 r;
  for (int i = 0; i < 4; ++i) r.q[i] = load_lanes<Vec4>(p + 4 * i);
  return r;
}
inline void store(float* p, const Vec16& v) {
  for (int i = 0; i < 4; ++i) store(p + 4 * i, v.q[i]);
}
#endif

// Cube root for t in [0.008, 2]: the guess is within a few percent, and each
// Halley step cubes the relative error, so two leave only float rounding.
template <class F>
F cube_root(F t) {
  F y = cube_root_guess(t);
  for (int i = 0; i < 2; ++i) {
    const F y3 = y * y * y;
    y = y * (y3 + F(2.0f) * t) / (F(2.0f) * y3 + t);
  }
  return y;
}

// Natural logarithm and exponential for positive normal x and |x| < 87, with
// Cephes' single-precision polynomials (relative error below 1e-7). Only
// sRGB decoding of values that are not multiples of 1/255 uses them.
template <class F>
F log_v(F x) {
  F e, m;
  split_float(x, e, m);
  // Centre the mantissa on 1: m in [sqrt(1/2), sqrt(2)).
  constexpr float kSqrtHalf = 0.70710678f;
  const F shifted_e = select_gt(F(kSqrtHalf), m, e - F(1.0f), e);
  m = select_gt(F(kSqrtHalf), m, m + m - F(1.0f), m - F(1.0f));
  e = shifted_e;
  const F z = m * m;
  F y = F(7.0376836292e-2f);
  y = y * m - F(1.1514610310e-1f);
  y = y * m + F(1.1676998740e-1f);
  y = y * m - F(1.2420140846e-1f);
  y = y * m + F(1.4249322787e-1f);
  y = y * m - F(1.6668057665e-1f);
  y = y * m + F(2.0000714765e-1f);
  y = y * m - F(2.4999993993e-1f);
  y = y * m + F(3.3333331174e-1f);
  y = y * m * z;
  // ln 2 in two parts, so that e * ln 2 adds without rounding error.
  y = y + e * F(-2.12194440e-4f);
  y = y - F(0.5f) * z;
  return m + y + e * F(0.693359375f);
}

template <class F>
F exp_v(F x) {
  x = min_v(max_v(x, F(-87.0f)), F(88.0f));
  const F n = round_v(x * F(1.44269504f));
  F r = x - n * F(0.693359375f);
  r = r - n * F(-2.12194440e-4f);
  F p = F(1.9875691500e-4f);
  p = p * r + F(1.3981999507e-3f);
  p = p * r + F(8.3334519073e-3f);
  p = p * r + F(4.1665795894e-2f);
  p = p * r + F(1.6666665459e-1f);
  p = p * r + F(5.0000001201e-1f);
  p = p * r * r + r + F(1.0f);
  return p * pow2_v(n);
}

// sRGB decoding of c in [0, 1].
template <class F>
F srgb_to_linear_v(F c) {
  const F linear = c / F(12.92f);
  const F curve = exp_v(F(2.4f) * log_v((c + F(0.055f)) / F(1.055f)));
  return select_gt(c, F(0.04045f), curve, linear);
}

template <class F>
F lab_f(F t) {
  constexpr float kDelta = 6.0f / 29.0f;
  constexpr float kDeltaCube = kDelta * kDelta * kDelta;
  // The root is taken of at least delta^3 to keep black (t = 0) out of slow
  // denormals; below delta^3 the linear part is used anyway.
  const F root = cube_root(max_v(t, F(kDeltaCube)));
  const F linear = t / F(3.0f * kDelta * kDelta) + F(4.0f / 29.0f);
  return select_gt(t, F(kDeltaCube), root, linear);
}

// Linear RGB in [0, 1] -> CIELab with the Hunt adjustment applied to a and b.
template <class F>
void rgb_to_hunt_lab(F r, F g, F b, F& l, F& a, F& bb) {
  const F x = F(kRgbToXyz[0]) * r + F(kRgbToXyz[1]) * g + F(kRgbToXyz[2]) * b;
  const F y = F(kRgbToXyz[3]) * r + F(kRgbToXyz[4]) * g + F(kRgbToXyz[5]) * b;
  const F z = F(kRgbToXyz[6]) * r + F(kRgbToXyz[7]) * g + F(kRgbToXyz[8]) * b;
  const F fx = lab_f(x * F(kInvWhite[0]));
  const F fy = lab_f(y);
  const F fz = lab_f(z * F(kInvWhite[2]));
  l = F(116.0f) * fy - F(16.0f);
  a = F(0.01f) * l * (F(500.0f) * (fx - fy));
  bb = F(0.01f) * l * (F(200.0f) * (fy - fz));
}

// Filtered YCxCz -> linear RGB clamped to the displayable range -> Hunt-adjusted Lab.
template <class F>
void ycxcz_to_hunt_lab(F yy, F cx, F cz, F& l, F& a, F& b) {
  const F y = (yy + F(16.0f)) / F(116.0f);
  const F x = (y + cx / F(500.0f)) * F(kWhite[0]);
  const F z = (y - cz / F(200.0f)) * F(kWhite[2]);
  auto unit = [](F v) { return min_v(max_v(v, F(0.0f)), F(1.0f)); };
  const F r = unit(F(kXyzToRgb[0]) * x + F(kXyzToRgb[1]) * y + F(kXyzToRgb[2]) * z);
  const F g = unit(F(kXyzToRgb[3]) * x + F(kXyzToRgb[4]) * y + F(kXyzToRgb[5]) * z);
  const F bl = unit(F(kXyzToRgb[6]) * x + F(kXyzToRgb[7]) * y + F(kXyzToRgb[8]) * z);
  rgb_to_hunt_lab(r, g, bl, l, a, b);
}

template <class F>
F hyab(F l0, F a0, F b0, F l1, F a1, F b1) {
  const F da = a0 - a1, db = b0 - b1;
  return abs_v(l0 - l1) + sqrt_v(da * da + db * db);
}

// A 16-bit PNG (the baked references) holds multiples of 1/65535, which the
// 8-bit table misses: through the polynomials, FLIP on such a pair took 23.5
// ms on one thread against 16.8 ms on 8-bit levels (flip_bench). This table
// holds the polynomials' result for each of them, so the values are the same
// ones (18.7 ms), and is made the first time such a value is met.
struct Srgb16Table {
  std::vector<float> input;   // k / 65535.0f, as read_image produces it
  std::vector<float> linear;  // srgb_to_linear_v(input[k])
};

const Srgb16Table& srgb16_table() {
  static const Srgb16Table table = [] {
    constexpr std::size_t kLevels = 65536;
    Srgb16Table t{std::vector<float>(kLevels), std::vector<float>(kLevels)};
    for (std::size_t k = 0; k < kLevels; ++k) t.input[k] = static_cast<float>(k) / 65535.0f;
#if defined(__SSE2__)
    static_assert(kLevels % 16 == 0);
    for (std::size_t k = 0; k < kLevels; k += 16)
      store(t.linear.data() + k, srgb_to_linear_v(load_lanes<Vec16>(t.input.data() + k)));
#else
    for (std::size_t k = 0; k < kLevels; ++k) t.linear[k] = srgb_to_linear_v(t.input[k]);
#endif
    return t;
  }();
  return table;
}

// Column-filtered rows of one image, for one output row.
struct FilteredRow {
  const float* y;
  const float* cx;
  const float* cz;
  const float* dx;   // first x-derivative (edges)
  const float* ddx;  // second x-derivative (points)
  const float* dy;
  const float* ddy;
};

// Pixel x of a row: the HyAB distance between the two images' filtered,
// Hunt-adjusted colours, and the feature term.
template <class F>
void pixel_terms_at(const FilteredRow& r, const FilteredRow& t, int x, float* distance,
                    float* feature) {
  F l0, a0, b0, l1, a1, b1;
  ycxcz_to_hunt_lab(load_lanes<F>(r.y + x), load_lanes<F>(r.cx + x), load_lanes<F>(r.cz + x), l0,
                    a0, b0);
  ycxcz_to_hunt_lab(load_lanes<F>(t.y + x), load_lanes<F>(t.cx + x), load_lanes<F>(t.cz + x), l1,
                    a1, b1);
  store(distance + x, hyab(l0, a0, b0, l1, a1, b1));
  auto magnitude = [&](const float* u, const float* v) {
    const F a = load_lanes<F>(u + x), b = load_lanes<F>(v + x);
    return sqrt_v(a * a + b * b);
  };
  const F edge = abs_v(magnitude(r.dx, r.dy) - magnitude(t.dx, t.dy));
  const F point = abs_v(magnitude(r.ddx, r.ddy) - magnitude(t.ddx, t.ddy));
  // q_f = 0.5: a square root.
  store(feature + x, sqrt_v(F(0.70710678f) * max_v(edge, point)));
}

void pixel_terms(const FilteredRow& ref, const FilteredRow& test, float* distance, float* feature,
                 int n) {
  int x = 0;
#if defined(__SSE2__)
  for (; x + 4 <= n; x += 4) pixel_terms_at<Vec4>(ref, test, x, distance, feature);
#endif
  for (; x < n; ++x) pixel_terms_at<float>(ref, test, x, distance, feature);
}

// Half kernels: tap k is the weight at offsets +k and -k (negated at -k for
// the odd first-derivative kernel).
struct Kernels {
  int color_radius = 0;
  int feature_radius = 0;
  std::vector<float> y, cx, cz1, cz2;  // color_radius + 1 taps each
  std::vector<float> g, dg, ddg;       // feature_radius + 1 taps each
};

Kernels make_kernels(double ppd) {
  Kernels k;
  const double max_b = std::max({kBY, kBCx, kBCz1, kBCz2});
  k.color_radius = static_cast<int>(std::ceil(3.0 * std::sqrt(max_b / (2.0 * kPi * kPi)) * ppd));
  const int rc = k.color_radius;
  // exp(-pi^2 x^2 / b) with x in degrees; each kernel is scaled below.
  auto csf = [&](double b, int i) {
    const double x = i / ppd;
    return std::exp(-kPi * kPi * x * x / b);
  };
  auto full_sum = [](const std::vector<double>& half) {
    double s = half[0];
    for (std::size_t i = 1; i < half.size(); ++i) s += 2.0 * half[i];
    return s;
  };
  std::vector<double> y(rc + 1), cx(rc + 1), cz1(rc + 1), cz2(rc + 1);
  for (int i = 0; i <= rc; ++i) {
    y[i] = csf(kBY, i);
    cx[i] = csf(kBCx, i);
    // The Cz filter is a sum of two 2D Gaussians, each separable: with 1D
    // factors sqrt(a sqrt(pi / b)) exp(...), their products give exactly the
    // 2D sum a1 sqrt(pi / b1) exp(-pi^2 r^2 / b1) + a2 sqrt(...) exp(...).
    cz1[i] = std::sqrt(kACz1 * std::sqrt(kPi / kBCz1)) * csf(kBCz1, i);
    cz2[i] = std::sqrt(kACz2 * std::sqrt(kPi / kBCz2)) * csf(kBCz2, i);
  }
  const double sy = full_sum(y), scx = full_sum(cx);
  // The 2D Cz kernel sums to s1^2 + s2^2; dividing both 1D factors by its
  // square root makes that sum 1.
  const double s1 = full_sum(cz1), s2 = full_sum(cz2);
  const double scz = std::sqrt(s1 * s1 + s2 * s2);
  for (int i = 0; i <= rc; ++i) {
    k.y.push_back(static_cast<float>(y[i] / sy));
    k.cx.push_back(static_cast<float>(cx[i] / scx));
    k.cz1.push_back(static_cast<float>(cz1[i] / scz));
    k.cz2.push_back(static_cast<float>(cz2[i] / scz));
  }

  const double sigma = 0.5 * kFeatureWidthDeg * ppd;
  k.feature_radius = static_cast<int>(std::ceil(3.0 * sigma));
  const int rf = k.feature_radius;
  std::vector<double> g(rf + 1), dg(rf + 1), ddg(rf + 1);
  double dg_pos = 0, ddg_pos = 0, ddg_neg = 0;
  for (int i = 0; i <= rf; ++i) {
    g[i] = std::exp(-static_cast<double>(i) * i / (2.0 * sigma * sigma));
    dg[i] = -i * g[i];
    ddg[i] = (i * i / (sigma * sigma) - 1.0) * g[i];
    const double weight = i == 0 ? 1.0 : 2.0;  // taps at +i and -i
    dg_pos += i == 0 ? 0.0 : -dg[i];           // the -i side is the positive one
    (ddg[i] > 0 ? ddg_pos : ddg_neg) += weight * std::fabs(ddg[i]);
  }
  const double sg = full_sum(g);
  for (int i = 0; i <= rf; ++i) {
    k.g.push_back(static_cast<float>(g[i] / sg));
    // Positive and negative taps each sum to +1 and -1.
    k.dg.push_back(dg_pos > 0 ? static_cast<float>(dg[i] / dg_pos) : 0.0f);
    const double norm = ddg[i] > 0 ? ddg_pos : ddg_neg;
    k.ddg.push_back(norm > 0 ? static_cast<float>(ddg[i] / norm) : 0.0f);
  }
  return k;
}

// The filters below compute out[x] = sum_k w[k] * in[x + k] over k in [-r, r]
// (the reference tool's orientation), with in[x + k] given as row pointers so
// that the same code serves rows (shifted pointers) and columns (other rows).

// The filters are most of the work. Where the CPU has AVX2, clones built for
// it (picked once, when the program loads) run them eight floats at a time;
// the arithmetic per pixel is the same, so results do not depend on the CPU.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SG_FILTER_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SG_FILTER_CLONES
#endif

// Even kernel: out = w0 * c + sum_k w[k] * (plus[k] + minus[k]).
SG_FILTER_CLONES void filter_even(float* __restrict out, const float* const* plus,
                                  const float* const* minus, const float* w, int r, int n) {
  const float* __restrict c = plus[0];
  const float w0 = w[0];
  for (int x = 0; x < n; ++x) out[x] = w0 * c[x];
  int k = 1;
  // Two taps a pass halve the traffic on `out`.
  for (; k + 1 <= r; k += 2) {
    const float* __restrict a0 = plus[k];
    const float* __restrict b0 = minus[k];
    const float* __restrict a1 = plus[k + 1];
    const float* __restrict b1 = minus[k + 1];
    const float w1 = w[k], w2 = w[k + 1];
    for (int x = 0; x < n; ++x) out[x] += w1 * (a0[x] + b0[x]) + w2 * (a1[x] + b1[x]);
  }
  for (; k <= r; ++k) {
    const float* __restrict a0 = plus[k];
    const float* __restrict b0 = minus[k];
    const float w1 = w[k];
    for (int x = 0; x < n; ++x) out[x] += w1 * (a0[x] + b0[x]);
  }
}

// Odd kernel (w[-k] = -w[k], w[0] = 0): out = sum_k w[k] * (plus[k] - minus[k]).
SG_FILTER_CLONES void filter_odd(float* __restrict out, const float* const* plus,
                                 const float* const* minus, const float* w, int r, int n) {
  for (int x = 0; x < n; ++x) out[x] = 0.0f;
  int k = 1;
  for (; k + 1 <= r; k += 2) {
    const float* __restrict a0 = plus[k];
    const float* __restrict b0 = minus[k];
    const float* __restrict a1 = plus[k + 1];
    const float* __restrict b1 = minus[k + 1];
    const float w1 = w[k], w2 = w[k + 1];
    for (int x = 0; x < n; ++x) out[x] += w1 * (a0[x] - b0[x]) + w2 * (a1[x] - b1[x]);
  }
  for (; k <= r; ++k) {
    const float* __restrict a0 = plus[k];
    const float* __restrict b0 = minus[k];
    const float w1 = w[k];
    for (int x = 0; x < n; ++x) out[x] += w1 * (a0[x] - b0[x]);
  }
}

// Computes the error map tile by tile. Horizontally filtered rows live in a
// ring of 2R + 1 rows per channel, so each source row is converted and
// filtered once per tile; tiles are narrow enough for that ring to stay in
// cache however wide the image is.
class TileWorker {
 public:
  static constexpr int kTileWidth = 256;

  TileWorker(const Image& reference, const Image& test, const Kernels& kernels, float* out)
      : ref_(reference),
        test_(test),
        k_(kernels),
        out_(out),
        w_(reference.width),
        h_(reference.height),
        r_(std::max(kernels.color_radius, kernels.feature_radius)),
        slots_(2 * r_ + 1),
        max_width_(std::min(w_, kTileWidth)),
        padded_(max_width_ + 2 * r_),
        ring_(static_cast<std::size_t>(kRingChannels) * slots_ * max_width_),
        source_(static_cast<std::size_t>(kSourceChannels) * padded_),
        decoded_(static_cast<std::size_t>(6) * padded_),
        vertical_(static_cast<std::size_t>(kVerticalChannels + 2) * max_width_),  // + 2 scratch
        plus_(static_cast<std::size_t>(r_) + 1),
        minus_(static_cast<std::size_t>(r_) + 1) {}

  // Output rows [y0, y1), all columns.
  void run(int y0, int y1) {
    for (int x0 = 0; x0 < w_; x0 += kTileWidth) {
      x0_ = x0;
      width_ = std::min(w_ - x0, kTileWidth);
      int next = std::max(0, y0 - r_);
      for (int y = y0; y < y1; ++y) {
        const int last = std::min(h_ - 1, y + r_);
        while (next <= last) filter_source_row(next++);
        filter_columns(y);
        combine(y);
      }
    }
  }

 private:
  // Ring channels per image (image i uses [i * 7, i * 7 + 7)).
  enum { kHY, kHCx, kHCz1, kHCz2, kHG, kHDg, kHDdg, kRingPerImage };
  // Source rows per image: Y, Cx, Cz, and luminance for the features.
  enum { kSY, kSCx, kSCz, kSLum, kSourcePerImage };
  // Column-filtered rows per image.
  enum { kVY, kVCx, kVCz, kVDx, kVDdx, kVDy, kVDdy, kVerticalPerImage };
  static constexpr int kRingChannels = 2 * kRingPerImage;
  static constexpr int kSourceChannels = 2 * kSourcePerImage;
  static constexpr int kVerticalChannels = 2 * kVerticalPerImage;

  float* ring_row(int channel, int row) {
    return ring_.data() + (static_cast<std::size_t>(channel) * slots_ + row % slots_) * max_width_;
  }
  // Indexed by column minus x0_, valid from -R to width_ + R.
  float* source_row(int channel) {
    return source_.data() + static_cast<std::size_t>(channel) * padded_ + r_;
  }
  float* vertical_row(int channel) {
    return vertical_.data() + static_cast<std::size_t>(channel) * max_width_;
  }

  // Converts columns [lo, hi) of a row to YCxCz and luminance, at the source
  // rows' positions lo - x0_ onwards.
  void convert(const Image& im, int row, int lo, int hi, int image) {
    const int n = hi - lo;
    float* clamped[3];
    float* linear[3];
    for (int c = 0; c < 3; ++c) {
      clamped[c] = decoded_.data() + static_cast<std::size_t>(c) * padded_;
      linear[c] = decoded_.data() + static_cast<std::size_t>(3 + c) * padded_;
    }
    const Srgb8Table& table = srgb8_table();
    bool off_table = false;
    const float* px = im.pixel(lo, row);
    for (int i = 0; i < n; ++i, px += 3) {
      for (int c = 0; c < 3; ++c) {
        const float v = display_value(px[c]);
        const auto k = static_cast<std::size_t>(v * 255.0f + 0.5f);
        clamped[c][i] = v;
        if (table.input[k] == v) {
          linear[c][i] = table.linear[k];
        } else {
          linear[c][i] = -1.0f;  // decoded below
          off_table = true;
        }
      }
    }
    if (off_table) {
      // Multiples of 1/65535 from the 16-bit table; what is left (a float
      // image's values) through the polynomials.
      const Srgb16Table& table16 = srgb16_table();
      off_table = false;
      for (int c = 0; c < 3; ++c) {
        for (int i = 0; i < n; ++i) {
          if (linear[c][i] >= 0.0f) continue;
          const auto k = static_cast<std::size_t>(clamped[c][i] * 65535.0f + 0.5f);
          if (table16.input[k] == clamped[c][i]) {
            linear[c][i] = table16.linear[k];
          } else {
            off_table = true;
          }
        }
      }
    }
    if (off_table) {
      for (int c = 0; c < 3; ++c) {
        int i = 0;
        auto patch = [&](auto lanes) {
          using F = decltype(lanes);
          const F l = load_lanes<F>(linear[c] + i);
          store(linear[c] + i,
                select_gt(F(0.0f), l, srgb_to_linear_v(load_lanes<F>(clamped[c] + i)), l));
        };
#if defined(__SSE2__)
        for (; i + 16 <= n; i += 16) patch(Vec16());
        for (; i + 4 <= n; i += 4) patch(Vec4());
#endif
        for (; i < n; ++i) patch(0.0f);
      }
    }
    const int at = lo - x0_;
    float* __restrict sy = source_row(image * kSourcePerImage + kSY) + at;
    float* __restrict scx = source_row(image * kSourcePerImage + kSCx) + at;
    float* __restrict scz = source_row(image * kSourcePerImage + kSCz) + at;
    float* __restrict slum = source_row(image * kSourcePerImage + kSLum) + at;
    const float* __restrict lr = linear[0];
    const float* __restrict lg = linear[1];
    const float* __restrict lb = linear[2];
    for (int i = 0; i < n; ++i) {
      const float r = lr[i], g = lg[i], b = lb[i];
      const float cx = (kRgbToXyz[0] * r + kRgbToXyz[1] * g + kRgbToXyz[2] * b) * kInvWhite[0];
      const float cy = kRgbToXyz[3] * r + kRgbToXyz[4] * g + kRgbToXyz[5] * b;
      const float cz = (kRgbToXyz[6] * r + kRgbToXyz[7] * g + kRgbToXyz[8] * b) * kInvWhite[2];
      sy[i] = 116.0f * cy - 16.0f;
      scx[i] = 500.0f * (cx - cy);
      scz[i] = 200.0f * (cy - cz);
      // The features see Y rescaled to [0, 1], (Y + 16) / 116: luminance itself.
      slum[i] = cy;
    }
  }

  void filter_source_row(int row) {
    // Columns the horizontal filters read, and those of them inside the image.
    const int lo = std::max(0, x0_ - r_), hi = std::min(w_, x0_ + width_ + r_);
    for (int i = 0; i < 2; ++i) {
      convert(i == 0 ? ref_ : test_, row, lo, hi, i);
      for (int c = 0; c < kSourcePerImage; ++c) {
        float* s = source_row(i * kSourcePerImage + c);
        // Clamp to the image's edge: replicate its first and last columns.
        std::fill(s - r_, s + (lo - x0_), s[lo - x0_]);
        std::fill(s + (hi - x0_), s + width_ + r_, s[hi - x0_ - 1]);
      }
      auto horizontal = [&](int source, int ring, const std::vector<float>& w, bool odd) {
        const float* s = source_row(i * kSourcePerImage + source);
        const int r = static_cast<int>(w.size()) - 1;
        for (int k = 0; k <= r; ++k) {
          plus_[k] = s + k;
          minus_[k] = s - k;
        }
        float* dst = ring_row(i * kRingPerImage + ring, row);
        (odd ? filter_odd : filter_even)(dst, plus_.data(), minus_.data(), w.data(), r, width_);
      };
      horizontal(kSY, kHY, k_.y, false);
      horizontal(kSCx, kHCx, k_.cx, false);
      horizontal(kSCz, kHCz1, k_.cz1, false);
      horizontal(kSCz, kHCz2, k_.cz2, false);
      horizontal(kSLum, kHG, k_.g, false);
      horizontal(kSLum, kHDg, k_.dg, true);
      horizontal(kSLum, kHDdg, k_.ddg, false);
    }
  }

  void filter_columns(int y) {
    auto vertical = [&](int ring, int dst, const std::vector<float>& w, bool odd, bool add) {
      const int r = static_cast<int>(w.size()) - 1;
      for (int k = 0; k <= r; ++k) {
        plus_[k] = ring_row(ring, std::min(y + k, h_ - 1));
        minus_[k] = ring_row(ring, std::max(y - k, 0));
      }
      float* out = vertical_row(dst);
      if (!add) {
        (odd ? filter_odd : filter_even)(out, plus_.data(), minus_.data(), w.data(), r, width_);
        return;
      }
      float* tmp = vertical_row(kVerticalChannels);  // scratch row past the outputs
      filter_even(tmp, plus_.data(), minus_.data(), w.data(), r, width_);
      for (int x = 0; x < width_; ++x) out[x] += tmp[x];
    };
    for (int i = 0; i < 2; ++i) {
      const int ri = i * kRingPerImage, vi = i * kVerticalPerImage;
      vertical(ri + kHY, vi + kVY, k_.y, false, false);
      vertical(ri + kHCx, vi + kVCx, k_.cx, false, false);
      vertical(ri + kHCz1, vi + kVCz, k_.cz1, false, false);
      vertical(ri + kHCz2, vi + kVCz, k_.cz2, false, true);
      // Edges: d/dx is the x-derivative row filtered with the Gaussian, d/dy
      // the Gaussian row filtered with the derivative; points likewise.
      vertical(ri + kHDg, vi + kVDx, k_.g, false, false);
      vertical(ri + kHDdg, vi + kVDdx, k_.g, false, false);
      vertical(ri + kHG, vi + kVDy, k_.dg, true, false);
      vertical(ri + kHG, vi + kVDdy, k_.ddg, false, false);
    }
  }

  void combine(int y) {
    auto filtered = [&](int i) {
      const int v = i * kVerticalPerImage;
      return FilteredRow{vertical_row(v + kVY),  vertical_row(v + kVCx),  vertical_row(v + kVCz),
                         vertical_row(v + kVDx), vertical_row(v + kVDdx), vertical_row(v + kVDy),
                         vertical_row(v + kVDdy)};
    };
    float* distance = vertical_row(kVerticalChannels);
    float* feature = vertical_row(kVerticalChannels + 1);
    pixel_terms(filtered(0), filtered(1), distance, feature, width_);

    const float cmax = max_color_distance();
    const float pccmax = kColorCutoff * cmax;
    float* out = out_ + static_cast<std::size_t>(y) * w_ + x0_;
    for (int x = 0; x < width_; ++x) {
      float color = 0.0f;
      if (distance[x] > 0.0f) {
        color = std::pow(distance[x], kColorExponent);
        color = color < pccmax ? color * (kColorCutoffMap / pccmax)
                               : kColorCutoffMap +
                                     (color - pccmax) / (cmax - pccmax) * (1.0f - kColorCutoffMap);
      }
      const float exponent = 1.0f - feature[x];
      if (exponent == 1.0f) {
        out[x] = color;
      } else if (color == 0.0f) {
        out[x] = exponent > 0.0f ? 0.0f : 1.0f;  // pow(0, e) as std::pow defines it
      } else {
        out[x] = std::pow(color, exponent);
      }
    }
  }

  static float max_color_distance() {
    static const float cmax = [] {
      float g[3], b[3];
      rgb_to_hunt_lab(0.0f, 1.0f, 0.0f, g[0], g[1], g[2]);
      rgb_to_hunt_lab(0.0f, 0.0f, 1.0f, b[0], b[1], b[2]);
      return std::pow(hyab(g[0], g[1], g[2], b[0], b[1], b[2]), kColorExponent);
    }();
    return cmax;
  }

  const Image& ref_;
  const Image& test_;
  const Kernels& k_;
  float* out_;
  const int w_, h_, r_, slots_, max_width_, padded_;
  int x0_ = 0, width_ = 0;  // the tile being computed
  std::vector<float> ring_, source_, decoded_, vertical_;
  std::vector<const float*> plus_, minus_;
};

// Sorts positive floats (infinity included) by their bit patterns, which
// order as the values do, in three counting passes over 11, 11 and 10 bits:
// a failing render has a hundred thousand non-zero errors or more, and
// std::sort spent a fifth of a compare on them. The passes go back and forth
// between `values` and one scratch buffer, read and written as bits.
void sort_positive(std::vector<float>& values) {
  const std::size_t n = values.size();
  if (n < 256) {
    std::sort(values.begin(), values.end());
    return;
  }
  auto bits = [](const float* p) { return std::bit_cast<std::uint32_t>(*p); };
  std::array<std::array<std::uint32_t, 2048>, 3> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = bits(&values[i]);
    ++counts[0][k & 2047u];
    ++counts[1][(k >> 11) & 2047u];
    ++counts[2][k >> 22];
  }
  std::vector<float> scratch(n);
  float* from = values.data();
  float* to = scratch.data();
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 11 * pass;
    auto& count = counts[static_cast<std::size_t>(pass)];
    if (count[(bits(from) >> shift) & 2047u] == n) continue;  // one digit throughout
    std::uint32_t offset = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = offset;
      offset += here;
    }
    for (std::size_t i = 0; i < n; ++i) to[count[(bits(from + i) >> shift) & 2047u]++] = from[i];
    std::swap(from, to);
  }
  if (from != values.data()) values.swap(scratch);
}

}  // namespace

double pixels_per_degree(double distance_m, double width_m, double resolution_px) {
  return distance_m * (resolution_px / width_m) * kPi / 180.0;
}

FloatMap flip_error_map(const Image& reference, const Image& test, const FlipOptions& options) {
  if (reference.empty() || reference.width != test.width || reference.height != test.height ||
      reference.pixels.size() != test.pixels.size()) {
    return FloatMap();
  }
  const double ppd = options.pixels_per_degree > 0 && std::isfinite(options.pixels_per_degree)
                         ? options.pixels_per_degree
                         : kDefaultPixelsPerDegree;
  const Kernels kernels = make_kernels(ppd);
  FloatMap out(reference.width, reference.height);
  const int h = reference.height;
  const int threads = std::clamp(options.threads, 1, h);
  const int band = (h + threads - 1) / threads;
  std::vector<std::function<void()>> bands;
  for (int y0 = 0; y0 < h; y0 += band) {
    bands.emplace_back([&, y0] {
      TileWorker(reference, test, kernels, out.values.data()).run(y0, std::min(h, y0 + band));
    });
  }
  // A failure in a band (running out of memory) reaches the caller as it
  // would with one thread, not the end of the program.
  run_in_parallel(bands, threads);
  return out;
}

ErrorStatistics error_statistics(const FloatMap& errors) {
  ErrorStatistics s;
  if (errors.values.empty()) return s;
  // Only the non-zero errors are sorted: where images agree (most of a
  // passing render) the error is 0, and zeros change neither the sums nor
  // where a running sum crosses a share, so the figures are the same.
  std::vector<float> sorted;
  sorted.reserve(errors.values.size());  // pages are touched only where written
  bool all_positive = true;
  for (float v : errors.values) {
    if (v != 0.0f) {
      sorted.push_back(v);
      all_positive = all_positive && v > 0.0f;
    }
  }
  const bool has_zeros = sorted.size() < errors.values.size();
  if (all_positive) {
    sort_positive(sorted);
  } else {
    std::sort(sorted.begin(), sorted.end());  // NaN or negative: not FLIP's, but kept defined
  }
  double sum = 0;
  for (float v : sorted) sum += v;
  s.mean = sum / static_cast<double>(errors.values.size());
  s.min = sorted.empty() ? 0.0f : (has_zeros ? std::min(sorted.front(), 0.0f) : sorted.front());
  s.max = sorted.empty() ? 0.0f : (has_zeros ? std::max(sorted.back(), 0.0f) : sorted.back());
  // The tool's weighted percentile: the first value, in ascending order, at
  // which the running sum of values passes the given share of their total.
  const double shares[3] = {0.25, 0.5, 0.75};
  double found[3] = {0, 0, 0};
  int next = 0;
  double running = 0;
  for (std::size_t i = 0; i < sorted.size() && next < 3; ++i) {
    running += sorted[i];
    while (next < 3 && running > shares[next] * sum) found[next++] = sorted[i];
  }
  s.first_weighted_quartile = found[0];
  s.weighted_median = found[1];
  s.third_weighted_quartile = found[2];
  return s;
}

}  // namespace sg
