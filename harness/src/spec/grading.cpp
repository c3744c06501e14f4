// The grading file: a tutor's overlay over a public sheet that adds hidden
// scenes to its tasks, written out or drawn from a seed (see load_sheet in
// spec.hpp; grading/sheet1.toml documents every key).
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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

// What a [[generate]] entry may vary, in the order it is drawn: every scene
// value the contract's uniforms take, in the order the uniforms are
// declared, then the model's rotation and scale. Every scene draws numbers
// for every one of them, varied or not (three, or as many as the value has
// if that is more), so that adding or dropping one key leaves the values
// drawn for the others unchanged.
bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

struct Slot {
  std::string key;             // a scene value's path, or "rotate" / "scale"
  std::size_t components = 3;  // of the value
  bool present = false;
  std::vector<float> min, max;
};

std::vector<Slot> slots_of(const Contract& contract) {
  std::vector<Slot> slots;
  for (const auto& u : contract.uniforms) {
    if (u.source.kind != UniformSource::Kind::scene) continue;
    if (std::any_of(slots.begin(), slots.end(),
                    [&](const Slot& s) { return s.key == u.source.path; })) {
      continue;
    }
    Slot slot;
    slot.key = u.source.path;
    slot.components = components_of(u.type);
    slots.push_back(slot);
  }
  slots.push_back({"rotate", 3, false, {}, {}});
  slots.push_back({"scale", 3, false, {}, {}});
  return slots;
}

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

// Reads `{ min = ..., max = ... }` for `slot`: numbers, or arrays of as many
// numbers as the value has.
void read_range(const toml::table& t, const std::string& context, Slot& slot,
                const std::string& file, Diagnostics& diagnostics) {
  const int errors_before = errors_in(diagnostics);
  TableReader r(t, context, file, diagnostics);
  auto bound = [&](const char* key, std::vector<float>& out) {
    const toml::node* n = r.node(key);
    if (!n) {
      diagnostics.error(file, line_of(t), context + " needs '" + key + "'");
      return;
    }
    std::vector<double> numbers;
    if (auto v = n->value<double>()) {
      numbers.push_back(*v);
    } else if (const toml::array* a = n->as_array()) {
      for (const auto& e : *a) {
        auto v2 = e.value<double>();
        if (!v2) break;
        numbers.push_back(*v2);
      }
      if (numbers.size() != a->size()) numbers.clear();
    }
    const bool finite = std::all_of(numbers.begin(), numbers.end(), [](double v) {
      return std::abs(v) <= std::numeric_limits<float>::max();
    });
    if (numbers.size() != slot.components || !finite) {
      std::string message = std::string("'") + key + "' of " + context + " must be ";
      message += slot.components == 1 ? std::string("a finite number")
                                      : std::to_string(slot.components) + " finite numbers";
      diagnostics.error(file, line_of(*n), message);
      return;
    }
    for (double v : numbers) out.push_back(static_cast<float>(v));
  };
  bound("min", slot.min);
  bound("max", slot.max);
  r.finish();
  if (errors_in(diagnostics) > errors_before) return;
  for (std::size_t c = 0; c < slot.components; ++c) {
    if (slot.min[c] <= slot.max[c]) continue;
    std::ostringstream s;
    s << context << ": min " << slot.min[c] << " exceeds max " << slot.max[c];
    if (slot.components > 1) s << " (component " << "xyzw"[c] << ")";
    diagnostics.error(file, line_of(t), s.str());
    return;
  }
  slot.present = true;
}

