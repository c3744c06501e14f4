// Internal to the spec module: the pieces of the sheet parser that the
// grading overlay (grading.cpp) shares with it, so that a hidden scene is read
// and checked by exactly the code that reads a public one.
#pragma once

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"

namespace sg::spec_detail {

inline int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Reads one TOML table, remembers which keys were asked for, and reports the
// rest as unknown (with a suggestion), so a typo never passes silently.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string context, const std::string& file,
              Diagnostics& diagnostics)
      : table_(table), context_(std::move(context)), file_(file), diagnostics_(diagnostics) {}

  ~TableReader() { finish(); }
  TableReader(const TableReader&) = delete;
  TableReader& operator=(const TableReader&) = delete;

  int line() const { return line_of(table_); }

  const toml::node* node(const std::string& key) {
    known_.push_back(key);
    return table_.get(key);
  }

  bool has(const std::string& key) {
    known_.push_back(key);
    return table_.contains(key);
  }

  void string(const std::string& key, std::string& out, bool required = false) {
    const toml::node* n = node(key);
    if (!n) return missing(key, required, "a string");
    if (auto v = n->value<std::string>()) {
      out = *v;
    } else {
      wrong_type(*n, key, "a string");
    }
  }

  void boolean(const std::string& key, bool& out) {
    const toml::node* n = node(key);
    if (!n) return;
    if (auto v = n->value<bool>()) {
      out = *v;
    } else {
      wrong_type(*n, key, "true or false");
    }
  }

  template <class T>
  void number(const std::string& key, T& out, double min, double max, bool required = false) {
    const toml::node* n = node(key);
    if (!n) return missing(key, required, "a number");
    auto v = n->value<double>();
    if (!v) return wrong_type(*n, key, "a number");
    // Written so that NaN (valid TOML) fails it too: it compares false with
    // both bounds, and converting it to an integer below is undefined.
    if (!(*v >= min && *v <= max)) {
      std::ostringstream s;
      s.precision(12);  // whole bounds such as a seed's 4294967295 in full
      s << "'" << key << "' in " << context_ << " is " << *v << "; it must lie between " << min
        << " and " << max;
      diagnostics_.error(file_, line_of(*n), s.str());
      return;
    }
    if constexpr (std::is_integral_v<T>) {
      if (*v != static_cast<double>(static_cast<long long>(*v))) {
        return wrong_type(*n, key, "a whole number");
      }
    }
    out = static_cast<T>(*v);
  }

  void vec3(const std::string& key, glm::vec3& out, bool required = false) {
    const toml::node* n = node(key);
    if (!n) return missing(key, required, "an array of 3 numbers");
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) return wrong_type(*n, key, "an array of 3 numbers such as [1, 0, 0]");
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      auto c = (*a)[static_cast<std::size_t>(i)].value<double>();
      if (!c) return wrong_type(*n, key, "an array of 3 numbers such as [1, 0, 0]");
      // nan, inf and values beyond a float's range would reach the renderer
      // as NaN or infinity (and the conversion of the latter is undefined).
      if (!(std::abs(*c) <= std::numeric_limits<float>::max())) {
        return wrong_type(*n, key, "an array of 3 finite numbers such as [1, 0, 0]");
      }
      v[i] = static_cast<float>(*c);
    }
    out = v;
  }

  // An array of strings.
  void strings(const std::string& key, std::vector<std::string>& out, bool required = false) {
    const toml::node* n = node(key);
    if (!n) return missing(key, required, "an array of strings");
    const toml::array* a = n->as_array();
    if (!a) return wrong_type(*n, key, "an array of strings");
    out.clear();
    for (const auto& e : *a) {
      auto s = e.value<std::string>();
      if (!s) return wrong_type(*n, key, "an array of strings");
      out.push_back(*s);
    }
  }

  // A sub-table; null (with an error when present but not a table).
  const toml::table* table(const std::string& key, bool required = false) {
    const toml::node* n = node(key);
    if (!n) {
      missing(key, required, "a table");
      return nullptr;
    }
    if (const toml::table* t = n->as_table()) return t;
    wrong_type(*n, key, "a table such as { key = value }");
    return nullptr;
  }

  const toml::array* array(const std::string& key, bool required = false) {
    const toml::node* n = node(key);
    if (!n) {
      missing(key, required, "an array");
      return nullptr;
    }
    if (const toml::array* a = n->as_array()) return a;
    wrong_type(*n, key, "an array");
    return nullptr;
  }

  const std::string& context() const { return context_; }

  // Reports the keys nobody asked for; runs at most once.
  void finish() {
    if (finished_) return;
    finished_ = true;
    report_unknown_keys();
  }

 private:
  void missing(const std::string& key, bool required, const char* what) {
    if (!required) return;
    diagnostics_.error(file_, line(), context_ + " needs '" + key + "' (" + what + ")");
  }

  void wrong_type(const toml::node& n, const std::string& key, const char* what) {
    diagnostics_.error(file_, line_of(n), "'" + key + "' in " + context_ + " must be " + what);
  }

  void report_unknown_keys() {
    for (const auto& [key, value] : table_) {
      const std::string name(key.str());
      if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
      std::string message = "unknown key '" + name + "' in " + context_;
      if (std::string guess = closest_name(name, known_); !guess.empty()) {
        message += "; did you mean '" + guess + "'?";
      } else {
        message += "; known keys are " + join_names(known_);
      }
      int at = static_cast<int>(key.source().begin.line);
      diagnostics_.error(file_, at > 0 ? at : line_of(value), message);
    }
  }

  const toml::table& table_;
  std::string context_;
  const std::string& file_;
  Diagnostics& diagnostics_;
  std::vector<std::string> known_;
  bool finished_ = false;
};

