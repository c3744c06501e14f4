// The verdict on one render: FLIP, a position-tolerant mask that excuses
// rasterisation differences at silhouettes, and statistics a person can act on.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "shadergrade/flip.hpp"
#include "shadergrade/image.hpp"

namespace sg {

struct Tolerance {
  double error_threshold = 0.2;               // FLIP above this makes a pixel "differing"
  double max_error_share = 0.001;             // share of differing, unexcused pixels allowed
  double max_mean_error = 0.05;               // bound on mean FLIP (catches global colour errors)
  double mask_color_threshold = 8.0 / 255.0;  // per-channel match for the mask
  int mask_radius = 1;                        // neighbourhood searched by the mask
};

// Axis-aligned pixel rectangle, inclusive; empty when x0 > x1.
struct PixelRegion {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

// 1 where a pixel is excused: within `radius` of it the reference has a pixel
// matching the test pixel (every channel within `threshold`) and the test has
// a pixel matching the reference pixel (checked both ways, as dEQP does).
// Images of different sizes give an empty mask.
std::vector<std::uint8_t> position_tolerant_mask(const Image& reference, const Image& test,
                                                 double threshold, int radius);

struct Comparison {
  FloatMap flip;                      // raw FLIP map
  std::vector<std::uint8_t> excused;  // the position-tolerant mask
  ErrorStatistics stats;              // of the raw FLIP map
  std::int64_t differing_pixels = 0;  // unexcused pixels with FLIP > threshold
  double differing_share = 0;         // differing_pixels / all pixels
  PixelRegion differing_region;       // bounding box of the differing pixels
  // Mean over the differing pixels of (test - reference), display values:
  // positive = the student's image is brighter there.
  double mean_luminance_delta = 0;
  double mean_channel_delta[3] = {0, 0, 0};
  bool share_ok = true;
  bool mean_ok = true;
  // The images differ in size (or one is empty): nothing was compared, the
  // maps are empty, differing_share is 1 and both checks fail.
  bool size_mismatch = false;
  bool passed() const { return share_ok && mean_ok; }
};

// Whether a comparison that passes keeps its maps (flip, excused): a grader
// that keeps nothing of a passing scene asks for them only when it fails,
// and identical images (most scenes of a correct submission) then cost no
// map at all.
enum class MapsKept { always, when_failing };

// Compares a test render with a reference under a tolerance. Images of
// different sizes are not compared: the result has size_mismatch set and fails.
// The deltas use display values, i.e. both images clamped to [0, 1].
Comparison compare_images(const Image& reference, const Image& test, const Tolerance& tolerance,
                          const FlipOptions& flip_options = {}, MapsKept maps = MapsKept::always);

// The pixels of an image whose display luminance reaches a threshold: their
// number and centroid. Describes a specular highlight.
struct BrightRegion {
  std::int64_t pixels = 0;
  double x = 0, y = 0;  // centroid; meaningful when pixels > 0
};
BrightRegion bright_region(const Image& image, double threshold);

// Largest display luminance (Rec. 709, channels clamped to [0, 1]).
double max_luminance(const Image& image);

// The highlight of the reference (pixels within 15% of its peak luminance)
// against the test image's, so that a report can say "dimmer", "wider",
// "narrower", "elsewhere" or "missing" for what really differs.
// has_highlight is false when the reference has none: a dim image, or a
// bright area too large to be a highlight.
struct HighlightChange {
  bool has_highlight = false;
  BrightRegion reference;  // the reference's highlight
  double reference_peak = 0;
  // Around the reference's highlight (within four of its radii, at least
  // 12 px), for each image: the brightest level there, the mean luminance
  // on the rim of that disc (the light around the highlight), and the
  // pixels above half-way from the rim's level to the peak. Measured so, a
  // dimmer highlight of the right shape keeps its size and place; a peak no
  // brighter than the rim is no highlight.
  struct Local {
    double peak = 0;
    double rim = 0;
    BrightRegion half_maximum;
  };
  Local reference_local;
  Local local;
  // The test image's brightest spot anywhere: its pixels within 15% of its
  // peak, when that peak is a highlight (small, and brighter than the local one).
  double test_peak = 0;
  BrightRegion brightest;
  // Mean test / mean reference luminance over the reference's highlight pixels.
  double brightness_ratio = 1;
  // Mean colour of each image over those pixels, each normalised to sum 1.
  double reference_chroma[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double test_chroma[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
};
HighlightChange compare_highlights(const Image& reference, const Image& test);

// How a test image relates to its reference as a whole, fitted over the
// pixels that are lit in both (neither background, taken as the colour of
// the reference's corner, nor clipped at 1): a uniform gain (test = k ref),
// a gain per channel (a tint), and a power (test = ref^p, a gamma), each
// with the RMS difference it leaves, beside that of the images as they are.
struct ImageRelation {
  std::int64_t pixels = 0;  // pixels fitted
  double rms_test = 0;      // of the test image's values themselves
  double rms_as_is = 0;
  double gain = 1, rms_gain = 0;
  double channel_gain[3] = {1, 1, 1};
  double rms_channel_gain = 0;
  double exponent = 1, rms_exponent = 0;
};
ImageRelation relate_images(const Image& reference, const Image& test);

// Which of ImageRelation's models explains the difference, when one does:
// it leaves at most 30% of the RMS difference, under 0.02 and under 15% of
// the test image's RMS value, and what it changes is material (a gain 4% off 1, a power 20% off 1, channels 8% apart).
enum class GlobalChange { none, intensity, tint, power };
GlobalChange global_change(const ImageRelation& relation);

// What the reports describe a failing scene by, beside the FLIP numbers:
// the whole image's relation to the reference and what became of the
// highlight. A check describes each failing scene in three to five reports
// (terminal, HTML, Gradescope, JUnit, ...), and measuring takes milliseconds,
// so it is measured once (measure_differences in report.hpp).
struct DifferenceMeasures {
  ImageRelation relation;
  // Only where no global change explains the image (global_change is
  // none): only then is the highlight described.
  std::optional<HighlightChange> highlight;
};
DifferenceMeasures measure_difference(const Image& reference, const Image& test);

// Whether the test image is the reference darkened by a falloff with a
// distance known per pixel (the distance to the light, say): the ratio of
// their luminances fitted as 1 / (a + b d + c d^2) over the well-lit pixels
// that `distance` covers (negative: not covered), once more without the
// worst-fitting tenth. It explains the image when it leaves under 4% of the
// mean ratio, under half of the ratio's own spread and under 70% of what a
// ratio depending on the brightness alone leaves (a term missing
// everywhere), and the fitted falloff changes the light by at least 20%
// across the pixels.
struct FalloffFit {
  std::int64_t pixels = 0;
  double a = 1, b = 0, c = 0;
  double relative_rms = 0;  // of ratio - fit, over the mean ratio
  double spread = 0;        // of the ratio itself, over its mean
  double falloff = 1;       // largest fitted ratio over the smallest
  bool explains = false;
};
FalloffFit fit_falloff(const Image& reference, const Image& test,
                       const std::vector<float>& distance);

// Whether the test image is the reference with the light's part scaled by
// one factor: test = g ref + h per channel over the pixels lit in both, the
// offset h being the unscaled ambient's share (h = (1 - g) a with an
// ambient a from 0 to 0.5), or 0 where the ambient is scaled too. It
// explains the image when it leaves at most 30% of the RMS difference,
// under 0.02 and under 15% of the test image's RMS value, and 10% of the
// test image's own variation (which is 0.02 at least: a flat image is a
// gain of anything flat), and the gain is at least 15% off 1. A light power (LightPower = 50) or an attenuation
// that is about constant over a scene's distances draws this.
struct GainFit {
  std::int64_t pixels = 0;
  double gain = 1;
  double offset[3] = {0, 0, 0};
  double rms = 0;        // left by the fit
  double rms_as_is = 0;  // of the difference itself
  bool explains = false;
};
GainFit fit_light_gain(const Image& reference, const Image& test);

}  // namespace sg
