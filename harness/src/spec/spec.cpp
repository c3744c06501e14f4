#include "shadergrade/spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <set>
#include <sstream>

#include "shadergrade/files.hpp"
#include "shadergrade/text.hpp"
#include "spec/spec_reader.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace spec_detail {
namespace {

void read_tolerance(const toml::table& t, const std::string& context, const std::string& file,
                    Diagnostics& diagnostics, Tolerance& tol) {
  TableReader r(t, context, file, diagnostics);
  r.number("error_threshold", tol.error_threshold, 0.0, 1.0);
  r.number("max_error_share", tol.max_error_share, 0.0, 1.0);
  r.number("max_mean_error", tol.max_mean_error, 0.0, 1.0);
  r.number("mask_color_threshold", tol.mask_color_threshold, 0.0, 1.0);
  r.number("mask_radius", tol.mask_radius, 0, 4);
}

void check_file_exists(const fs::path& path, const std::string& what, const std::string& file,
                       int line, Diagnostics& diagnostics) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    diagnostics.error(file, line, what + " '" + path.string() + "' does not exist");
  }
}

MeshSpec read_mesh(const toml::table& t, const std::string& context, const fs::path& dir,
                   const std::string& file, Diagnostics& diagnostics) {
  MeshSpec m;
  TableReader r(t, context, file, diagnostics);
  std::string kind;
  r.string("kind", kind, true);
  if (kind == "sphere") {
    m.kind = MeshSpec::Kind::sphere;
    r.number("segments", m.segments, 3, 4096);
    r.number("rings", m.rings, 2, 4096);
    r.boolean("mirror_u", m.mirror_u);
  } else if (kind == "torus") {
    m.kind = MeshSpec::Kind::torus;
    r.number("segments", m.segments, 3, 4096);
    r.number("sides", m.sides, 3, 4096);
    r.number("major_radius", m.major_radius, 0.0, 1e6);
    r.number("minor_radius", m.minor_radius, 0.0, 1e6);
  } else if (kind == "plane") {
    m.kind = MeshSpec::Kind::plane;
    r.number("size", m.size, 1e-6, 1e6);
    r.number("subdivisions", m.subdivisions, 1, 4096);
    r.number("uv_scale", m.uv_scale, -1e6, 1e6);
  } else if (kind == "cube") {
    m.kind = MeshSpec::Kind::cube;
    r.number("size", m.size, 1e-6, 1e6);
  } else if (kind == "obj") {
    m.kind = MeshSpec::Kind::obj;
    std::string path;
    r.string("file", path, true);
    if (!path.empty()) {
      m.obj = dir / path;
      check_file_exists(m.obj, "mesh file", file, r.line(), diagnostics);
    }
  } else if (!kind.empty()) {
    diagnostics.error(file, r.line(),
                      "mesh kind '" + kind + "' is unknown; use sphere, torus, plane, cube or obj");
  }
  return m;
}

TextureSpec read_texture(const toml::table& t, const std::string& context, bool allow_height,
                         const fs::path& dir, const std::string& file, Diagnostics& diagnostics) {
  TextureSpec tex;
  TableReader r(t, context, file, diagnostics);
  std::string image, height;
  r.string("file", image);
  if (allow_height) {
    r.string("height", height);
    r.number("strength", tex.strength, 0.0, 1000.0);
  }
  if (image.empty() == height.empty()) {
    diagnostics.error(file, r.line(),
                      context + (allow_height ? " needs exactly one of 'file' (a normal map) or "
                                                "'height' (a height map)"
                                              : " needs 'file'"));
    return tex;
  }
  tex.from_height = !height.empty();
  tex.file = dir / (tex.from_height ? height : image);
  check_file_exists(tex.file, tex.from_height ? "height map" : "texture", file, r.line(),
                    diagnostics);
  return tex;
}

}  // namespace

