// Wavefront OBJ loading through tinyobjloader.
//
// tinyobjloader parses, but it accepts some broken files silently (an index
// past the end is only a warning, with the line number of the file's last
// line), so every index is checked here and such faces are errors with the
// line of their `f` statement. Polygons are fanned here rather than by
// tinyobjloader, so that each face it returns is one `f` line of the file.

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "shadergrade/mesh.hpp"

namespace sg {

namespace {

// The first "line <n>" in one of tinyobjloader's messages, or 0. Its
// release candidate 10 writes "line 6", rc13 (Debian 13 on) "... `f' line
// (e.g. ...). Line 6)": the first "line" followed by digits, in either case.
int line_in_message(std::string_view message) {
  for (std::size_t at = 0; at + 5 < message.size(); ++at) {
    const std::string_view word = message.substr(at, 5);
    if (word != "line " && word != "Line ") continue;
    int line = 0;
    std::size_t i = at + 5;
    for (; i < message.size() && message[i] >= '0' && message[i] <= '9'; ++i) {
      line = line * 10 + (message[i] - '0');
      if (line > 100'000'000) return 0;
    }
    if (i > at + 5) return line;
  }
  return 0;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    // Trim, and drop the stray "." that tinyobjloader puts after a newline.
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '.'))
      line.pop_back();
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// The line numbers of the `f` statements that tinyobjloader keeps (three or
// more corners), in file order, recognised the way tinyobjloader does.
std::vector<int> face_lines(const std::filesystem::path& path) {
  std::vector<int> lines;
  std::ifstream in(path);
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    std::size_t i = text.find_first_not_of(" \t");
    if (i == std::string::npos || text[i] != 'f' || i + 1 >= text.size() ||
        (text[i + 1] != ' ' && text[i + 1] != '\t'))
      continue;
    int corners = 0;
    bool in_token = false;
    for (std::size_t k = i + 1; k < text.size(); ++k) {
      const bool space = text[k] == ' ' || text[k] == '\t' || text[k] == '\r';
      if (!space && !in_token) ++corners;
      in_token = !space;
    }
    if (corners >= 3) lines.push_back(number);
  }
  return lines;
}

struct CornerKey {
  int position;
  int normal;
  int uv;
  bool operator==(const CornerKey&) const = default;
};

