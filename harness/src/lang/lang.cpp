// Message catalogues (lang.hpp). The TOML texts are built into the command
// (embed_catalogues.cmake); they are read once, on first use. Nested tables
// make dotted keys: [check] total = "..." is "check.total".
#include "shadergrade/lang.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <iostream>
#include <memory>

namespace sg::lang_detail {
extern const std::pair<std::string_view, std::string_view> kCatalogues[];
extern const int kCatalogueCount;
}  // namespace sg::lang_detail

namespace sg::lang {

namespace {

void flatten(const toml::table& table, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix.empty() ? std::string(key.str())
                                            : prefix + "." + std::string(key.str());
    if (const toml::table* inner = node.as_table()) {
      flatten(*inner, name, out);
    } else if (auto text = node.value<std::string>()) {
      out[name] = *text;
    }
  }
}

std::map<std::string, std::string> parse(std::string_view code, std::string_view text) {
  std::map<std::string, std::string> messages;
  try {
    flatten(toml::parse(text, std::string("harness/lang/") + std::string(code) + ".toml"), "",
            messages);
  } catch (const toml::parse_error& e) {
    // The catalogues are the harness's own and tested; this is a build gone wrong.
    std::cerr << "shadergrade: the '" << code << "' message catalogue is broken: "
              << e.description() << "\n";
  }
  return messages;
}

struct Catalogues {
  std::vector<std::unique_ptr<Catalogue>> all;  // English first
};

const Catalogues& loaded() {
  static const Catalogues* catalogues = [] {
    auto* c = new Catalogues;
    std::string_view english;
    for (int i = 0; i < lang_detail::kCatalogueCount; ++i) {
      if (lang_detail::kCatalogues[i].first == "en") english = lang_detail::kCatalogues[i].second;
    }
    c->all.push_back(std::make_unique<Catalogue>("en", parse("en", english), nullptr));
    for (int i = 0; i < lang_detail::kCatalogueCount; ++i) {
      const auto& [code, text] = lang_detail::kCatalogues[i];
      if (code == "en") continue;
      c->all.push_back(
          std::make_unique<Catalogue>(std::string(code), parse(code, text), c->all.front().get()));
    }
    return c;
  }();
  return *catalogues;
}

}  // namespace

Catalogue::Catalogue(std::string code, std::map<std::string, std::string> messages,
                     const Catalogue* fallback)
    : code_(std::move(code)), messages_(std::move(messages)), fallback_(fallback) {}

bool Catalogue::has(std::string_view key) const {
  return messages_.find(std::string(key)) != messages_.end();
}

std::string Catalogue::operator()(std::string_view key, Args args) const {
  Slots slots;
  for (const auto& [slot, value] : args) slots.emplace_back(slot, value);
  return (*this)(key, slots);
}

std::string Catalogue::operator()(std::string_view key, const Slots& given) const {
  // A slot named "@name" holds a key: its sentence, worded here with the
  // other slots, fills {name}. One level deep, so no sentence loops.
  const bool nested = std::any_of(given.begin(), given.end(),
                                  [](const auto& slot) { return slot.first.starts_with('@'); });
  Slots resolved;
  if (nested) {
    Slots plain;
    for (const auto& slot : given)
      if (!slot.first.starts_with('@')) plain.push_back(slot);
    resolved = plain;
    for (const auto& [slot, sentence_key] : given) {
      if (slot.starts_with('@')) resolved.emplace_back(slot.substr(1), (*this)(sentence_key, plain));
    }
  }
  const Slots& args = nested ? resolved : given;
  auto it = messages_.find(std::string(key));
  if (it == messages_.end()) {
    if (fallback_) return (*fallback_)(key, given);
    std::string missing(1, '[');
    missing.append(key).push_back(']');
    return missing;
  }
  const std::string& sentence = it->second;
  std::string out;
  out.reserve(sentence.size() + 32);
  for (std::size_t i = 0; i < sentence.size(); ++i) {
    if (sentence[i] == '{') {
      const std::size_t close = sentence.find('}', i);
      if (close != std::string::npos) {
        const std::string_view name(sentence.data() + i + 1, close - i - 1);
        bool filled = false;
        for (const auto& [slot, value] : args) {
          if (slot == name) {
            out += value;
            filled = true;
            break;
          }
        }
        // An unfilled slot stays visible, as a missing key does.
        if (!filled) out.append(sentence, i, close - i + 1);
        i = close;
        continue;
      }
    }
    out += sentence[i];
  }
  return out;
}

const Catalogue& catalogue(std::string_view code) {
  for (const auto& c : loaded().all)
    if (c->code() == code) return *c;
  return *loaded().all.front();
}

std::vector<std::string> codes() {
  std::vector<std::string> out;
  for (const auto& c : loaded().all) out.push_back(c->code());
  return out;
}

Diagnostic message(Severity severity, std::string file, int line, std::string key, Slots slots,
                   int column) {
  Diagnostic d{severity, std::move(file), line, column, catalogue("en")(key, slots)};
  d.key = std::move(key);
  d.slots = std::move(slots);
  return d;
}

Diagnostic in_language(const Diagnostic& d, std::string_view code) {
  Diagnostic out = d;
  if (!d.key.empty()) out.message = catalogue(code)(d.key, d.slots);
  return out;
}

std::vector<std::string> slots_of(std::string_view sentence) {
  std::vector<std::string> out;
  for (std::size_t i = sentence.find('{'); i != std::string_view::npos;
       i = sentence.find('{', i + 1)) {
    const std::size_t close = sentence.find('}', i);
    if (close == std::string_view::npos) break;
    out.emplace_back(sentence.substr(i + 1, close - i - 1));
  }
  return out;
}

}  // namespace sg::lang
