#include "glsl/source_text.hpp"
#include "shadergrade/lang.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sg::glsl {

namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is not valid.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned min = 0;
  unsigned cp = 0;
  if ((b0 & 0xE0) == 0xC0) {
    n = 2, min = 0x80, cp = b0 & 0x1Fu;
  } else if ((b0 & 0xF0) == 0xE0) {
    n = 3, min = 0x800, cp = b0 & 0x0Fu;
  } else if ((b0 & 0xF8) == 0xF0) {
    n = 4, min = 0x10000, cp = b0 & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

std::string hex_byte(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

std::string format_size(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return buf;
}

bool only_whitespace(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return is_blank(c) || c == '\n'; });
}

// Skips blanks, newlines and comments from `i`; counts lines.
void skip_space_and_comments(std::string_view t, std::size_t& i, int& line) {
  while (i < t.size()) {
    const char c = t[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (is_blank(c)) {
      ++i;
    } else if (c == '\\' && i + 1 < t.size() && t[i + 1] == '\n') {
      i += 2, ++line;
    } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i < t.size() && t[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      i += 2;
      while (i < t.size() && !(t[i] == '*' && i + 1 < t.size() && t[i + 1] == '/')) {
        if (t[i] == '\n') ++line;
        ++i;
      }
      i = std::min(t.size(), i + 2);
    } else {
      return;
    }
  }
}

// Skips blanks and comments that stay on the current line.
void skip_inline_space(std::string_view t, std::size_t& i) {
  while (i < t.size()) {
    if (is_blank(t[i])) {
      ++i;
    } else if (t[i] == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      const std::size_t end = t.find("*/", i + 2);
      const std::size_t nl = t.find('\n', i + 2);
      if (end == std::string_view::npos || (nl != std::string_view::npos && nl < end)) return;
      i = end + 2;
    } else {
      return;
    }
  }
}

std::string_view read_word(std::string_view t, std::size_t& i) {
  const std::size_t start = i;
  while (i < t.size() && !is_blank(t[i]) && t[i] != '\n' && t[i] != '/') ++i;
  return t.substr(start, i - start);
}

// "#line N" would make glslang report lines other than the file's own, which
// are what a student needs; the directive has no other effect worth keeping.
void blank_line_directives(std::string& t) {
  bool at_line_start = true;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    const char next = i + 1 < t.size() ? t[i + 1] : '\0';
    if (c == '\n') {
      at_line_start = true;
    } else if (is_blank(c)) {
      // keeps at_line_start
    } else if (c == '/' && next == '*') {
      const std::size_t end = t.find("*/", i + 2);
      i = end == std::string::npos ? t.size() : end + 1;
    } else if (c == '/' && next == '/') {
      while (i + 1 < t.size() && t[i + 1] != '\n') ++i;
    } else if (c == '#' && at_line_start) {
      std::size_t j = i + 1;
      while (j < t.size() && is_blank(t[j])) ++j;
      const bool is_line =
          t.compare(j, 4, "line") == 0 && (j + 4 >= t.size() || !is_ident_char(t[j + 4]));
      std::size_t k = i;
      for (; k < t.size() && t[k] != '\n'; ++k) {
        if (t[k] == '\\' && k + 1 < t.size() && t[k + 1] == '\n') {
          ++k;  // a continued directive: keep the newline
          continue;
        }
        if (is_line) t[k] = ' ';
      }
      i = k - 1;
      at_line_start = false;
    } else {
      at_line_start = false;
    }
  }
}

}  // namespace

