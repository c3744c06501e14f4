#include <gtest/gtest.h>

#include <cmath>

#include "shadergrade/compare.hpp"

namespace sg {
namespace {

// A grey disc of radius 60 with a white spot of the given radius at (cx, cy).
Image spot_image(double cx, double cy, double radius) {
  Image im(128, 128);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      float* p = im.pixel(x, y);
      const bool disc = std::hypot(x - 64.0, y - 64.0) < 60;
      const bool spot = std::hypot(x - cx, y - cy) < radius;
      const float v = spot ? 1.0f : (disc ? 0.4f : 0.0f);
      p[0] = p[1] = p[2] = v;
    }
  }
  return im;
}

TEST(BrightRegion, CountsPixelsAndFindsTheCentroid) {
  const BrightRegion r = bright_region(spot_image(40, 70, 5), 0.9);
  EXPECT_GT(r.pixels, 60);
  EXPECT_LT(r.pixels, 100);
  EXPECT_NEAR(r.x, 40, 0.5);
  EXPECT_NEAR(r.y, 70, 0.5);
}

TEST(CompareHighlights, SeesAWiderHighlight) {
  const HighlightChange c = compare_highlights(spot_image(64, 64, 5), spot_image(64, 64, 12));
  ASSERT_TRUE(c.has_highlight);
  EXPECT_GT(c.local.half_maximum.pixels, 4 * c.reference_local.half_maximum.pixels);
  EXPECT_NEAR(c.brightness_ratio, 1, 1e-9);
}

TEST(CompareHighlights, SeesAMovedAndAMissingHighlight) {
  const HighlightChange moved = compare_highlights(spot_image(40, 40, 5), spot_image(90, 80, 5));
  ASSERT_TRUE(moved.has_highlight);
  EXPECT_NEAR(moved.brightest.x - moved.reference.x, 50, 1);
  EXPECT_NEAR(moved.brightest.y - moved.reference.y, 40, 1);
  const HighlightChange missing = compare_highlights(spot_image(40, 40, 5), spot_image(0, 0, 0));
  ASSERT_TRUE(missing.has_highlight);
  EXPECT_LT(missing.local.peak, 1.15 * missing.local.rim);  // a plateau, no peak
}

TEST(CompareHighlights, ADimmerHighlightKeepsItsSizeAndPlace) {
  Image dim = spot_image(64, 64, 5);
  for (float& v : dim.pixels)
    if (v == 1.0f) v = 0.7f;
  const HighlightChange c = compare_highlights(spot_image(64, 64, 5), dim);
  ASSERT_TRUE(c.has_highlight);
  EXPECT_NEAR(c.brightness_ratio, 0.7, 1e-6);
  EXPECT_EQ(c.local.half_maximum.pixels, c.reference_local.half_maximum.pixels);
  EXPECT_NEAR(c.local.half_maximum.x, c.reference_local.half_maximum.x, 1e-9);
}

TEST(CompareHighlights, ATintIsSeenInTheHighlightsColour) {
  Image red = spot_image(64, 64, 5);
  for (int y = 0; y < red.height; ++y)
    for (int x = 0; x < red.width; ++x)
      if (red.pixel(x, y)[0] == 1.0f) red.pixel(x, y)[1] = red.pixel(x, y)[2] = 0.5f;
  const HighlightChange c = compare_highlights(spot_image(64, 64, 5), red);
  EXPECT_NEAR(c.reference_chroma[0], 1.0 / 3, 1e-9);
  EXPECT_NEAR(c.test_chroma[0], 0.5, 1e-9);
}

// A shaded disc on black, nowhere clipped.
Image shaded(int size = 128) {
  Image im(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (std::hypot(x - size / 2.0, y - size / 2.0) >= size * 0.45) continue;
      float* p = im.pixel(x, y);
      const float v = 0.05f + 0.8f * static_cast<float>(x) / static_cast<float>(size);
      p[0] = v, p[1] = 0.6f * v, p[2] = 0.4f * v;
    }
  return im;
}

