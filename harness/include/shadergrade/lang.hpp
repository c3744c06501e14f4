// The languages a student reads: message catalogues, one TOML file per
// language in harness/lang/ (built into the command), each mapping a key
// such as "check.total" to a sentence with {named} slots. English is the
// catalogue every other falls back on, key by key.
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg::lang {

// The values of a sentence's slots: {{"points", "7.5"}, {"max", "10"}}.
using Args = std::initializer_list<std::pair<std::string_view, std::string>>;
// The same, kept: what a Diagnostic holds to be worded again later. A slot
// named "@name" holds a key instead of a value: that key's sentence, worded
// with the other slots in the same language, fills {name} (a clause that
// varies, such as "did you mean ...?" or what the contract offers).
using Slots = std::vector<std::pair<std::string, std::string>>;

class Catalogue {
 public:
  Catalogue(std::string code, std::map<std::string, std::string> messages,
            const Catalogue* fallback);

  const std::string& code() const { return code_; }
  // The sentence of `key` with its slots filled. A key this catalogue lacks
  // is the fallback's; one that no catalogue has is shown as "[key]", so a
  // missing sentence is seen, not hidden.
  std::string operator()(std::string_view key, Args args = {}) const;
  std::string operator()(std::string_view key, const Slots& slots) const;
  bool has(std::string_view key) const;
  const std::map<std::string, std::string>& messages() const { return messages_; }

 private:
  std::string code_;
  std::map<std::string, std::string> messages_;
  const Catalogue* fallback_;
};

// The catalogue of a language code ("en", "de"); English for any other.
const Catalogue& catalogue(std::string_view code);
// The codes of the catalogues the command holds, English first.
std::vector<std::string> codes();

// A message of the harness's own about a place, worded in English, with its
// key and slots kept so that a report can word it in its language.
Diagnostic message(Severity severity, std::string file, int line, std::string key, Slots slots = {},
                   int column = 0);

// The diagnostic as a report in `code` shows it: a harness message in that
// language, a compiler's message as it is.
Diagnostic in_language(const Diagnostic& d, std::string_view code);

// The slots a sentence names, in order: {"points", "max"}.
std::vector<std::string> slots_of(std::string_view sentence);

}  // namespace sg::lang
