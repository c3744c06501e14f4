// PNG files through libpng, inside the process. PNG is what the harness
// reads and writes most (textures, baked references, diff images), and
// libpng is one small library where OpenImageIO's plugin maps hundreds:
// loading the plugin for one diff image cost a failing check 0.35 s.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "shadergrade/image.hpp"

namespace sg::png {

// Whether the file starts with the PNG signature (the extension can lie).
bool is_png_file(const std::filesystem::path& path);

// Reads 1 to 16 bits per channel, grey, palette or colour, with or without
// alpha; grey is expanded to RGB and alpha dropped. A stored value k comes
// back as exactly k / 255.0f (8-bit and less, after expansion) or
// k / 65535.0f (16-bit).
Result<Image> read(const std::filesystem::path& path);

// Writes 8- or 16-bit RGB, values clamped to [0, 1] (NaN to 0) and rounded
// to the nearest level. `path` is written as given (the caller renames it into place).
// Returns why it failed, or an empty string.
std::string write(const Image& image, const std::filesystem::path& path, int bits);

}  // namespace sg::png