PreparedSource prepare_source(const std::string& path, std::string_view raw) {
  PreparedSource out;
  if (raw.size() > kMaxSourceBytes) {
    out.issues.add(lang::message(Severity::error, path, 0, "glsl.file_too_large",
                                 {{"size", format_size(raw.size())},
                                  {"limit", format_size(kMaxSourceBytes)}}));
    out.compilable = false;
    return out;
  }
  if (raw.empty() || only_whitespace(raw)) {
    out.issues.add(lang::message(Severity::error, path, 0, "glsl.file_empty"));
    out.compilable = false;
    return out;
  }
  if (raw.size() >= 2 &&
      ((raw[0] == '\xFF' && raw[1] == '\xFE') || (raw[0] == '\xFE' && raw[1] == '\xFF'))) {
    out.issues.add(lang::message(Severity::error, path, 1, "glsl.utf16"));
    out.compilable = false;
    return out;
  }
  const auto nul_count = static_cast<std::size_t>(std::count(raw.begin(), raw.end(), '\0'));
  if (nul_count > 16 && nul_count * 10 > raw.size()) {
    out.issues.add(lang::message(Severity::error, path, 0, "glsl.binary",
                                 {{"count", std::to_string(nul_count)}}));
    out.compilable = false;
    return out;
  }

  std::size_t i = 0;
  if (raw.substr(0, 3) == "\xEF\xBB\xBF") {
    // Editors on Windows add it; what follows is the student's code, read
    // as it is (the grader strips it before it gets here and says so).
    out.issues.add(lang::message(Severity::warning, path, 1, "glsl.bom", {}, 1));
    i = 3;
  }

  out.text.reserve(raw.size());
  int line = 1;
  int column = 1;
  int first_nul_line = 0, first_nul_column = 0;
  int first_bad_line = 0, first_bad_column = 0;
  unsigned char first_bad_byte = 0;
  std::size_t bad_lines = 0;
  int last_bad_line = 0;
  while (i < raw.size()) {
    const char c = raw[i];
    if (c == '\r') {
      out.text += '\n';
      i += (i + 1 < raw.size() && raw[i + 1] == '\n') ? 2 : 1;
      ++line, column = 1;
      continue;
    }
    if (c == '\n') {
      out.text += '\n';
      ++i, ++line, column = 1;
      continue;
    }
    if (c == '\0') {
      if (first_nul_line == 0) first_nul_line = line, first_nul_column = column;
      out.text += ' ';
      ++i, ++column;
      continue;
    }
    const std::size_t n = utf8_sequence_length(raw, i);
    if (n == 0) {
      if (first_bad_line == 0) {
        first_bad_line = line, first_bad_column = column;
        first_bad_byte = static_cast<unsigned char>(c);
      }
      if (last_bad_line != line) ++bad_lines, last_bad_line = line;
      out.text += c;  // glslang reports it if it is outside a comment
      ++i, ++column;
      continue;
    }
    out.text.append(raw.substr(i, n));
    i += n, ++column;
  }

  blank_line_directives(out.text);

  if (first_nul_line != 0) {
    out.issues.add(nul_count > 1 ? lang::message(Severity::error, path, first_nul_line,
                                                 "glsl.nul_bytes",
                                                 {{"more", std::to_string(nul_count - 1)}},
                                                 first_nul_column)
                                 : lang::message(Severity::error, path, first_nul_line,
                                                 "glsl.nul_byte", {}, first_nul_column));
  }
  if (first_bad_line != 0) {
    lang::Slots slots{{"byte", hex_byte(first_bad_byte)}};
    if (bad_lines > 1) slots.emplace_back("more", std::to_string(bad_lines - 1));
    out.issues.add(lang::message(Severity::warning, path, first_bad_line,
                                 bad_lines > 1 ? "glsl.invalid_utf8_lines" : "glsl.invalid_utf8",
                                 std::move(slots), first_bad_column));
  }
  return out;
}

VersionDirective find_version(std::string_view t) {
  VersionDirective v;
  std::size_t i = 0;
  int line = 1;
  skip_space_and_comments(t, i, line);
  v.line = i < t.size() ? line : 1;
  if (i >= t.size() || t[i] != '#') return v;
  ++i;
  skip_inline_space(t, i);
  std::size_t word_start = i;
  while (i < t.size() && is_ident_char(t[i])) ++i;
  if (t.substr(word_start, i - word_start) != "version") return v;
  v.found = true;
  skip_inline_space(t, i);
  v.number = std::string(read_word(t, i));
  skip_inline_space(t, i);
  v.profile = std::string(read_word(t, i));
  return v;
}

std::string expected_version_line(const ValidationOptions& options) {
  std::string s = "#version " + std::to_string(options.required_version);
  if (options.require_core_profile) s += " core";
  return s;
}

