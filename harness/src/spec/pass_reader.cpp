// A sheet's render passes: the [pass.<name>] tables, and the checks of
// everything that names a pass (see spec.hpp, PassSpec).
#include <toml++/toml.h>

#include <algorithm>
#include <sstream>

#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"
#include "spec/spec_reader.hpp"

namespace sg {
namespace spec_detail {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTargets = {"colour", "depth", "cube"};
const std::vector<std::string> kFormats = {"rgba8", "rgba16f", "rgba32f"};

// One of `allowed`, or an error at the key's line naming them.
void one_of(TableReader& r, const char* key, const std::vector<std::string>& allowed,
            std::string& out, const std::string& file, Diagnostics& diagnostics) {
  const toml::node* n = r.node(key);
  if (!n) return;
  auto v = n->value<std::string>();
  if (v && *v == "color") v = "colour";  // either spelling is understood
  if (!v || std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
    diagnostics.error(file, line_of(*n),
                      "'" + std::string(key) + "' in " + r.context() + " must be " +
                          join_names(allowed, " or "));
    return;
  }
  out = *v;
}

// A point of the pass camera: three numbers, or the path of a scene value.
void read_point(TableReader& r, const char* key, glm::vec3& point, std::string& path,
                const std::string& file, Diagnostics& diagnostics) {
  const toml::node* n = r.node(key);
  if (!n) return;
  if (auto p = n->value<std::string>()) {
    path = *p;
    return;
  }
  auto numbers = numbers_of(*n);
  if (!numbers || numbers->size() != 3) {
    diagnostics.error(file, line_of(*n),
                      "'" + std::string(key) + "' in " + r.context() +
                          " must be 3 numbers or a scene value such as \"light.position\"");
    return;
  }
  point = glm::vec3(static_cast<float>((*numbers)[0]), static_cast<float>((*numbers)[1]),
                    static_cast<float>((*numbers)[2]));
}

PassCamera read_camera(const toml::table& t, const std::string& context, const std::string& file,
                       Diagnostics& diagnostics) {
  PassCamera camera;
  TableReader r(t, context, file, diagnostics);
  read_point(r, "eye", camera.eye, camera.eye_path, file, diagnostics);
  read_point(r, "target", camera.target, camera.target_path, file, diagnostics);
  r.vec3("up", camera.up);
  r.number("fov", camera.fov_degrees, 1.0, 179.0);
  r.number("ortho", camera.ortho_height, 1e-6, 1e6);
  r.number("near", camera.near_plane, 1e-6, 1e6);
  r.number("far", camera.far_plane, 1e-6, 1e7);
  if (!r.has("eye")) diagnostics.error(file, r.line(), context + " needs 'eye'");
  if (camera.far_plane <= camera.near_plane) {
    diagnostics.error(file, r.line(), context + ": 'far' must lie beyond 'near'");
  }
  return camera;
}

PassSpec read_pass(const std::string& name, const toml::table& t, const fs::path& dir,
                   const std::string& file, Diagnostics& diagnostics) {
  PassSpec pass;
  pass.name = name;
  pass.line = line_of(t);
  const std::string context = "[pass." + name + "]";
  TableReader r(t, context, file, diagnostics);
  std::string vertex, fragment;
  r.string("vertex", vertex, true);
  r.string("fragment", fragment, true);
  for (const auto& [relative, path] : {std::pair{vertex, &pass.vertex_file},
                                       std::pair{fragment, &pass.fragment_file}}) {
    if (relative.empty()) continue;
    *path = (dir / relative).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(*path, ec)) {
      diagnostics.error(file, pass.line,
                        context + ": no shader file " + path->generic_string());
    }
  }
  one_of(r, "target", kTargets, pass.target, file, diagnostics);
  one_of(r, "format", kFormats, pass.format, file, diagnostics);
  if (pass.target == "depth" && r.has("format")) {
    diagnostics.error(file, pass.line, context + ": a depth target has no colour format");
  }
  if (const toml::node* size = r.node("size")) {
    auto numbers = numbers_of(*size);
    const bool whole = numbers && std::all_of(numbers->begin(), numbers->end(), [](double v) {
      return v >= 1 && v <= 8192 && v == static_cast<double>(static_cast<int>(v));
    });
    if (!whole || numbers->size() > 2) {
      diagnostics.error(file, line_of(*size),
                        "'size' in " + context + " must be [width, height] or one number, "
                        "whole and 1 to 8192");
    } else {
      pass.width = static_cast<int>(numbers->front());
      pass.height = static_cast<int>(numbers->back());
    }
  }
  if (pass.target == "cube" && pass.width != pass.height) {
    diagnostics.error(file, pass.line, context + ": a cube's faces are square; give one size");
  }
  std::string draw = "mesh";
  one_of(r, "draw", {"mesh", "fullscreen"}, draw, file, diagnostics);
  pass.fullscreen = draw == "fullscreen";
  if (const toml::table* camera = r.table("camera")) {
    pass.own_camera = true;
    pass.camera = read_camera(*camera, "the camera of " + context, file, diagnostics);
  }
  if (pass.target == "cube" && !pass.own_camera) {
    diagnostics.error(file, pass.line,
                      context + ": a cube is drawn around a point; give camera = { eye = ... }");
  }
  r.vec3("clear", pass.clear_color);
  return pass;
}

std::string with_guess(std::string message, const std::string& name, const Contract& contract) {
  std::vector<std::string> names;
  for (const auto& p : contract.passes) names.push_back(p.name);
  if (std::string guess = closest_name(name, names); !guess.empty()) {
    message += "; did you mean '" + guess + "'?";
  } else if (!names.empty()) {
    message += " (the sheet's passes are " + join_names(names) + ")";
  } else {
    message += " (the sheet declares no [pass.<name>])";
  }
  return message;
}

// The sampler types that read each kind of target.
std::vector<std::string> readers_of(const std::string& target) {
  if (target == "cube") return {"samplerCube"};
  if (target == "depth") return {"sampler2D", "sampler2DShadow"};
  return {"sampler2D"};
}

}  // namespace