TEST(RelateImages, FindsTheGainTheTintAndThePower) {
  const Image ref = shaded();
  Image half = ref, tinted = ref, encoded = ref;
  for (std::size_t i = 0; i < ref.pixels.size(); ++i) {
    half.pixels[i] *= 0.5f;
    tinted.pixels[i] *= i % 3 == 0 ? 1.0f : 0.7f;
    encoded.pixels[i] = std::pow(encoded.pixels[i], 1 / 2.2f);
  }
  const ImageRelation same = relate_images(ref, ref);
  EXPECT_GT(same.pixels, 5000);
  EXPECT_EQ(global_change(same), GlobalChange::none);

  const ImageRelation g = relate_images(ref, half);
  EXPECT_NEAR(g.gain, 0.5, 1e-4);
  EXPECT_LT(g.rms_gain, 1e-5);
  EXPECT_EQ(global_change(g), GlobalChange::intensity);

  const ImageRelation t = relate_images(ref, tinted);
  EXPECT_NEAR(t.channel_gain[0], 1.0, 1e-4);
  EXPECT_NEAR(t.channel_gain[1], 0.7, 1e-4);
  EXPECT_EQ(global_change(t), GlobalChange::tint);

  const ImageRelation p = relate_images(ref, encoded);
  EXPECT_NEAR(p.exponent, 1 / 2.2, 1e-3);
  EXPECT_EQ(global_change(p), GlobalChange::power);
}

TEST(RelateImages, ALocalChangeOrTooFewPixelsIsNoGlobalChange) {
  const Image ref = shaded();
  Image local = ref;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) local.pixel(x, y)[c] *= 0.3f;
  EXPECT_EQ(global_change(relate_images(ref, local)), GlobalChange::none);
  const Image tiny = shaded(12);
  Image tiny_half = tiny;
  for (float& v : tiny_half.pixels) v *= 0.5f;
  EXPECT_EQ(global_change(relate_images(tiny, tiny_half)), GlobalChange::none);
}

TEST(CompareHighlights, ADimOrEvenImageHasNone) {
  Image dim(64, 64, 0.2f);
  EXPECT_FALSE(compare_highlights(dim, dim).has_highlight);
  Image bright(64, 64, 0.9f);  // everything is "the brightest pixel"
  EXPECT_FALSE(compare_highlights(bright, bright).has_highlight);
}

// The distance to a light at the image's upper right, for the disc's pixels.
std::vector<float> light_distance(const Image& im) {
  std::vector<float> d(static_cast<std::size_t>(im.width) * im.height, -1.0f);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.pixel(x, y)[0] > 0)
        d[static_cast<std::size_t>(y) * im.width + x] =
            static_cast<float>(std::hypot(x - 140.0, y + 20.0) / 20.0);
  return d;
}

TEST(FitFalloff, FindsALightThatFallsOffWithDistance) {
  const Image ref = shaded();
  const std::vector<float> d = light_distance(ref);
  Image attenuated = ref;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const float dist = d[static_cast<std::size_t>(y) * ref.width + x];
      if (dist < 0) continue;
      const float k = 1.0f / (1.0f + 0.09f * dist + 0.032f * dist * dist);
      for (int c = 0; c < 3; ++c) attenuated.pixel(x, y)[c] *= k;
    }
  const FalloffFit fit = fit_falloff(ref, attenuated, d);
  EXPECT_TRUE(fit.explains) << fit.relative_rms << " " << fit.spread << " " << fit.falloff;
  EXPECT_NEAR(fit.b, 0.09, 0.01);
  EXPECT_NEAR(fit.c, 0.032, 0.005);
}

TEST(FitFalloff, AUniformOrRegionalChangeIsNoFalloff) {
  const Image ref = shaded();
  const std::vector<float> d = light_distance(ref);
  Image dimmer = ref, corner = ref;
  for (float& v : dimmer.pixels) v *= 0.6f;
  EXPECT_FALSE(fit_falloff(ref, dimmer, d).explains);
  for (int y = 70; y < 128; ++y)
    for (int x = 0; x < 50; ++x)
      for (int c = 0; c < 3; ++c) corner.pixel(x, y)[c] *= 0.4f;
  EXPECT_FALSE(fit_falloff(ref, corner, d).explains);
  EXPECT_FALSE(fit_falloff(ref, ref, d).explains);
  // The ambient term missing: every pixel darker by the same amount, the
  // dim ones (far from the light here) the most.
  Image no_ambient = ref;
  for (float& v : no_ambient.pixels)
    if (v > 0) v = std::max(0.0f, v - 0.04f);
  EXPECT_FALSE(fit_falloff(ref, no_ambient, d).explains);
}