Diagnostics check_version(const std::string& path, std::string_view text,
                          const ValidationOptions& options) {
  Diagnostics d;
  const std::string expected = expected_version_line(options);
  const VersionDirective v = find_version(text);
  if (!v.found) {
    d.add(lang::message(Severity::error, path, 1, "glsl.version_missing", {{"expected", expected}}));
    return d;
  }
  const std::string written = "#version " + v.number + (v.profile.empty() ? "" : " " + v.profile);
  const bool number_ok = v.number == std::to_string(options.required_version);
  if (v.number.empty()) {
    d.add(lang::message(Severity::error, path, v.line, "glsl.version_without_number",
                        {{"expected", expected}}));
  } else if (!number_ok || v.profile == "es") {
    const bool es = v.profile == "es" || v.number == "100";
    const std::string wanted = std::to_string(options.required_version / 100) + "." +
                               std::to_string(options.required_version % 100 / 10) +
                               std::to_string(options.required_version % 10) +
                               (options.require_core_profile ? " core" : "");
    d.add(lang::message(Severity::error, path, v.line,
                        es ? "glsl.version_es" : "glsl.version_wrong",
                        {{"written", written}, {"wanted", wanted}, {"expected", expected}}));
  } else if (v.profile.empty() || v.profile == "core") {
    // "#version 330" means the core profile.
  } else if (v.profile == "compatibility") {
    if (options.require_core_profile) {
      d.add(lang::message(Severity::error, path, v.line, "glsl.compatibility_profile",
                          {{"written", written}, {"expected", expected}}));
    }
  } else {
    d.add(lang::message(Severity::error, path, v.line, "glsl.unknown_profile",
                        {{"written", written}, {"profile", v.profile}, {"expected", expected}}));
  }
  return d;
}

SourceIndex::SourceIndex(std::string_view text) : text_(text) {
  const std::string_view t = text_;
  std::size_t i = 0;
  int line = 1;
  std::size_t line_start = 0;
  int depth = 0;
  bool at_line_start = true;
  while (i < t.size()) {
    const char c = t[i];
    if (c == '\n') {
      ++i, ++line, line_start = i, at_line_start = true;
      continue;
    }
    if (is_blank(c)) {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '/') {
      while (i < t.size() && t[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < t.size() && t[i + 1] == '*') {
      i += 2;
      while (i < t.size() && !(t[i] == '*' && i + 1 < t.size() && t[i + 1] == '/')) {
        if (t[i] == '\n') ++line, line_start = i + 1;
        ++i;
      }
      i = std::min(t.size(), i + 2);
      continue;
    }
    if (c == '#' && at_line_start) {
      // A preprocessor line, with its continuations.
      while (i < t.size() && t[i] != '\n') {
        if (t[i] == '\\' && i + 1 < t.size() && t[i + 1] == '\n') ++line, ++i, line_start = i + 1;
        ++i;
      }
      continue;
    }
    at_line_start = false;
    const int column = static_cast<int>(i - line_start) + 1;
    std::size_t len = 1;
    if (is_ident_start(c)) {
      while (i + len < t.size() && is_ident_char(t[i + len])) ++len;
    } else if (std::isdigit(static_cast<unsigned char>(c)) != 0) {
      while (i + len < t.size() && (is_ident_char(t[i + len]) || t[i + len] == '.')) ++len;
    }
    if (c == '}') --depth;
    tokens_.push_back({t.substr(i, len), line, column, depth});
    if (c == '{') ++depth;
    i += len;
  }
}

SourceIndex::Place SourceIndex::find_declaration(
    std::string_view name, const std::vector<std::string_view>& storage) const {
  std::size_t statement_start = 0;
  Place global_use;
  for (std::size_t k = 0; k < tokens_.size(); ++k) {
    const Token& tok = tokens_[k];
    if (tok.brace_depth == 0 && (tok.text == ";" || tok.text == "{" || tok.text == "}")) {
      statement_start = k + 1;
      continue;
    }
    if (tok.text != name) continue;
    if (tok.brace_depth == 0 && global_use.line == 0) global_use = {tok.line, tok.column};
    if (tok.brace_depth == 0) {
      for (std::size_t j = statement_start; j < k; ++j) {
        if (std::find(storage.begin(), storage.end(), tokens_[j].text) != storage.end()) {
          return {tok.line, tok.column};
        }
      }
    } else if (tok.brace_depth == 1) {
      // A member of an interface block: "uniform Block { vec3 name; }".
      std::size_t j = k;
      while (j > 0 && tokens_[j - 1].brace_depth > 0) --j;
      if (j >= 3 && tokens_[j - 1].text == "{" &&
          std::find(storage.begin(), storage.end(), tokens_[j - 3].text) != storage.end()) {
        return {tok.line, tok.column};
      }
    }
  }
  if (global_use.line != 0) return global_use;
  return find_identifier(name);
}

SourceIndex::Place SourceIndex::find_identifier(std::string_view name) const {
  for (const Token& tok : tokens_) {
    if (tok.text == name) return {tok.line, tok.column};
  }
  return {};
}

std::string sanitize_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence_length(s, i);
    if (n == 0 || (n == 1 && static_cast<unsigned char>(s[i]) < 0x20 && s[i] != '\t')) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(s[i]));
      out += buf;
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace sg::glsl
