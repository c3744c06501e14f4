// The render cache's file format (image_cache.hpp).
#include "image_cache.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "shadergrade/files.hpp"

namespace sg::cache {

namespace fs = std::filesystem;

namespace {

// The cache stores raw pixels: decoding a PNG costs milliseconds, reading
// the bytes from the page cache a fraction of that. Layout: an 8-byte magic,
// width and height as int32, then width * height * 3 samples: floats for
// textures, bytes for renders (which are quantised to 8 bits anyway, so the
// bytes hold them exactly at a quarter of the size).
constexpr char kFloatMagic[8] = {'S', 'G', 'I', 'M', 'G', '0', '1', '\n'};
constexpr char kByteMagic[8] = {'S', 'G', 'I', 'M', 'G', '0', '8', '\n'};

// A cache file's header: which samples follow and the image's size; nothing
// when the file is short, has no magic of ours or a size out of bounds.
struct Header {
  CacheFormat format;
  int width, height;
};
std::optional<Header> read_header(std::ifstream& in) {
  char magic[sizeof kFloatMagic];
  std::int32_t size[2];
  if (!in.read(magic, sizeof magic) || !in.read(reinterpret_cast<char*>(size), sizeof size) ||
      size[0] <= 0 || size[1] <= 0 || size[0] > 16384 || size[1] > 16384) {
    return std::nullopt;
  }
  if (std::memcmp(magic, kFloatMagic, sizeof magic) == 0)
    return Header{CacheFormat::floats, size[0], size[1]};
  if (std::memcmp(magic, kByteMagic, sizeof magic) == 0)
    return Header{CacheFormat::bytes, size[0], size[1]};
  return std::nullopt;
}

}  // namespace

std::string file_bytes(const fs::path& path) { return read_file(path).value_or(std::string()); }

bool write_cached_image(const Image& image, const fs::path& path, CacheFormat format) {
  const std::int32_t size[2] = {image.width, image.height};
  const std::string_view header(reinterpret_cast<const char*>(size), sizeof size);
  if (format == CacheFormat::floats) {
    return write_file_atomically(
               path, {std::string_view(kFloatMagic, sizeof kFloatMagic), header,
                      std::string_view(reinterpret_cast<const char*>(image.pixels.data()),
                                       image.pixels.size() * sizeof(float))})
        .empty();
  }
  std::string bytes(image.pixels.size(), '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<char>(nearest_8bit_level(image.pixels[i]));
  return write_file_atomically(path,
                               {std::string_view(kByteMagic, sizeof kByteMagic), header, bytes})
      .empty();
}

std::optional<Image> read_cached_image(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::optional<Header> header = read_header(in);
  if (!header) return std::nullopt;
  // Unfilled, as png::read's: both formats below write every value.
  Image image(header->width, header->height, Image::Unfilled{});
  if (header->format == CacheFormat::floats) {
    if (!in.read(reinterpret_cast<char*>(image.pixels.data()),
                 static_cast<std::streamsize>(image.pixels.size() * sizeof(float)))) {
      return std::nullopt;
    }
    return image;
  }
  // The bytes are read into the last quarter of the image's own buffer and
  // widened in place, front to back: float i is written over bytes that are
  // read already (byte j lies at 3n + j, float i ends at 4i + 4 <= 3n + i + 1
  // for every i < n). A check reads a cached image per scene; a buffer of
  // its own for the bytes cost as much again as reading them.
  const std::size_t n = image.pixels.size();
  auto* base = reinterpret_cast<unsigned char*>(image.pixels.data());
  const unsigned char* bytes = base + 3 * n;
  if (!in.read(reinterpret_cast<char*>(base + 3 * n), static_cast<std::streamsize>(n))) {
    return std::nullopt;
  }
  const std::array<float, 256>& levels = level_values();
  for (std::size_t i = 0; i < n; ++i) {
    const float value = levels[bytes[i]];
    std::memcpy(base + 4 * i, &value, sizeof value);
  }
  return image;
}

bool read_cached_levels(const fs::path& path, CachedLevels& into) {
  std::ifstream in(path, std::ios::binary);
  const std::optional<Header> header = read_header(in);
  if (!header || header->format != CacheFormat::bytes) return false;
  into.width = header->width;
  into.height = header->height;
  into.bytes.resize(static_cast<std::size_t>(into.width) * into.height * 3);
  return static_cast<bool>(
      in.read(into.bytes.data(), static_cast<std::streamsize>(into.bytes.size())));
}

const std::array<float, 256>& level_values() {
  static const auto levels = [] {
    std::array<float, 256> out{};
    for (int v = 0; v < 256; ++v) out[v] = static_cast<float>(v) / 255.0f;
    return out;
  }();
  return levels;
}

}  // namespace sg::cache
