// Reading the inputs of the asset commands (normalmap, lean, bake with meshes):
// images and meshes, with a message naming the file for anything unusable.
#pragma once

#include <optional>
#include <string>

#include "shadergrade/image.hpp"
#include "shadergrade/mesh.hpp"

namespace sg::cli {

// Any image; prints why not and returns nullopt.
std::optional<Image> read_input_image(const std::string& path);

// An encoded normal map (n * 0.5 + 0.5). A file whose texels mostly do not
// decode to unit vectors (a height map, a photo) is refused with a message.
std::optional<Image> read_normal_map(const std::string& path);

// An OBJ mesh whose faces all have texture coordinates.
std::optional<Mesh> read_uv_mesh(const std::string& path);

// Writes an image, making its folder first; prints what went wrong and
// returns false then.
bool write_output_image(const Image& image, const std::string& path, int bits);

}  // namespace sg::cli