namespace {

// The structural keys of a scene; every other key is an image of the sheet
// or a value (a table of values) that the sheet's uniforms take.
const std::vector<std::string> kSceneKeys = {"description", "hidden", "mesh", "model",
                                             "camera", "resolution", "background"};

void read_values(const toml::table& t, const std::string& prefix,
                 const std::vector<std::string>& skip, SceneSpec& scene,
                 const std::string& context, const std::string& file, Diagnostics& diagnostics) {
  for (const auto& [key, node] : t) {
    if (std::find(skip.begin(), skip.end(), std::string(key.str())) != skip.end()) continue;
    const std::string path = prefix + std::string(key.str());
    // A near miss of a structural key is a typo, not a value.
    if (std::string guess = closest_name(path, skip); !guess.empty()) {
      diagnostics.error(file, line_of(node),
                        "unknown key '" + path + "' in " + context + "; did you mean '" + guess +
                            "'?");
      continue;
    }
    if (const toml::table* inner = node.as_table()) {
      read_values(*inner, path + ".", {}, scene, context, file, diagnostics);
    } else if (auto numbers = numbers_of(node); numbers && numbers->size() <= 4) {
      scene.values[path] = {*numbers, line_of(node)};
    } else if (node.is_string() && !prefix.empty() &&
               (key.str() == "file" || key.str() == "height")) {
      diagnostics.error(file, line_of(node),
                        "'" + path + "' in " + context +
                            " is text, but scene values are numbers; an image a scene gives "
                            "must be declared by the sheet as [image." +
                            path.substr(0, path.find('.')) + "]");
    } else {
      diagnostics.error(file, line_of(node),
                        "'" + path + "' in " + context +
                            " must be a number (finite), true or false, or 2 to 4 numbers such "
                            "as [1, 0, 0]");
    }
  }
}

}  // namespace

void check_scene_values(const SceneSpec& scene, const Contract& contract, const std::string& file,
                        Diagnostics& diagnostics) {
  const std::string context = "scene '" + scene.id + "'";
  std::vector<std::string> taken;
  for (const auto& u : contract.uniforms)
    if (u.source.kind == UniformSource::Kind::scene) taken.push_back(u.source.path);
  for (const auto& [path, value] : scene.values) {
    const ContractUniform* u = contract.uniform_from(path);
    if (!u) {
      std::string message =
          "unknown key '" + path + "' in " + context + ": no uniform of the sheet takes it";
      if (std::string guess = closest_name(path, taken); !guess.empty()) {
        message += "; did you mean '" + guess + "'?";
      } else if (!taken.empty()) {
        message += " (the scene values it takes are " + join_names(taken) + ")";
      }
      diagnostics.error(file, value.line, message);
      continue;
    }
    if (value.numbers.size() != components_of(u->type)) {
      diagnostics.error(file, value.line,
                        "'" + path + "' in " + context + " has " +
                            std::to_string(value.numbers.size()) + " number(s), but uniform '" +
                            u->name + "' is a " + u->type);
    }
  }
  for (const auto& u : contract.uniforms) {
    if (u.source.kind != UniformSource::Kind::scene || u.source.has_default) continue;
    if (!scene.values.count(u.source.path)) {
      diagnostics.error(file, scene.line,
                        context + " gives no '" + u.source.path + "', which uniform '" + u.name +
                            "' takes and which has no default");
    }
  }
}

