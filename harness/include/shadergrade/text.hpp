// Small text helpers shared by the modules that write messages.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

// Edit distance in half-steps: a change of case costs 1, any other edit 2.
int name_distance(std::string_view a, std::string_view b);

// The candidate closest to `name` when it is close enough to be a likely slip
// (at most a third of the longer name changed, at least 2 edits allowed, or
// one name contains the other, ignoring case); empty otherwise.
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// "a, b and c".
std::string join_names(const std::vector<std::string>& names, std::string_view last = " and ");

// XXH64 (libxxhash) of some bytes: the content hash of every cache, so that
// a thing is recognised by what it holds, never by its address or name.
std::uint64_t content_hash(const void* data, std::size_t size, std::uint64_t seed = 0);
inline std::uint64_t content_hash(std::string_view data, std::uint64_t seed = 0) {
  return content_hash(data.data(), data.size(), seed);
}
std::string hex64(std::uint64_t value);

// The text with every byte sequence that is not valid UTF-8 replaced by
// U+FFFD: what a student's file holds may be anything, and HTML, XML and
// JSON readers want valid text.
std::string valid_utf8(std::string_view text);

// For HTML and XML text and attribute values: & < > " ' escaped, control
// characters other than tab and newline dropped (XML 1.0 forbids them), and
// invalid UTF-8 repaired as valid_utf8 does.
std::string markup_escape(std::string_view text);

// The translations of a text a student reads, by language code ("de" ->
// "..."). The text itself, in English, is kept beside them: English is the
// language every sheet is written in, and the one a missing translation
// falls back on.
using Translations = std::map<std::string, std::string>;

// `english` in the language `code`: its translation where there is one.
const std::string& in_language(const std::string& english, const Translations& translations,
                               std::string_view code);
// The text to write for the language `code`: `english` itself for "en",
// else its translation's entry.
std::string& text_to_write(std::string& english, Translations& translations,
                           std::string_view code);

// Standard base64 (RFC 4648) with padding, for data: URLs.
std::string base64(std::string_view bytes);

}  // namespace sg