// A lit disc: an ambient part (0.05, 0.03, 0.02) and a light's part.
Image ambient_and_light(float light_scale) {
  Image im(128, 128);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      if (std::hypot(x - 64.0, y - 64.0) >= 57.6) continue;
      const float light = light_scale * 0.7f * static_cast<float>(x) / 128.0f;
      const float ambient[3] = {0.05f, 0.03f, 0.02f};
      const float colour[3] = {1.0f, 0.6f, 0.4f};
      for (int c = 0; c < 3; ++c) im.pixel(x, y)[c] = ambient[c] + light * colour[c];
    }
  return im;
}

TEST(FitLightGain, FindsTheLightScaledWithOrWithoutItsAmbient) {
  const Image ref = ambient_and_light(1.0f);
  // The light's part a third as strong; the ambient as it was.
  const GainFit dim = fit_light_gain(ref, ambient_and_light(1.0f / 3));
  EXPECT_TRUE(dim.explains) << dim.rms << " " << dim.rms_as_is;
  EXPECT_NEAR(dim.gain, 1.0 / 3, 0.01);
  EXPECT_NEAR(dim.offset[0], (1 - 1.0 / 3) * 0.05, 0.003);
  // Everything scaled, the ambient too (the whole sum divided, say).
  Image all = ref;
  for (float& v : all.pixels) v *= 0.7f;
  const GainFit whole = fit_light_gain(ref, all);
  EXPECT_TRUE(whole.explains);
  EXPECT_NEAR(whole.gain, 0.7, 0.01);
  EXPECT_NEAR(whole.offset[1], 0.0, 1e-9);
}

TEST(FitLightGain, AnAmbientChangeAGammaOrALocalChangeIsNoGain) {
  const Image ref = ambient_and_light(1.0f);
  EXPECT_FALSE(fit_light_gain(ref, ref).explains);
  // A little off 1 is not material.
  EXPECT_FALSE(fit_light_gain(ref, ambient_and_light(0.95f)).explains);
  // The ambient missing: the same light, less an offset.
  Image no_ambient = ref;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      float* p = no_ambient.pixel(x, y);
      const float ambient[3] = {0.05f, 0.03f, 0.02f};
      if (p[0] > 0)
        for (int c = 0; c < 3; ++c) p[c] -= ambient[c];
    }
  EXPECT_FALSE(fit_light_gain(ref, no_ambient).explains);
  Image encoded = ref;
  for (float& v : encoded.pixels) v = std::pow(v, 1 / 2.2f);
  EXPECT_FALSE(fit_light_gain(ref, encoded).explains);
  // One region darker, the rest as it was.
  Image corner = ref;
  for (int y = 70; y < 128; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) corner.pixel(x, y)[c] *= 0.4f;
  EXPECT_FALSE(fit_light_gain(ref, corner).explains);
  // A flat colour is no gain of a shaded image, nor of a nearly flat one.
  Image flat(128, 128), nearly_flat = ref;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      if (ref.pixel(x, y)[0] > 0)
        for (int c = 0; c < 3; ++c) flat.pixel(x, y)[c] = 0.3f;
  for (float& v : nearly_flat.pixels)
    if (v > 0) v = 0.5f + 0.01f * v;
  EXPECT_FALSE(fit_light_gain(ref, flat).explains);
  EXPECT_FALSE(fit_light_gain(nearly_flat, flat).explains);
  // A brighter ambient is an offset, not a gain: (1 - g) a would need g < 1.
  Image grey_ambient = ref;
  for (float& v : grey_ambient.pixels)
    if (v > 0) v += 0.1f;
  EXPECT_FALSE(fit_light_gain(ref, grey_ambient).explains);
}

}  // namespace
}  // namespace sg