SceneSpec read_scene(const std::string& id, const toml::table& t, const Contract& contract,
                     const fs::path& dir, const std::string& file, Diagnostics& diagnostics) {
  SceneSpec s;
  s.id = id;
  s.line = line_of(t);
  const std::string context = "scene '" + id + "'";
  // Structural keys and images by the reader, the rest as values, checked
  // against what the contract's uniforms take.
  std::vector<std::string> known = kSceneKeys;
  for (const auto& image : contract.images) known.push_back(image.id);
  TableReader r(t, context, file, diagnostics);
  for (const auto& [key, node] : t) (void)r.node(std::string(key.str()));
  r.string("description", s.description);
  r.boolean("hidden", s.hidden);
  if (const toml::table* mesh = r.table("mesh", true)) {
    s.mesh = read_mesh(*mesh, context + " mesh", dir, file, diagnostics);
  }
  if (const toml::table* model = r.table("model")) {
    TableReader m(*model, context + " model", file, diagnostics);
    m.vec3("translate", s.model.translate);
    m.vec3("rotate", s.model.rotate_degrees);
    m.vec3("scale", s.model.scale);
  }
  if (const toml::table* camera = r.table("camera")) {
    TableReader c(*camera, context + " camera", file, diagnostics);
    c.vec3("eye", s.camera.eye);
    c.vec3("target", s.camera.target);
    c.vec3("up", s.camera.up);
    c.number("fov", s.camera.fov_degrees, 1.0, 179.0);
    c.number("near", s.camera.near_plane, 1e-6, 1e6);
    c.number("far", s.camera.far_plane, 1e-6, 1e9);
  }
  for (const auto& image : contract.images) {
    if (const toml::table* it = r.table(image.id)) {
      s.images[image.id] =
          read_texture(*it, context + " " + image.id, image.height_maps, dir, file, diagnostics);
    }
  }
  read_values(t, "", known, s, context, file, diagnostics);
  if (const toml::node* res = r.node("resolution")) {
    const toml::array* a = res->as_array();
    // Read as doubles and checked here: toml++'s value<int64_t>() converts a
    // float such as 1e300 to an integer unchecked, which is undefined.
    auto side = [&](std::size_t i) -> std::optional<int> {
      auto v = a && a->size() == 2 ? (*a)[i].value<double>() : std::nullopt;
      if (!v || !(*v >= 8 && *v <= 8192) || *v != std::floor(*v)) return std::nullopt;
      return static_cast<int>(*v);
    };
    const std::optional<int> w = side(0), h = side(1);
    if (!w || !h) {
      diagnostics.error(file, line_of(*res),
                        "'resolution' in " + context +
                            " must be [width, height] in pixels, each between 8 and 8192");
    } else {
      s.width = *w;
      s.height = *h;
    }
  }
  r.vec3("background", s.background);
  if (glm::length(s.camera.eye - s.camera.target) < 1e-6f) {
    diagnostics.error(file, s.line, context + ": the camera's eye and target coincide");
  }
  return s;
}

namespace {

TaskSpec read_task(const toml::table& t, const Tolerance& defaults, const std::string& file,
                   Diagnostics& diagnostics) {
  TaskSpec task;
  task.line = line_of(t);
  task.tolerance = defaults;
  TableReader r(t, "a [[task]]", file, diagnostics);
  r.string("id", task.id, true);
  r.string("title", task.title);
  // The older form of a German title, kept for the sheets written with it;
  // sheet.de.toml's [task.<id>] title is the one to use.
  std::string title_de;
  r.string("title_de", title_de);
  if (!title_de.empty()) task.title_translations["de"] = title_de;
  r.number("points", task.points, 0.0, 1e6);
  r.string("vertex", task.vertex_file, true);
  r.string("fragment", task.fragment_file, true);
  r.strings("scenes", task.scenes, true);
  r.strings("passes", task.passes);
  std::string draw = "mesh";
  r.string("draw", draw);
  if (draw != "mesh" && draw != "fullscreen") {
    diagnostics.error(file, task.line,
                      "'draw' of task '" + task.id + "' must be \"mesh\" or \"fullscreen\"");
  }
  task.fullscreen = draw == "fullscreen";
  if (const toml::table* tol = r.table("tolerance")) {
    read_tolerance(*tol, "task '" + task.id + "' tolerance", file, diagnostics, task.tolerance);
  }
  if (task.title.empty()) task.title = task.id;
  return task;
}

// One habit of [submission]: `<key> = "accept" | "warn" | "deduct" |
// "refuse"`, and `<key>_deduction`, the points a deduct costs, which only a
// deduct may (and must) give, so that a slip in either is not a silent 0.
void read_habit(TableReader& r, const std::string& key, HabitRule& rule, const std::string& file,
                Diagnostics& diagnostics) {
  const std::string points_key = key + "_deduction";
  std::string policy;
  const toml::node* node = r.node(key);
  r.string(key, policy);
  const toml::node* points = r.node(points_key);
  if (!policy.empty()) {
    bool known = false;
    for (HabitPolicy p :
         {HabitPolicy::accept, HabitPolicy::warn, HabitPolicy::deduct, HabitPolicy::refuse}) {
      if (policy == habit_policy_name(p)) rule.policy = p, known = true;
    }
    if (!known) {
      diagnostics.error(file, node ? line_of(*node) : r.line(),
                        "'" + key + "' in [submission] is \"" + policy +
                            "\"; it must be \"accept\", \"warn\", \"deduct\" or \"refuse\"");
      return;
    }
  }
  if (rule.policy == HabitPolicy::deduct) {
    r.number(points_key, rule.deduction, 0.0, 1e6, true);
  } else if (points != nullptr) {
    diagnostics.error(file, line_of(*points),
                      "'" + points_key + "' in [submission] counts only with " + key +
                          " = \"deduct\", but '" + key + "' is \"" +
                          habit_policy_name(rule.policy) + "\"");
  }
}

SubmissionRules read_submission(const toml::table& t, const std::string& file,
                                Diagnostics& diagnostics) {
  SubmissionRules rules;
  TableReader r(t, "[submission]", file, diagnostics);
  read_habit(r, "bom", rules.bom, file, diagnostics);
  read_habit(r, "line_endings", rules.line_endings, file, diagnostics);
  read_habit(r, "file_names", rules.file_name, file, diagnostics);
  read_habit(r, "folders", rules.folder, file, diagnostics);
  return rules;
}

}  // namespace
}  // namespace spec_detail