struct CornerKeyHash {
  std::size_t operator()(const CornerKey& key) const {
    std::uint64_t h = static_cast<std::uint32_t>(key.position);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(key.normal);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(key.uv);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

glm::vec3 fetch3(const std::vector<tinyobj::real_t>& values, int index) {
  const auto i = static_cast<std::size_t>(index) * 3;
  return {static_cast<float>(values[i]), static_cast<float>(values[i + 1]),
          static_cast<float>(values[i + 2])};
}

}  // namespace

Result<Mesh> load_obj(const std::filesystem::path& path) {
  const std::string file = path.string();
  {
    // tinyobjloader's own message for this names the path but not the reason.
    std::ifstream probe(path);
    if (!probe) {
      return single_error(file, 0, std::string("cannot open OBJ file: ") + std::strerror(errno));
    }
  }

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  const bool parsed = reader.ParseFromFile(file, config);

  Diagnostics diagnostics;
  if (!parsed) {
    for (const std::string& line : split_lines(reader.Error()))
      diagnostics.error(file, line_in_message(line), line);
    if (!diagnostics.has_errors()) diagnostics.error(file, 0, "cannot parse OBJ file");
    return diagnostics;
  }
  // After a successful parse, messages are about materials, which meshes
  // do not use: warnings at most.
  for (const std::string& line : split_lines(reader.Error()))
    diagnostics.warning(file, line_in_message(line), line);
  for (const std::string& line : split_lines(reader.Warning())) {
    // Checked below, with the right line.
    if (line.find("out of bounds") != std::string::npos) continue;
    diagnostics.warning(file, line_in_message(line), line);
  }

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const int position_count = static_cast<int>(attrib.vertices.size() / 3);
  const int normal_count = static_cast<int>(attrib.normals.size() / 3);
  const int uv_count = static_cast<int>(attrib.texcoords.size() / 2);

  std::size_t face_total = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    face_total += shape.mesh.num_face_vertices.size();
  std::vector<int> lines = face_lines(path);
  // Without a one-to-one match (a construct read differently) no line is
  // better than a wrong one.
  if (lines.size() != face_total) lines.clear();

  Mesh mesh;
  std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> corner_vertex;
  std::vector<int> vertex_position;  // OBJ position index of each mesh vertex
  std::vector<bool> has_normal;
  std::size_t face_number = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const unsigned char corner_count : shape.mesh.num_face_vertices) {
      const int line = lines.empty() ? 0 : lines[face_number];
      ++face_number;
      std::vector<std::uint32_t> corners;
      for (std::size_t k = 0; k < corner_count; ++k) {
        const tinyobj::index_t& index = shape.mesh.indices[offset + k];
        CornerKey key{index.vertex_index, index.normal_index, index.texcoord_index};
        auto out_of_range = [&](const char* what, int value, int count) {
          diagnostics.error(file, line,
                            "face " + std::to_string(face_number) + " refers to " + what + " " +
                                std::to_string(value + 1) + " but the file defines " +
                                std::to_string(count));
        };
        if (key.position < 0 || key.position >= position_count) {
          out_of_range("vertex", key.position, position_count);
          return diagnostics;
        }
        if (key.normal >= normal_count || key.normal < -1) {
          out_of_range("normal", key.normal, normal_count);
          return diagnostics;
        }
        if (key.uv >= uv_count || key.uv < -1) {
          out_of_range("texture coordinate", key.uv, uv_count);
          return diagnostics;
        }
        auto [it, inserted] =
            corner_vertex.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
          Vertex vertex;
          vertex.position = fetch3(attrib.vertices, key.position);
          vertex.normal = glm::vec3(0.0f);
          bool usable_normal = false;
          if (key.normal >= 0) {
            const glm::vec3 n = fetch3(attrib.normals, key.normal);
            const float length = glm::length(n);
            // A zero normal in the file is as good as none.
            if (length > 0.0f && std::isfinite(length)) {
              vertex.normal = n / length;
              usable_normal = true;
            }
          }
          vertex.uv = glm::vec2(0.0f);
          if (key.uv >= 0) {
            const auto i = static_cast<std::size_t>(key.uv) * 2;
            vertex.uv = glm::vec2(static_cast<float>(attrib.texcoords[i]),
                                  static_cast<float>(attrib.texcoords[i + 1]));
          }
          mesh.vertices.push_back(vertex);
          vertex_position.push_back(key.position);
          has_normal.push_back(usable_normal);
        }
        corners.push_back(it->second);
      }
      offset += corner_count;
      // A fan: exact for the triangles and convex polygons that OBJ exporters write.
      for (std::size_t k = 1; k + 1 < corners.size(); ++k)
        mesh.indices.insert(mesh.indices.end(), {corners[0], corners[k], corners[k + 1]});
    }
  }

  if (mesh.indices.empty()) {
    diagnostics.error(file, 0, "the OBJ file has no faces");
    return diagnostics;
  }

  // Missing normals: area-weighted face normals (the unnormalised cross product
  // is twice the area), summed per OBJ position so that vertices split at a uv
  // seam still get the same, smooth normal.
  bool any_missing = false;
  for (bool has : has_normal) any_missing = any_missing || !has;
  if (any_missing) {
    std::vector<glm::dvec3> sum(static_cast<std::size_t>(position_count), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const glm::dvec3 p0 = mesh.vertices[mesh.indices[t]].position;
      const glm::dvec3 p1 = mesh.vertices[mesh.indices[t + 1]].position;
      const glm::dvec3 p2 = mesh.vertices[mesh.indices[t + 2]].position;
      const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
      for (int k = 0; k < 3; ++k)
        sum[static_cast<std::size_t>(vertex_position[mesh.indices[t + k]])] += face;
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      if (has_normal[v]) continue;
      const glm::dvec3 n = sum[static_cast<std::size_t>(vertex_position[v])];
      const double length = glm::length(n);
      // Only degenerate faces meet here; any unit vector keeps shaders finite.
      mesh.vertices[v].normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0, 1, 0);
    }
  }

  if (diagnostics.empty()) return mesh;
  return Result<Mesh>(std::move(mesh), std::move(diagnostics));
}

}  // namespace sg
