// Times flip_error_map on synthetic render-like pairs: a smoothly shaded
// scene with a little noise, against a copy shifted by a pixel with a slight
// colour change (so every filter and the colour pipeline do real work).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "shadergrade/flip.hpp"
#include "shadergrade/image.hpp"

namespace {

// `bits`: 8 or 16 to hold only what an 8- or 16-bit PNG can, else floats.
sg::Image shaded(int w, int h, int shift, float gain, int bits) {
  sg::Image im(w, h);
  std::uint32_t state = 12345;
  auto noise = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f - 0.5f;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = static_cast<float>(x + shift) / static_cast<float>(w);
      const float v = static_cast<float>(y) / static_cast<float>(h);
      const float dx = u - 0.5f, dy = v - 0.5f;
      const float disc = dx * dx + dy * dy < 0.09f ? 1.0f : 0.3f;  // a hard silhouette
      float* p = im.pixel(x, y);
      p[0] = gain * disc * (0.5f + 0.5f * std::sin(6.0f * u)) + 0.02f * noise();
      p[1] = gain * disc * (0.5f + 0.4f * std::cos(5.0f * v)) + 0.02f * noise();
      p[2] = gain * (0.3f + 0.6f * u * v) + 0.02f * noise();
    }
  }
  sg::clamp_to_unit(im);
  if (bits == 8) sg::quantize_to_8bit(im);
  if (bits == 16) {
    for (float& v : im.pixels) v = std::round(v * 65535.0f) / 65535.0f;  // as a 16-bit PNG reads
  }
  return im;
}

// Arguments: width, height, threads, and the bits a channel holds: 8 (as
// renders are), 16 (as baked references are) or 0 (floats).
void BM_FlipErrorMap(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const int bits = static_cast<int>(state.range(3));
  const sg::Image reference = shaded(w, h, 0, 1.0f, bits);
  const sg::Image test = shaded(w, h, 1, 0.97f, bits);
  sg::FlipOptions options;
  options.threads = static_cast<int>(state.range(2));
  for (auto _ : state) {
    sg::FloatMap map = sg::flip_error_map(reference, test, options);
    benchmark::DoNotOptimize(map.values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * w * h);
}

BENCHMARK(BM_FlipErrorMap)
    ->ArgNames({"w", "h", "threads", "bits"})
    ->Args({512, 512, 1, 8})
    ->Args({512, 512, 2, 8})
    ->Args({1920, 1080, 1, 8})
    ->Args({1920, 1080, 2, 8})
    ->Args({512, 512, 1, 16})
    ->Args({512, 512, 1, 0})  // float input: no decoding table
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
