#include "tools/normal_map_input.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_common.hpp"

namespace sg::cli {

std::optional<Image> read_input_image(const std::string& path) {
  auto image = read_image(path);
  print_diagnostics(image.diagnostics());
  if (!image) return std::nullopt;
  if (image->empty()) {
    std::cerr << path << ": error: the image is empty\n";
    return std::nullopt;
  }
  return std::move(*image);
}

std::optional<Image> read_normal_map(const std::string& path) {
  auto image = read_input_image(path);
  if (!image) return std::nullopt;
  // An 8-bit encoding keeps |2 rgb - 1| within a few percent of 1; a grey
  // height map decodes to vectors of length 0 to 1.7.
  std::size_t off = 0;
  const std::size_t count = static_cast<std::size_t>(image->width) * image->height;
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = &image->pixels[i * 3];
    float len2 = 0.0f;
    for (int c = 0; c < 3; ++c) len2 += (2.0f * p[c] - 1.0f) * (2.0f * p[c] - 1.0f);
    if (std::fabs(std::sqrt(len2) - 1.0f) > 0.1f) ++off;
  }
  if (off * 4 > count) {
    std::cerr << path << ": error: does not look like a normal map: " << (off * 100 / count)
              << "% of its texels do not decode to unit vectors (2 rgb - 1); a height map "
                 "becomes a normal map with `shadergrade normalmap HEIGHT -o OUT.png`\n";
    return std::nullopt;
  }
  return image;
}

std::optional<Mesh> read_uv_mesh(const std::string& path) {
  auto mesh = load_obj(path);
  print_diagnostics(mesh.diagnostics());
  if (!mesh) return std::nullopt;
  // load_obj gives (0, 0) to corners without a `vt`; a mesh where every
  // corner is (0, 0) had none.
  bool any_uv = false;
  for (const Vertex& v : mesh->vertices) any_uv = any_uv || v.uv != glm::vec2(0.0f);
  if (!any_uv) {
    std::cerr << path
              << ": error: the mesh has no texture coordinates (`vt` lines and `f v/vt` or "
                 "`f v/vt/vn` faces); unwrap it first\n";
    return std::nullopt;
  }
  return std::move(*mesh);
}

bool write_output_image(const Image& image, const std::string& path, int bits) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const Diagnostics d = write_image(image, path, bits);
  print_diagnostics(d);
  return !d.has_errors();
}

}  // namespace sg::cli
