// The render cache's files and keys, shared by the scene preparation (the
// derived textures) and the reference store (references.cpp).
#pragma once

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

}  // namespace sg::cache
