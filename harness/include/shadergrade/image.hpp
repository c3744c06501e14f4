// In-memory images and their files. Pixel values are kept as stored: a PNG's
// 8-bit values divided by 255 are display-encoded (sRGB) values in [0, 1], and
// so is a render, which holds what an 8-bit framebuffer would show.
#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg {

// Allocates buffers of a megabyte or more on 2 MiB boundaries and asks the
// kernel for transparent huge pages there. A 512x512 float image spans 768
// ordinary pages, and in a virtual machine each first touch of a page costs
// about as much as FLIP spends on sixty pixels; with huge pages it is two.
void* allocate_large_buffer(std::size_t bytes);
void free_large_buffer(void* p, std::size_t bytes);

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) {}  // NOLINT: rebinding
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_large_buffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { free_large_buffer(p, n * sizeof(T)); }
  // A buffer made with a size alone (`FloatBuffer(n)`, `resize(n)`) is left
  // unwritten, for a decoder that fills every value itself: writing zeros
  // first touches every page once more. Give a fill value to get one.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  bool operator==(const LargeBufferAllocator&) const { return true; }
  bool operator!=(const LargeBufferAllocator&) const { return false; }
};

using FloatBuffer = std::vector<float, LargeBufferAllocator<float>>;

// RGB image, 3 floats per pixel, row 0 at the top (as image files store it).
struct Image {
  int width = 0;
  int height = 0;
  FloatBuffer pixels;

  Image() = default;
  Image(int w, int h, float fill = 0.0f)
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, fill) {}
  // Pixels left unwritten, for a caller that writes every one of them.
  struct Unfilled {};
  Image(int w, int h, Unfilled)
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3) {}

  bool empty() const { return width <= 0 || height <= 0; }
  float* pixel(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const float* pixel(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
  }
};

// One float per pixel (an error map), row 0 at the top.
struct FloatMap {
  int width = 0;
  int height = 0;
  FloatBuffer values;

  FloatMap() = default;
  FloatMap(int w, int h, float fill = 0.0f)
      : width(w), height(h), values(static_cast<std::size_t>(w) * h, fill) {}

  float& at(int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; }
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

// Reads any format OpenImageIO knows (PNG, EXR, JPEG, TIFF, ...). Grey images
// are expanded to RGB, alpha is dropped; values are returned as stored.
Result<Image> read_image(const std::filesystem::path& path);

// Writes by extension: .png as 8-bit unless `bits` is 16, .exr as half floats,
// anything else as OpenImageIO chooses. Values are clamped to [0, 1] for
// integer formats. The file is written to a temporary name and renamed, so a
// reader never sees half a file.
Diagnostics write_image(const Image& image, const std::filesystem::path& path, int bits = 8);

// Clamps every channel to [0, 1] (what a display shows).
void clamp_to_unit(Image& image);

// Rounds every channel to the nearest multiple of 1/255 (what an 8-bit target stores).
void quantize_to_8bit(Image& image);
void quantize_to_8bit(float* values, std::size_t count);

// A value as a display shows it: clamped to [0, 1], and NaN, which no
// display can show, to 0 (written so that every comparison with NaN fails
// towards 0).
inline float display_value(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// The 8-bit level nearest to display_value(v), halves up:
// std::lround(v * 255) exactly, in a form that vectorises.
inline std::uint8_t nearest_8bit_level(float v) {
  const float x = display_value(v) * 255.0f;
  // floor(x + 0.5) is std::round for x >= 0 except just below 0.5, where
  // the addition rounds up; the fix-up keeps it exact (r - 0.5 is exact).
  int r = static_cast<int>(x + 0.5f);
  if (x < static_cast<float>(r) - 0.5f) r -= 1;
  return static_cast<std::uint8_t>(r);
}

// Places images side by side, left to right, with `gap` pixels of `gap_value`
// between them; images of different heights are top-aligned.
Image side_by_side(const std::vector<const Image*>& images, int gap = 4, float gap_value = 1.0f);

}  // namespace sg
