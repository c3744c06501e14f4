// The render cache's files and keys, shared by the scene preparation (the
// derived textures) and the reference store (references.cpp).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "shadergrade/image.hpp"

namespace sg::cache {

// Bumped whenever a change to the harness changes what a render looks like
// (meshes, texture generation, the backend),
// so cached reference images are not reused across such a change.
inline constexpr const char* kRenderRevision = "2";

// Bytes for a content hash; a file that cannot be read hashes as empty and
// its reader reports it.
std::string file_bytes(const std::filesystem::path& path);

// Raw pixels: floats for textures, bytes for renders (quantised to 8 bits
// already, so the bytes hold them exactly at a quarter of the size).
enum class CacheFormat { floats, bytes };

// Several processes may fill one cache; each writes its own temporary file.
bool write_cached_image(const Image& image, const std::filesystem::path& path, CacheFormat format);
// The image, or nothing when the file is absent, short or not a cache file.
std::optional<Image> read_cached_image(const std::filesystem::path& path);

// A cached render's 8-bit levels as stored, for a reader that only
// measures it against another image: width * height * 3 bytes, each the
// level whose value is level_values()[byte], as read_cached_image makes it.
struct CachedLevels {
  int width = 0;
  int height = 0;
  std::string bytes;
};

// False, leaving `into` unspecified, when the file is absent, short, holds
// floats or is not a cache file. `into`'s buffer is reused from one read to
// the next.
bool read_cached_levels(const std::filesystem::path& path, CachedLevels& into);

// The value of each 8-bit level: level / 255 as a float.
const std::array<float, 256>& level_values();

}  // namespace sg::cache
