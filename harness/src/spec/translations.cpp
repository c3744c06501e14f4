// The translations of a sheet's texts (spec_reader.hpp): <stem>.<code>.toml
// beside the file whose texts they translate, one per language.
#include <algorithm>
#include <system_error>

#include "spec/spec_reader.hpp"

namespace sg::spec_detail {

namespace fs = std::filesystem;

namespace {

// "de" in "sheet.de.toml" for the stem "sheet"; "" for any other file.
std::string language_of(const fs::path& candidate, const std::string& stem) {
  const std::string name = candidate.filename().string();
  const std::string prefix = stem + ".";
  if (name.size() != prefix.size() + 2 + 5 || !name.starts_with(prefix) || !name.ends_with(".toml"))
    return {};
  const std::string code = name.substr(prefix.size(), 2);
  const bool letters =
      std::all_of(code.begin(), code.end(), [](char c) { return c >= 'a' && c <= 'z'; });
  return letters ? code : std::string();
}

void read_leaves(const toml::table& table, const std::string& prefix, const std::string& code,
                 const std::string& shown, TranslatableTexts& texts, Diagnostics& out) {
  for (const auto& [key, node] : table) {
    const std::string name =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const toml::table* inner = node.as_table()) {
      read_leaves(*inner, name, code, shown, texts, out);
      continue;
    }
    Translations* into = texts.find(name);
    if (!into) {
      std::string message = "'" + name + "' translates no text of " + texts.source();
      const std::string guess = closest_name(name, texts.keys());
      if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
      out.warning(shown, line_of(node), message);
      continue;
    }
    if (auto text = node.value<std::string>()) {
      (*into)[code] = *text;
    } else {
      out.warning(shown, line_of(node), "'" + name + "' must be a string");
    }
  }
}

}  // namespace

void TranslatableTexts::add(const std::string& table, const std::string& field,
                            Translations& into) {
  texts_[table + "." + field] = &into;
}

Translations* TranslatableTexts::find(const std::string& key) const {
  const auto it = texts_.find(key);
  return it == texts_.end() ? nullptr : it->second;
}

std::vector<std::string> TranslatableTexts::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, into] : texts_) out.push_back(key);
  return out;
}

void read_translations(const fs::path& file, TranslatableTexts& texts, Diagnostics& out) {
  for (const fs::path& path : translations_of(file)) {
    const std::string code = language_of(path, file.stem().string());
    const std::string shown = (file.parent_path() / path.filename()).generic_string();
    auto text = read_file(path);
    if (!text) {
      out.warning(shown, 0, "cannot read this translation; its texts stay in English");
      continue;
    }
    try {
      read_leaves(toml::parse(*text, shown), "", code, shown, texts, out);
    } catch (const toml::parse_error& e) {
      out.warning(shown, static_cast<int>(e.source().begin.line),
                  std::string(e.description()) + "; this translation is not used",
                  static_cast<int>(e.source().begin.column));
    }
  }
}

}  // namespace sg::spec_detail

namespace sg {

std::vector<std::filesystem::path> translations_of(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const std::string stem = file.stem().string();
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string code = spec_detail::language_of(entry.path(), stem);
    if (!code.empty() && code != "en" && entry.is_regular_file(ec)) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());  // the same order on every file system
  return found;
}

}  // namespace sg
