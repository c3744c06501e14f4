#include "shadergrade/image.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "shadergrade/shared_library.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "png_codec.hpp"
#include "shadergrade/files.hpp"

namespace sg {

namespace {

constexpr std::size_t kLarge = 1u << 20, kHuge = 2u << 20;

// Freed large buffers are kept for the next allocation of the same size, up
// to a bound: a check allocates and frees dozens of same-sized images, and
// in a fresh process every new page costs a fault, zeroing and (with huge
// pages) compaction, which took a third of a failing check's time.
class BufferPool {
 public:
  static constexpr std::size_t kKeptBytes = 256u << 20;

  void* take(std::size_t rounded) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = free_.find(rounded);
    if (it == free_.end() || it->second.empty()) return nullptr;
    void* p = it->second.back();
    it->second.pop_back();
    kept_ -= rounded;
    return p;
  }

  // False when the pool is full: the caller frees the buffer.
  bool give(void* p, std::size_t rounded) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (kept_ + rounded > kKeptBytes) return false;
    free_[rounded].push_back(p);
    kept_ += rounded;
    return true;
  }

 private:
  std::mutex mutex_;
  std::map<std::size_t, std::vector<void*>> free_;
  std::size_t kept_ = 0;
};

BufferPool& pool() {
  static auto* instance = new BufferPool;  // never destroyed: buffers may be freed at exit
  return *instance;
}

std::size_t rounded_size(std::size_t bytes) { return (bytes + kHuge - 1) / kHuge * kHuge; }

}  // namespace