const char* habit_policy_name(HabitPolicy policy) {
  switch (policy) {
    case HabitPolicy::accept:
      return "accept";
    case HabitPolicy::warn:
      return "warn";
    case HabitPolicy::deduct:
      return "deduct";
    case HabitPolicy::refuse:
      return "refuse";
  }
  return "warn";
}

std::string SubmissionRules::canonical() const {
  std::ostringstream s;
  for (const auto& [name, rule] : {std::pair{"bom", &bom}, std::pair{"line_endings", &line_endings},
                                   std::pair{"file_names", &file_name},
                                   std::pair{"folders", &folder}}) {
    s << name << '=' << habit_policy_name(rule->policy) << ':' << rule->deduction << ' ';
  }
  return s.str();
}

std::string MeshSpec::canonical() const {
  std::ostringstream s;
  s << "mesh kind=" << static_cast<int>(kind) << " seg=" << segments << " rings=" << rings
    << " mirror=" << mirror_u << " sides=" << sides << " R=" << major_radius
    << " r=" << minor_radius << " size=" << size << " sub=" << subdivisions << " uv=" << uv_scale
    << " obj=" << obj.filename().generic_string();
  return s.str();
}

std::string TextureSpec::canonical() const {
  std::ostringstream s;
  s << "texture file=" << file.filename().generic_string() << " height=" << from_height
    << " strength=" << strength;
  return s.str();
}

namespace {
std::ostream& operator<<(std::ostream& s, const glm::vec3& v) {
  return s << '[' << v.x << ',' << v.y << ',' << v.z << ']';
}
}  // namespace

glm::vec3 SceneSpec::vec3_value(const std::string& path, glm::vec3 fallback) const {
  auto it = values.find(path);
  if (it == values.end() || it->second.numbers.empty()) return fallback;
  const auto& n = it->second.numbers;
  if (n.size() == 1) return glm::vec3(static_cast<float>(n[0]));
  glm::vec3 v = fallback;
  for (std::size_t i = 0; i < 3 && i < n.size(); ++i) v[static_cast<int>(i)] = static_cast<float>(n[i]);
  return v;
}

void SceneSpec::set_value(const std::string& path, const glm::vec3& value) {
  SceneValue& slot = values[path];
  const std::size_t size = slot.numbers.empty() ? 3 : slot.numbers.size();
  slot.numbers.assign(size, 0.0);
  for (std::size_t i = 0; i < size && i < 3; ++i) slot.numbers[i] = value[static_cast<int>(i)];
}

std::string SceneSpec::canonical() const {
  std::ostringstream s;
  s.precision(9);
  s << "scene " << id << '\n'
    << mesh.canonical() << '\n'
    << "model " << model.translate << model.rotate_degrees << model.scale << '\n'
    << "camera " << camera.eye << camera.target << camera.up << camera.fov_degrees << ','
    << camera.near_plane << ',' << camera.far_plane << '\n';
  for (const auto& [path, value] : values) {
    s << "value " << path << '=';
    spec_detail::write_numbers(s, value.numbers) << '\n';
  }
  for (const auto& [slot, image] : images) s << "image " << slot << '=' << image.canonical() << '\n';
  s << "size " << width << 'x' << height << " background " << background << '\n';
  return s.str();
}

glm::mat4 TransformSpec::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotate_degrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotate_degrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotate_degrees.x), glm::vec3(1, 0, 0));
  return glm::scale(m, scale);
}

const TaskSpec* SheetSpec::find_task(const std::string& task_id) const {
  for (const auto& t : tasks)
    if (t.id == task_id) return &t;
  return nullptr;
}

