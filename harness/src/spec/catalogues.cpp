// The two catalogues of shaders that the calibration and the diagnosis use:
// known mistakes (reference/<sheet>/mistakes/mistakes.toml) and correct
// alternatives (test data). Both list entries whose shaders live in
// <catalogue folder>/<task>/<id>/.
#include <toml++/toml.h>

#include <set>

#include "shadergrade/files.hpp"
#include "shadergrade/spec.hpp"
#include "spec/spec_reader.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

// One [[<kind>]] entry: the fields every catalogue has, and the table for
// the rest.
struct Entry {
  std::string task, id, title;
  fs::path dir;
  int line = 0;
  const toml::table* table = nullptr;
};

// Reads the [[<kind>]] entries of a catalogue, checking what all catalogues
// share: known keys only, task/id/title present, no duplicates, and (when
// `require_shaders`) a shader folder per entry. `required` names further
// keys an entry must have.
Result<std::vector<Entry>> read_entries(const fs::path& file, const std::string& kind,
                                        const std::set<std::string>& keys,
                                        const std::vector<std::string>& required,
                                        bool require_shaders, toml::table& root) {
  const std::string shown = file.generic_string();
  auto text = read_file(file);
  if (!text) return single_error(shown, 0, "cannot read the " + kind + " catalogue");
  Diagnostics diagnostics;
  try {
    root = toml::parse(*text, shown);
  } catch (const toml::parse_error& e) {
    diagnostics.error(shown, static_cast<int>(e.source().begin.line), std::string(e.description()));
    return diagnostics;
  }
  const toml::array* list = root[kind].as_array();
  if (!list) return single_error(shown, 1, "expected [[" + kind + "]] entries");

  std::vector<Entry> out;
  std::set<std::string> seen;
  for (const auto& node : *list) {
    const toml::table* t = node.as_table();
    const int line = static_cast<int>(node.source().begin.line);
    if (!t) {
      diagnostics.error(shown, line, "each [[" + kind + "]] must be a table");
      continue;
    }
    Entry e;
    e.line = line;
    e.table = t;
    e.task = (*t)["task"].value_or(std::string());
    e.id = (*t)["id"].value_or(std::string());
    e.title = (*t)["title"].value_or(std::string());
    for (const auto& [key, value] : *t) {
      if (!keys.count(std::string(key.str()))) {
        diagnostics.error(shown, static_cast<int>(key.source().begin.line),
                          "unknown key '" + std::string(key.str()) + "' in a [[" + kind + "]]");
      }
    }
    bool complete = !e.task.empty() && !e.id.empty() && !e.title.empty();
    for (const auto& key : required)
      complete = complete && !(*t)[key].value_or(std::string()).empty();
    if (!complete) {
      std::string needed = "'task', 'id', 'title'";
      for (const auto& key : required) needed += ", '" + key + "'";
      diagnostics.error(shown, line, "a [[" + kind + "]] needs " + needed);
      continue;
    }
    if (!seen.insert(e.task + "/" + e.id).second) {
      diagnostics.error(shown, line,
                        kind + " '" + e.id + "' of task '" + e.task + "' is listed twice");
    }
    e.dir = file.parent_path() / e.task / e.id;
    std::error_code ec;
    if (require_shaders && !fs::is_directory(e.dir, ec)) {
      diagnostics.error(shown, line,
                        kind + " '" + e.id + "' has no shaders in " + e.dir.generic_string());
    }
    out.push_back(std::move(e));
  }
  if (diagnostics.has_errors()) return diagnostics;
  return out;
}

}  // namespace

Result<std::vector<MistakeSpec>> load_mistakes(const fs::path& file,
                                               const TextureSettings& sheet_textures) {
  // A student kit ships the catalogue and the mistakes' baked images but not
  // their shaders (each is nearly a solution), so the folders may be absent.
  toml::table root;
  auto entries = read_entries(
      file, "mistake",
      {"task", "id", "title", "title_de", "hint", "hint_de", "shaders", "textures", "signature"},
      {"hint"}, /*require_shaders=*/false, root);
  if (!entries) return entries.diagnostics();
  std::vector<MistakeSpec> out;
  Diagnostics diagnostics;
  const std::string shown = file.generic_string();
  for (const Entry& e : *entries) {
    MistakeSpec m;
    m.task = e.task;
    m.id = e.id;
    m.title = e.title;
    m.hint = (*e.table)["hint"].value_or(std::string());
    // The older form of the German texts; mistakes.de.toml is the one to use.
    if (auto de = (*e.table)["title_de"].value<std::string>()) m.title_translations["de"] = *de;
    if (auto de = (*e.table)["hint_de"].value<std::string>()) m.hint_translations["de"] = *de;
    m.dir = e.dir;
    m.line = e.line;
    if (auto shaders = (*e.table)["shaders"].value<std::string>()) {
      m.dir = (file.parent_path() / *shaders).lexically_normal();
      if (m.dir.filename().empty()) m.dir = m.dir.parent_path();  // "a/b/" from "a/b/c/.."
    }
    if (const toml::node* signature = e.table->get("signature")) {
      m.signature = signature->value_or(std::string());
      if (m.signature != kLightDistanceFalloff && m.signature != kLightGain) {
        diagnostics.error(shown, spec_detail::line_of(*signature),
                          "'signature' of mistake '" + m.id + "' must be \"" +
                              kLightDistanceFalloff + "\" or \"" + kLightGain + "\"");
      }
    }
    if (const toml::node* textures = e.table->get("textures")) {
      if (const toml::table* t = textures->as_table()) {
        TextureSettings settings = sheet_textures;
        spec_detail::read_texture_settings(*t, "the textures of mistake '" + m.id + "'", shown,
                                           diagnostics, settings);
        m.textures = settings;
      } else {
        diagnostics.error(shown, spec_detail::line_of(*textures),
                          "'textures' of mistake '" + m.id + "' must be a table");
      }
    }
    out.push_back(std::move(m));
  }
  if (diagnostics.has_errors()) return diagnostics;
  spec_detail::TranslatableTexts texts(shown);
  for (MistakeSpec& m : out) {
    const std::string table = "mistake." + m.task + "." + m.id;
    texts.add(table, "title", m.title_translations);
    texts.add(table, "hint", m.hint_translations);
  }
  spec_detail::read_translations(file, texts, diagnostics);
  return Result<std::vector<MistakeSpec>>(std::move(out), std::move(diagnostics));
}

Result<std::vector<AlternativeSpec>> load_alternatives(const fs::path& file) {
  toml::table root;
  auto entries = read_entries(file, "alternative", {"task", "id", "title"}, {},
                              /*require_shaders=*/true, root);
  if (!entries) return entries.diagnostics();
  std::vector<AlternativeSpec> out;
  for (const Entry& e : *entries) out.push_back({e.task, e.id, e.title, e.dir, e.line});
  return out;
}

}  // namespace sg