// Finds the ranges of a [[generate]] table: its keys beyond tasks, from,
// count and seed, dotted (`light.position = { min = ..., max = ... }`) as
// TOML nests them.
void read_ranges(const toml::table& t, const std::string& prefix, const std::string& context,
                 std::vector<Slot>& slots, const std::string& file, Diagnostics& diagnostics) {
  static const std::vector<std::string> kEntryKeys = {"tasks", "from", "count", "seed"};
  for (const auto& [key, node] : t) {
    const std::string name = prefix + std::string(key.str());
    if (prefix.empty() && contains(kEntryKeys, name)) continue;
    const toml::table* inner = node.as_table();
    if (inner && !inner->contains("min") && !inner->contains("max")) {
      read_ranges(*inner, name + ".", context, slots, file, diagnostics);
      continue;
    }
    auto slot = std::find_if(slots.begin(), slots.end(), [&](const Slot& s) { return s.key == name; });
    if (slot == slots.end()) {
      std::vector<std::string> keys;
      for (const auto& s2 : slots) keys.push_back(s2.key);
      std::string message = context + " varies '" + name +
                            "', which is no scene value of the sheet's uniforms";
      if (std::string guess = closest_name(name, keys); !guess.empty()) {
        message += "; did you mean '" + guess + "'?";
      } else {
        message += "; it may vary " + join_names(keys);
      }
      diagnostics.error(file, line_of(node), message);
      continue;
    }
    if (!inner) {
      diagnostics.error(file, line_of(node),
                        "'" + name + "' of " + context + " must be { min = ..., max = ... }");
      continue;
    }
    read_range(*inner, "'" + name + "' of " + context, *slot, file, diagnostics);
  }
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

void apply(const Slot& slot, const std::vector<float>& v, SceneSpec& scene) {
  if (slot.key == "rotate") {
    scene.model.rotate_degrees = {v[0], v[1], v[2]};
  } else if (slot.key == "scale") {
    scene.model.scale = {v[0], v[1], v[2]};
  } else {
    SceneValue& value = scene.values[slot.key];
    value.numbers.assign(v.begin(), v.end());
  }
}

// The `count` variations of `base` that `seed` draws.
std::vector<SceneSpec> draw_scenes(const SceneSpec& base, int count, std::uint32_t seed,
                                   const std::vector<Slot>& slots, int line) {
  std::vector<std::string> varied;
  for (const Slot& slot : slots)
    if (slot.present) varied.push_back(slot.key);
  std::mt19937 engine(seed);
  std::vector<SceneSpec> out;
  for (int i = 1; i <= count; ++i) {
    SceneSpec scene = base;
    scene.id = base.id + "-seed" + std::to_string(seed) + "-" + std::to_string(i);
    scene.description = "'" + base.id + "' with " + join_names(varied) + " drawn from seed " +
                        std::to_string(seed) + " (" + std::to_string(i) + " of " +
                        std::to_string(count) + ")";
    // The base's translations describe the base; this one reads in English
    // unless the grading file's translation gives it.
    scene.description_translations.clear();
    scene.line = line;
    scene.hidden = true;
    for (const Slot& slot : slots) {
      std::vector<float> u(std::max<std::size_t>(3, slot.components));
      for (float& c : u) c = unit(engine);
      if (!slot.present) continue;
      std::vector<float> v(slot.components);
      for (std::size_t c = 0; c < slot.components; ++c)
        v[c] = lerp_exact(slot.min[c], slot.max[c], u[c]);
      apply(slot, v, scene);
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
      // Without its public sheet a scene's keys cannot be told apart from
      // typos: only its id counts, so that the rest is still checked.
      if (!have_public) {
        hidden_ids.push_back(id);
        continue;
      }
      SceneSpec scene = read_scene(id, *t, sheet.contract, dir, file, diagnostics);
      check_scene_values(scene, sheet.contract, file, diagnostics);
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
      std::vector<Slot> slots = slots_of(sheet.contract);
      r.strings("tasks", gen_tasks, true);
      r.string("from", from, true);
      r.number("count", count, 1, 64, true);
      r.number("seed", seed, 0, 4294967295.0, true);
      for (const auto& [key, value] : *t) (void)r.node(std::string(key.str()));
      r.finish();
      read_ranges(*t, "", r.context(), slots, file, diagnostics);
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
      for (SceneSpec& scene : draw_scenes(*base, count, seed, slots, line_of(*t))) {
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