const SceneSpec* SheetSpec::find_scene(const std::string& scene_id) const {
  for (const auto& s : scenes)
    if (s.id == scene_id) return &s;
  return nullptr;
}

namespace spec_detail {
namespace {

Result<SheetSpec> parse_public(const toml::table& root, const std::string& display_path,
                               const fs::path& dir) {
  Diagnostics diagnostics;
  SheetSpec sheet;
  sheet.file = display_path;
  sheet.dir = dir;
  TableReader top(root, "the sheet spec", display_path, diagnostics);

  if (const toml::table* meta = top.table("sheet", true)) {
    TableReader r(*meta, "[sheet]", display_path, diagnostics);
    r.string("id", sheet.id, true);
    r.string("title", sheet.title);
    r.string("version", sheet.version, true);
    r.number("pixels_per_degree", sheet.pixels_per_degree, 1.0, 1000.0);
    std::string reference, baked, student, mistakes;
    r.string("reference", reference);
    r.string("baked_images", baked);
    r.string("student", student);
    r.string("mistakes", mistakes);
    if (!reference.empty()) sheet.reference_dir = (dir / reference).lexically_normal();
    if (!mistakes.empty()) sheet.mistakes_file = (dir / mistakes).lexically_normal();
    if (!baked.empty()) sheet.baked_images_dir = (dir / baked).lexically_normal();
    if (!student.empty()) sheet.default_student_dir = (dir / student).lexically_normal();
  }

  if (const toml::table* submission = top.table("submission")) {
    sheet.submission = read_submission(*submission, display_path, diagnostics);
  }

  const std::size_t errors_before_contract = diagnostics.size();
  if (const toml::table* images = top.table("image")) {
    read_image_slots(*images, sheet.contract, display_path, diagnostics);
  }
  if (const toml::table* iface = top.table("interface", true)) {
    TableReader r(*iface, "[interface]", display_path, diagnostics);
    if (const toml::array* a = r.array("attributes", true)) {
      read_attributes(*a, sheet.contract, display_path, diagnostics);
    }
    if (const toml::array* u = r.array("uniforms")) {
      read_uniforms(*u, sheet.contract, sheet.textures, display_path, diagnostics);
    }
    if (const toml::array* o = r.array("outputs", true)) {
      read_outputs(*o, sheet.interface.outputs, display_path, diagnostics);
    }
  }
  if (const toml::table* passes = top.table("pass")) {
    read_passes(*passes, sheet.contract, dir, display_path, diagnostics);
  }
  for (const auto& recipe : sheet.textures.recipes) {
    if (!recipe.image.empty() && !sheet.contract.find_image(recipe.image)) {
      std::vector<std::string> ids;
      for (const auto& i : sheet.contract.images) ids.push_back(i.id);
      std::string message = "the texture of '" + recipe.sampler + "' is made from image '" +
                            recipe.image + "', which no [image." + recipe.image + "] declares";
      if (std::string guess = closest_name(recipe.image, ids); !guess.empty()) {
        message += "; did you mean '" + guess + "'?";
      }
      diagnostics.error(display_path, recipe.line, message);
    }
  }
  // Validation sees the contract as the shader interface it checks.
  for (const auto& a : sheet.contract.attributes)
    sheet.interface.attributes.push_back({a.name, a.type, a.location});
  for (const auto& u : sheet.contract.uniforms)
    sheet.interface.uniforms.push_back({u.name, u.type, -1});

  const bool contract_whole = diagnostics.size() == errors_before_contract;

  Tolerance defaults;
  if (const toml::table* tol = top.table("tolerance")) {
    read_tolerance(*tol, "[tolerance]", display_path, diagnostics, defaults);
  }

  if (const toml::table* scenes = top.table("scene", true)) {
    for (const auto& [key, node] : *scenes) {
      const std::string id(key.str());
      if (const toml::table* t = node.as_table()) {
        sheet.scenes.push_back(
            read_scene(id, *t, sheet.contract, dir, display_path, diagnostics));
        // Against a contract that did not read whole, every scene would
        // repeat its errors.
        if (contract_whole) {
          check_scene_values(sheet.scenes.back(), sheet.contract, display_path, diagnostics);
        }
      } else {
        diagnostics.error(display_path, line_of(node), "scene '" + id + "' must be a table");
      }
    }
  }

  if (const toml::array* tasks = top.array("task", true)) {
    std::set<std::string> seen;
    for (const auto& node : *tasks) {
      const toml::table* t = node.as_table();
      if (!t) {
        diagnostics.error(display_path, line_of(node), "each [[task]] must be a table");
        continue;
      }
      TaskSpec task = read_task(*t, defaults, display_path, diagnostics);
      if (!task.id.empty() && !seen.insert(task.id).second) {
        diagnostics.error(display_path, task.line, "task id '" + task.id + "' is used twice");
      }
      std::vector<std::string> scene_ids;
      for (const auto& s : sheet.scenes) scene_ids.push_back(s.id);
      for (const auto& scene : task.scenes) {
        if (sheet.find_scene(scene)) continue;
        std::string message =
            "task '" + task.id + "' names scene '" + scene + "', which is not defined";
        if (std::string guess = closest_name(scene, scene_ids); !guess.empty()) {
          message += "; did you mean '" + guess + "'?";
        }
        diagnostics.error(display_path, task.line, message);
      }
      if (task.scenes.empty() && !task.id.empty()) {
        diagnostics.error(display_path, task.line, "task '" + task.id + "' has no scenes");
      }
      sheet.tasks.push_back(std::move(task));
    }
  }

  check_pass_references(sheet.contract, sheet.textures, sheet.tasks, display_path, diagnostics);

  top.finish();
  if (diagnostics.has_errors()) return diagnostics;
  return Result<SheetSpec>(std::move(sheet), std::move(diagnostics));
}

// A grading file is accepted only where `allow_grading` says so: at the top,
// never as the public sheet under another grading file.
Result<SheetSpec> parse_text(const std::string& text, const std::string& display_path,
                             const fs::path& dir, bool allow_grading) {
  toml::table root;
  try {
    root = toml::parse(text, display_path);
  } catch (const toml::parse_error& e) {
    Diagnostics diagnostics;
    diagnostics.error(display_path, static_cast<int>(e.source().begin.line),
                      std::string(e.description()), static_cast<int>(e.source().begin.column));
    return diagnostics;
  }
  if (const toml::node* grading = root.get("grading")) {
    if (allow_grading) return parse_grading(root, display_path, dir);
    return single_error(display_path, line_of(*grading),
                        "this is a grading file, not a public sheet; grading files do not stack, "
                        "so the 'sheet' of a grading file must name a public sheet");
  }
  return parse_public(root, display_path, dir);
}

Result<SheetSpec> load(const fs::path& path, bool allow_grading) {
  const fs::path file = sheet_file_of(path);
  auto text = read_file(file);
  if (!text) {
    std::error_code ec;
    return single_error(file.string(), 0,
                        fs::exists(file, ec) ? "cannot read the sheet spec"
                                             : "no sheet spec here (expected a sheet.toml)");
  }
  auto sheet = parse_text(*text, file.string(), file.parent_path(), allow_grading);
  if (!sheet) return sheet;
  // The texts this file defines: a grading file's hidden scenes, or a public
  // sheet's tasks and scenes (its own translations were read as it loaded).
  SheetSpec& spec = sheet.value();
  const bool grading = !spec.grading_file.empty();
  TranslatableTexts texts(file.generic_string());
  if (!grading) {
    texts.add("sheet", "title", spec.title_translations);
    for (TaskSpec& task : spec.tasks) texts.add("task." + task.id, "title", task.title_translations);
  }
  for (SceneSpec& scene : spec.scenes) {
    if (scene.hidden == grading) {
      texts.add("scene." + scene.id, "description", scene.description_translations);
    }
  }
  Diagnostics warnings = sheet.diagnostics();
  read_translations(file, texts, warnings);
  return Result<SheetSpec>(std::move(spec), std::move(warnings));
}

}  // namespace

fs::path sheet_file_of(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) || path.extension() != ".toml" ? path / "sheet.toml" : path;
}

Result<SheetSpec> load_public_sheet(const fs::path& path) { return load(path, false); }

}  // namespace spec_detail

Result<SheetSpec> parse_sheet(const std::string& text, const std::string& display_path,
                              const fs::path& dir) {
  return spec_detail::parse_text(text, display_path, dir, true);
}

Result<SheetSpec> load_sheet(const fs::path& path) { return spec_detail::load(path, true); }

}  // namespace sg