void read_passes(const toml::table& passes, Contract& contract, const fs::path& dir,
                 const std::string& file, Diagnostics& diagnostics) {
  for (const auto& [key, node] : passes) {
    const std::string name(key.str());
    const toml::table* t = node.as_table();
    if (!t) {
      diagnostics.error(file, line_of(node), "pass '" + name + "' must be a table");
      continue;
    }
    contract.passes.push_back(read_pass(name, *t, dir, file, diagnostics));
  }
}

void check_pass_references(const Contract& contract, const TextureSettings& textures,
                           const std::vector<TaskSpec>& tasks, const std::string& file,
                           Diagnostics& diagnostics) {
  for (const TextureRecipe& recipe : textures.recipes) {
    if (recipe.pass.empty()) continue;
    const ContractUniform* u = contract.find_uniform(recipe.sampler);
    const PassSpec* pass = contract.find_pass(recipe.pass);
    const std::string context = "the texture of '" + recipe.sampler + "'";
    if (!pass) {
      diagnostics.error(file, recipe.line,
                        with_guess(context + " reads pass '" + recipe.pass + "', which no [pass." +
                                       recipe.pass + "] declares",
                                   recipe.pass, contract));
      continue;
    }
    const std::vector<std::string> readers = readers_of(pass->target);
    if (u && std::find(readers.begin(), readers.end(), u->type) == readers.end()) {
      diagnostics.error(file, recipe.line,
                        "uniform '" + u->name + "' is a " + u->type + ", which cannot read the " +
                            pass->target + " target of pass '" + pass->name + "' (a " +
                            join_names(readers, " or ") + " does)");
    }
    if (pass->target == "depth" && recipe.mipmaps) {
      diagnostics.error(file, recipe.line,
                        context + ": a depth target has no mip chain; filter it \"nearest\" or "
                                  "\"bilinear\"");
    }
  }
  for (const ContractUniform& u : contract.uniforms) {
    if (u.source.kind == UniformSource::Kind::pass_value) {
      const PassSpec* pass = contract.find_pass(u.source.texture);
      if (!pass) {
        diagnostics.error(file, u.line,
                          with_guess("uniform '" + u.name + "' takes a value of pass '" +
                                         u.source.texture + "', which no [pass." +
                                         u.source.texture + "] declares",
                                     u.source.texture, contract));
      } else if (pass->target == "cube" && u.source.path != "eye") {
        diagnostics.error(file, u.line,
                          "uniform '" + u.name + "' takes the " + u.source.path + " of pass '" +
                              pass->name + "', a cube with six; a cube pass gives its eye only");
      }
    }
  }
  // A pass camera's scene values are those the uniforms take, so that every
  // scene is checked to give them (or their uniform's default serves).
  for (const PassSpec& pass : contract.passes) {
    for (const std::string* path : {&pass.camera.eye_path, &pass.camera.target_path}) {
      if (path->empty() || *path == "camera.position" || *path == "camera.target") continue;
      const ContractUniform* u = contract.uniform_from(*path);
      if (!u || u->source.kind != UniformSource::Kind::scene || u->type != "vec3") {
        diagnostics.error(file, pass.line,
                          "pass '" + pass.name + "' looks from or at '" + *path +
                              "', which no vec3 uniform takes from the scene; use a value a "
                              "uniform has as its source, camera.position or camera.target, "
                              "or 3 numbers");
      }
    }
  }
  for (const TaskSpec& task : tasks) {
    for (const std::string& name : task.passes) {
      if (contract.find_pass(name)) continue;
      diagnostics.error(file, task.line,
                        with_guess("task '" + task.id + "' draws pass '" + name +
                                       "', which no [pass." + name + "] declares",
                                   name, contract));
    }
  }
}

}  // namespace spec_detail

std::string PassSpec::canonical() const {
  std::ostringstream s;
  s.precision(9);
  auto point = [&](const glm::vec3& v) { s << '[' << v.x << ',' << v.y << ',' << v.z << ']'; };
  s << "pass " << name << " vs=" << vertex_file.filename().generic_string()
    << " fs=" << fragment_file.filename().generic_string() << " target=" << target
    << " format=" << format << " size=" << width << 'x' << height << " fullscreen=" << fullscreen
    << " clear=";
  point(clear_color);
  if (own_camera) {
    s << " eye=" << camera.eye_path;
    point(camera.eye);
    s << " at=" << camera.target_path;
    point(camera.target);
    s << " up=";
    point(camera.up);
    s << " fov=" << camera.fov_degrees << " ortho=" << camera.ortho_height
      << " near=" << camera.near_plane << " far=" << camera.far_plane;
  }
  return s.str();
}

}  // namespace sg