void* allocate_large_buffer(std::size_t bytes) {
  if (bytes < kLarge) return ::operator new(bytes);
  const std::size_t rounded = rounded_size(bytes);
  if (void* reused = pool().take(rounded)) return reused;
  void* p = std::aligned_alloc(kHuge, rounded);
  if (p == nullptr) throw std::bad_alloc();
  // Only advice: where huge pages are off, ordinary pages serve.
  (void)madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_large_buffer(void* p, std::size_t bytes) {
  if (bytes < kLarge) {
    ::operator delete(p);
  } else if (!pool().give(p, rounded_size(bytes))) {
    std::free(p);
  }
}

namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginName = "libshadergrade_oiio.so";

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

namespace {

// OpenImageIO is loaded on first use, not at start-up: Debian builds it with
// OpenCV, FFmpeg, GDAL, DCMTK and more, and mapping those ~250 libraries
// costs about 0.4 s per process, more than a whole warm check of Sheet 1.
// A check whose textures and references come from the cache never needs it.
struct Codec {
  using Read = int (*)(const char*, int*, int*, float**, char**);
  using Write = int (*)(const char*, const char*, int, int, const float*, int, char**);
  using Free = void (*)(void*);
  Read read = nullptr;
  Write write = nullptr;
  Free free = nullptr;
  std::string error;  // why the plugin could not be loaded
};

const Codec& codec() {
  static const Codec loaded = [] {
    Codec c;
    SharedLibrary plugin = SharedLibrary::plugin("SHADERGRADE_OIIO_PLUGIN", kPluginName,
                                                 SHADERGRADE_OIIO_PLUGIN, "the image plugin");
    c.read = plugin.function<Codec::Read>("sg_oiio_read_rgb");
    c.write = plugin.function<Codec::Write>("sg_oiio_write_rgb");
    c.free = plugin.function<Codec::Free>("sg_oiio_free");
    if (!c.read || !c.write || !c.free) {
      c.error = plugin.error();
      c.read = nullptr;
    }
    return c;
  }();
  return loaded;
}

std::string take_message(const Codec& c, char* message) {
  std::string text = message ? message : "unknown error";
  if (message) c.free(message);
  return text;
}

}  // namespace

Result<Image> read_image(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return single_error(name, 0, "image file not found");
  if (fs::is_directory(path, ec)) return single_error(name, 0, "is a directory, not an image");
  if (png::is_png_file(path)) return png::read(path);
  const Codec& c = codec();
  if (!c.read) return single_error(name, 0, c.error);
  int w = 0, h = 0;
  float* rgb = nullptr;
  char* message = nullptr;
  if (!c.read(name.c_str(), &w, &h, &rgb, &message)) {
    return single_error(name, 0, take_message(c, message));
  }
  try {
    Image image(w, h);
    std::copy(rgb, rgb + image.pixels.size(), image.pixels.begin());
    c.free(rgb);
    return image;
  } catch (const std::bad_alloc&) {
    c.free(rgb);
    return single_error(name, 0, "image too large to load");
  }
}

Diagnostics write_image(const Image& image, const fs::path& path, int bits) {
  const std::string name = path.string();
  if (image.empty() ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    return single_error(name, 0, "cannot write an empty or malformed image");
  }
  const std::string ext = lower_extension(path);
  const std::string hint = ext.empty() ? std::string() : ext.substr(1);
  const fs::path temp = temporary_sibling(path);
  if (hint == "png") {
    if (const std::string why = png::write(image, temp, bits); !why.empty()) {
      std::error_code ec;
      fs::remove(temp, ec);
      return single_error(name, 0, why);
    }
  } else {
    const Codec& c = codec();
    if (!c.write) return single_error(name, 0, c.error);
    Image data = image;
    if (hint != "exr") clamp_to_unit(data);
    char* message = nullptr;
    if (!c.write(temp.string().c_str(), hint.c_str(), image.width, image.height, data.pixels.data(),
                 bits, &message)) {
      std::error_code ec;
      fs::remove(temp, ec);
      return single_error(name, 0, take_message(c, message));
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return single_error(name, 0, "cannot move the written image into place: " + ec.message());
  }
  return {};
}

void clamp_to_unit(Image& image) {
  for (float& v : image.pixels) v = display_value(v);
}

void quantize_to_8bit(Image& image) { quantize_to_8bit(image.pixels.data(), image.pixels.size()); }

void quantize_to_8bit(float* v, std::size_t n) {
  // Clamped first: an 8-bit target cannot hold values outside [0, 1] either.
  // Every render of a check passes through here. GCC keeps the clamp's
  // NaN-exact comparisons as branches, one pass per value; four at a time,
  // the same steps as nearest_8bit_level take a quarter of the time, and
  // give the same floats (tested against it bit for bit).
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128 scale = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f);
  for (; i + 4 <= n; i += 4) {
    // max(v, 0) gives its second operand, 0, where v is NaN: NaN to 0.
    const __m128 x = _mm_mul_ps(_mm_min_ps(_mm_max_ps(_mm_loadu_ps(v + i), zero), one), scale);
    __m128i r = _mm_cvttps_epi32(_mm_add_ps(x, half));
    // Where x + 0.5 rounded up past x's level (x just below a half), one less;
    // the mask is -1 in those lanes.
    r = _mm_add_epi32(r, _mm_castps_si128(_mm_cmplt_ps(x, _mm_sub_ps(_mm_cvtepi32_ps(r), half))));
    _mm_storeu_ps(v + i, _mm_div_ps(_mm_cvtepi32_ps(r), scale));
  }
#endif
  for (; i < n; ++i) v[i] = static_cast<float>(nearest_8bit_level(v[i])) / 255.0f;
}

Image side_by_side(const std::vector<const Image*>& images, int gap, float gap_value) {
  gap = std::max(gap, 0);
  int width = 0, height = 0, placed = 0;
  for (const Image* im : images) {
    if (im == nullptr || im->empty()) continue;
    width += im->width + (placed > 0 ? gap : 0);
    height = std::max(height, im->height);
    ++placed;
  }
  if (placed == 0) return Image();
  Image out(width, height, gap_value);
  int x0 = 0;
  for (const Image* im : images) {
    if (im == nullptr || im->empty()) continue;
    for (int y = 0; y < im->height; ++y) {
      std::copy_n(im->pixel(0, y), static_cast<std::size_t>(im->width) * 3, out.pixel(x0, y));
    }
    x0 += im->width + gap;
  }
  return out;
}

}  // namespace sg
