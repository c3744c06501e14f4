// The grading file: a tutor's overlay over a public sheet that adds hidden
// scenes to its tasks, written out or drawn from a seed (see load_sheet in
// spec.hpp; grading/sheet1.toml documents every key).
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"
#include "spec/spec_reader.hpp"

namespace sg::spec_detail {

namespace fs = std::filesystem;

namespace {

// What a [[generate]] entry may vary, in the order it is drawn. Every scene
// draws three numbers for every one of them, varied or not, so that adding
// or dropping one key leaves the values drawn for the others unchanged.
enum Varied { kLightPosition, kLightColor, kAmbient, kKd, kKs, kShininess, kRotate, kScale };
constexpr int kVariedCount = 8;
const std::array<const char*, kVariedCount> kVariedNames = {
    "light_position", "light_color", "ambient", "kd", "ks", "shininess", "rotate", "scale"};

struct Range {
  bool present = false;
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

int errors_in(const Diagnostics& diagnostics) {
  int n = 0;
  for (const auto& d : diagnostics) n += d.severity == Severity::error;
  return n;
}

// True when both paths name one file; a path that does not exist yet (a
// spec parsed from memory) is compared by its absolute, normalised spelling.
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

// The line of `key` in `table`, or of the table when the key is absent.
int line_of_key(const toml::table& table, const std::string& key) {
  const toml::node* n = table.get(key);
  return n ? line_of(*n) : line_of(table);
}

std::string not_defined(const std::string& what, const std::string& name,
                        const std::vector<std::string>& candidates) {
  std::string message = what + " '" + name + "' is not defined";
  if (std::string guess = closest_name(name, candidates); !guess.empty()) {
    message += "; did you mean '" + guess + "'?";
  }
  return message;
}

// Reads `key = { min = ..., max = ... }`; a scalar range (shininess) holds
// its bounds in every component.
void read_range(TableReader& parent, const std::string& key, bool scalar, Range& out,
                const std::string& file, Diagnostics& diagnostics) {
  const toml::table* t = parent.table(key);
  if (!t) return;
  const int errors_before = errors_in(diagnostics);
  TableReader r(*t, "'" + key + "' of " + parent.context(), file, diagnostics);
  if (scalar) {
    float lo = 0.0f, hi = 0.0f;
    r.number("min", lo, 0.0, 1e5, true);
    r.number("max", hi, 0.0, 1e5, true);
    out.min = glm::vec3(lo);
    out.max = glm::vec3(hi);
  } else {
    r.vec3("min", out.min, true);
    r.vec3("max", out.max, true);
  }
  r.finish();
  if (errors_in(diagnostics) > errors_before) return;
  for (int c = 0; c < (scalar ? 1 : 3); ++c) {
    if (out.min[c] <= out.max[c]) continue;
    std::ostringstream s;
    s << "'" << key << "' of " << parent.context() << ": min " << out.min[c] << " exceeds max "
      << out.max[c];
    if (!scalar)
      s << " (component "
        << "xyz"[c] << ")";
    diagnostics.error(file, line_of(*t), s.str());
    return;
  }
  out.present = true;
}

// A uniform float in [0, 1) from the top 24 bits of one draw. Both the
// engine's sequence (std::mt19937 is specified to the bit) and this mapping
// are the same on every platform and standard library, which the
// distributions of <random> are not.
float unit(std::mt19937& engine) {
  return static_cast<float>(static_cast<std::uint32_t>(engine()) >> 8) * 0x1p-24f;
}

// min + u * (max - min), with one rounding everywhere: a compiler may not
// contract an explicit fma differently on another machine.
float lerp_exact(float min, float max, float u) { return std::fma(u, max - min, min); }

void apply(int varied, const glm::vec3& v, SceneSpec& scene) {
  switch (varied) {
    case kLightPosition:
      scene.light_position = v;
      break;
    case kLightColor:
      scene.light_color = v;
      break;
    case kAmbient:
      scene.ambient = v;
      break;
    case kKd:
      scene.kd = v;
      break;
    case kKs:
      scene.ks = v;
      break;
    case kShininess:
      scene.shininess = v.x;
      break;
    case kRotate:
      scene.model.rotate_degrees = v;
      break;
    case kScale:
      scene.model.scale = v;
      break;
    default:
      break;
  }
}

// The `count` variations of `base` that `seed` draws.
std::vector<SceneSpec> draw_scenes(const SceneSpec& base, int count, std::uint32_t seed,
                                   const std::array<Range, kVariedCount>& ranges, int line) {
  std::vector<std::string> varied;
  for (int k = 0; k < kVariedCount; ++k)
    if (ranges[k].present) varied.push_back(kVariedNames[k]);
  std::mt19937 engine(seed);
  std::vector<SceneSpec> out;
  for (int i = 1; i <= count; ++i) {
    SceneSpec scene = base;
    scene.id = base.id + "-seed" + std::to_string(seed) + "-" + std::to_string(i);
    scene.description = "'" + base.id + "' with " + join_names(varied) + " drawn from seed " +
                        std::to_string(seed) + " (" + std::to_string(i) + " of " +
                        std::to_string(count) + ")";
    scene.line = line;
    scene.hidden = true;
    for (int k = 0; k < kVariedCount; ++k) {
      glm::vec3 u;
      for (int c = 0; c < 3; ++c) u[c] = unit(engine);
      if (!ranges[k].present) continue;
      glm::vec3 v;
      for (int c = 0; c < 3; ++c) v[c] = lerp_exact(ranges[k].min[c], ranges[k].max[c], u[c]);
      apply(k, v, scene);
    }
    out.push_back(std::move(scene));
  }
  return out;
}

TaskSpec* find_task(SheetSpec& sheet, const std::string& id) {
  for (auto& t : sheet.tasks)
    if (t.id == id) return &t;
  return nullptr;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

Result<SheetSpec> parse_grading(const toml::table& root, const std::string& file,
                                const fs::path& dir) {
  Diagnostics diagnostics;
  TableReader top(root, "the grading file", file, diagnostics);

  std::string sheet_name, baked;
  int sheet_line = 0;
  if (const toml::table* grading = top.table("grading", true)) {
    TableReader r(*grading, "[grading]", file, diagnostics);
    r.string("sheet", sheet_name, true);
    r.string("baked_images", baked);
    sheet_line = line_of_key(*grading, "sheet");
  }

  // The public sheet. When it does not load, the overlay is still read so
  // that its own mistakes are reported too; only the names that refer to the
  // public sheet go unchecked.
  SheetSpec sheet;
  bool have_public = false;
  if (!sheet_name.empty()) {
    const fs::path public_file = sheet_file_of((dir / sheet_name).lexically_normal());
    if (same_file(public_file, dir / fs::path(file).filename())) {
      diagnostics.error(file, sheet_line,
                        "'sheet' names this grading file itself; it must name the public sheet "
                        "that the hidden scenes are added to");
    } else {
      auto loaded = load_public_sheet(public_file);
      diagnostics.append(loaded.diagnostics());
      if (loaded) {
        sheet = std::move(loaded.value());
        have_public = true;
      } else {
        diagnostics.error(
            file, sheet_line,
            "the public sheet '" + public_file.generic_string() + "' does not load (see above)");
      }
    }
  }
  sheet.file = file;
  sheet.dir = dir;
  sheet.grading_file = file;
  sheet.baked_images_dir = baked.empty() ? fs::path() : (dir / baked).lexically_normal();

  std::vector<std::string> public_ids, task_ids;
  for (const auto& s : sheet.scenes) public_ids.push_back(s.id);
  for (const auto& t : sheet.tasks) task_ids.push_back(t.id);

  // Hand-written hidden scenes: the keys of a sheet's scenes, assets relative
  // to this file (hidden assets belong beside it, not in the students' kit).
  std::vector<std::string> hidden_ids;
  if (const toml::table* scenes = top.table("scene")) {
    for (const auto& [key, node] : *scenes) {
      const std::string id(key.str());
      const toml::table* t = node.as_table();
      if (!t) {
        diagnostics.error(file, line_of(node), "scene '" + id + "' must be a table");
        continue;
      }
      SceneSpec scene = read_scene(id, *t, dir, file, diagnostics);
      if (!scene.hidden && t->contains("hidden")) {
        diagnostics.error(file, line_of_key(*t, "hidden"),
                          "scene '" + id +
                              "' of a grading file is hidden; drop 'hidden = false' "
                              "(a public scene belongs in the public sheet)");
      }
      scene.hidden = true;
      if (contains(public_ids, id)) {
        diagnostics.error(file, scene.line,
                          "hidden scene '" + id + "' has the id of a public scene of '" +
                              sheet_name + "'; give it an id of its own");
        continue;
      }
      hidden_ids.push_back(id);
      sheet.scenes.push_back(std::move(scene));
    }
  }

  std::set<std::string> graded;  // hidden scenes some task grades with
  auto add_to_task = [&](TaskSpec& task, const std::string& scene_id, int line) {
    if (contains(task.scenes, scene_id)) {
      diagnostics.error(file, line,
                        "task '" + task.id + "' already grades with scene '" + scene_id + "'");
      return;
    }
    task.scenes.push_back(scene_id);
    graded.insert(scene_id);
  };
  // Null, with an error, for a task the public sheet does not define.
  auto task_named = [&](const std::string& id, int line) -> TaskSpec* {
    if (!have_public || id.empty()) return nullptr;
    TaskSpec* task = find_task(sheet, id);
    if (!task) diagnostics.error(file, line, not_defined("task", id, task_ids));
    return task;
  };

  if (const toml::array* list = top.array("hidden")) {
    for (const auto& node : *list) {
      const toml::table* t = node.as_table();
      if (!t) {
        diagnostics.error(file, line_of(node), "each [[hidden]] must be a table");
        continue;
      }
      TableReader r(*t, "a [[hidden]]", file, diagnostics);
      std::string task_id;
      std::vector<std::string> scene_ids;
      r.string("task", task_id, true);
      r.strings("scenes", scene_ids, true);
      TaskSpec* task = task_named(task_id, line_of_key(*t, "task"));
      const int scenes_line = line_of_key(*t, "scenes");
      for (const auto& id : scene_ids) {
        if (contains(public_ids, id)) {
          diagnostics.error(file, scenes_line,
                            "scene '" + id +
                                "' is a public scene; [[hidden]] lists the hidden "
                                "scenes of this file");
        } else if (!contains(hidden_ids, id)) {
          diagnostics.error(file, scenes_line, not_defined("hidden scene", id, hidden_ids));
        } else if (task) {
          add_to_task(*task, id, scenes_line);
        }
      }
    }
  }

  // Generated scenes vary a written one (public or hidden), never another
  // generated one, so that an entry means the same wherever it stands.
  std::vector<std::string> base_ids = public_ids;
  base_ids.insert(base_ids.end(), hidden_ids.begin(), hidden_ids.end());
  if (const toml::array* list = top.array("generate")) {
    int index = 0;
    for (const auto& node : *list) {
      ++index;
      const toml::table* t = node.as_table();
      if (!t) {
        diagnostics.error(file, line_of(node), "each [[generate]] must be a table");
        continue;
      }
      const int errors_before = errors_in(diagnostics);
      TableReader r(*t, "[[generate]] #" + std::to_string(index), file, diagnostics);
      std::vector<std::string> gen_tasks;
      std::string from;
      int count = 0;
      std::uint32_t seed = 0;
      std::array<Range, kVariedCount> ranges;
      r.strings("tasks", gen_tasks, true);
      r.string("from", from, true);
      r.number("count", count, 1, 64, true);
      r.number("seed", seed, 0, 4294967295.0, true);
      for (int k = 0; k < kVariedCount; ++k) {
        read_range(r, kVariedNames[k], k == kShininess, ranges[k], file, diagnostics);
      }
      r.finish();
      std::vector<TaskSpec*> targets;
      for (const auto& id : gen_tasks) {
        if (TaskSpec* task = task_named(id, line_of_key(*t, "tasks"))) targets.push_back(task);
      }
      if (gen_tasks.empty() && t->contains("tasks")) {
        diagnostics.error(file, line_of_key(*t, "tasks"), r.context() + " names no task");
      }
      const SceneSpec* base = nullptr;
      if (!from.empty() && (have_public || contains(hidden_ids, from))) {
        if (contains(base_ids, from)) {
          base = sheet.find_scene(from);
        } else {
          diagnostics.error(file, line_of_key(*t, "from"), not_defined("scene", from, base_ids));
        }
      }
      if (!base || errors_in(diagnostics) > errors_before) continue;
      for (SceneSpec& scene : draw_scenes(*base, count, seed, ranges, line_of(*t))) {
        if (sheet.find_scene(scene.id)) {
          diagnostics.error(file, line_of(*t),
                            "the generated scene id '" + scene.id +
                                "' is taken; another [[generate]] draws from the same scene "
                                "with the same seed");
          continue;
        }
        for (TaskSpec* task : targets) add_to_task(*task, scene.id, line_of(*t));
        sheet.scenes.push_back(std::move(scene));
      }
    }
  }

  for (const auto& id : hidden_ids) {
    if (graded.count(id) || !have_public) continue;
    diagnostics.warning(file, sheet.find_scene(id)->line,
                        "hidden scene '" + id + "' is graded by no task; name it in a [[hidden]]");
  }

  top.finish();
  if (diagnostics.has_errors()) return diagnostics;
  return Result<SheetSpec>(std::move(sheet), std::move(diagnostics));
}

}  // namespace sg::spec_detail