// How many numbers a value of this GLSL type holds; 0 for the opaque types.
std::size_t components_of(const std::string& type);

// A number, a boolean, or an array of up to 16 numbers, each finite as a
// float, as doubles; nullopt otherwise.
std::optional<std::vector<double>> numbers_of(const toml::node& node);

// Numbers as the renderer gets them, for canonical texts: floats, "[a,b]".
std::ostream& write_numbers(std::ostream& s, const std::vector<double>& numbers);

// The contract's parts (contract_reader.cpp): [image.<id>] tables, and the
// attributes, uniforms (with the samplers' recipes, units in order) and
// outputs of [interface].
void read_image_slots(const toml::table& images, Contract& contract, const std::string& file,
                      Diagnostics& diagnostics);
void read_attributes(const toml::array& list, Contract& contract, const std::string& file,
                     Diagnostics& diagnostics);
void read_uniforms(const toml::array& list, Contract& contract, TextureSettings& textures,
                   const std::string& file, Diagnostics& diagnostics);
void read_outputs(const toml::array& list, std::vector<InterfaceVariable>& out,
                  const std::string& file, Diagnostics& diagnostics);

// The [pass.<name>] tables (pass_reader.cpp), their shader paths resolved
// against `dir`; then, with the uniforms and tasks read, what refers to a
// pass: samplers of its target, values of its camera, the tasks' lists.
void read_passes(const toml::table& passes, Contract& contract, const std::filesystem::path& dir,
                 const std::string& file, Diagnostics& diagnostics);
void check_pass_references(const Contract& contract, const TextureSettings& textures,
                           const std::vector<TaskSpec>& tasks, const std::string& file,
                           Diagnostics& diagnostics);

// Reads one [scene.<id>] table; relative asset paths resolve against `dir`.
// Its keys beyond the structural ones (mesh, model, camera ...) are the
// contract's images and scene values, which check_scene_values checks.
SceneSpec read_scene(const std::string& id, const toml::table& t, const Contract& contract,
                     const std::filesystem::path& dir, const std::string& file,
                     Diagnostics& diagnostics);

// Checks a scene's values against the contract: every value is taken by a
// uniform and has its type's size; every scene value without a default is
// given.
void check_scene_values(const SceneSpec& scene, const Contract& contract, const std::string& file,
                        Diagnostics& diagnostics);

// Reads the `textures` table of a known mistake over `out`, the sheet's
// recipes: `{ uLeanFirst = { bits = 8 } }` changes that sampler's recipe;
// what is not named keeps the sheet's value.
void read_texture_settings(const toml::table& t, const std::string& context,
                           const std::string& file, Diagnostics& diagnostics, TextureSettings& out);

// The spec file that `path` names: a folder's sheet.toml, or `path` itself.
std::filesystem::path sheet_file_of(const std::filesystem::path& path);

// Loads a public sheet; a grading file there is an error (overlays do not
// stack, which also keeps two overlays that name each other from recursing).
Result<SheetSpec> load_public_sheet(const std::filesystem::path& path);

// The overlay of a grading file whose TOML is `root` (it has a [grading]
// table); defined in grading.cpp.
Result<SheetSpec> parse_grading(const toml::table& root, const std::string& file,
                                const std::filesystem::path& dir);

// The texts of one file that translations may give in other languages, each
// by its table's key path and its field: "task.phong" and "title" is what a
// translation's [task.phong] title = "..." sets.
class TranslatableTexts {
 public:
  explicit TranslatableTexts(std::string source) : source_(std::move(source)) {}
  void add(const std::string& table, const std::string& field, Translations& into);
  Translations* find(const std::string& key) const;  // "task.phong.title"
  std::vector<std::string> keys() const;
  const std::string& source() const { return source_; }  // the file, for messages

 private:
  std::string source_;
  std::map<std::string, Translations*> texts_;
};

// Reads the translations beside `file`: each <stem>.<code>.toml in its
// folder, <code> two lowercase letters ("sheet.de.toml" beside sheet.toml).
// Their problems are warnings: a sheet whose German text has a slip still
// grades, and reads in English where the translation fails.
void read_translations(const std::filesystem::path& file, TranslatableTexts& texts,
                       Diagnostics& out);

}  // namespace sg::spec_detail
