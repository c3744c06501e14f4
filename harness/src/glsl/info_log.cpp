#include "glsl/info_log.hpp"

#include <cctype>
#include <utility>

#include "glsl/source_text.hpp"

namespace sg::glsl {

namespace {

struct Prefix {
  std::string_view text;
  Severity severity;
};

constexpr Prefix kPrefixes[] = {
    {"ERROR: ", Severity::error},
    {"WARNING: ", Severity::warning},
    {"INTERNAL ERROR: ", Severity::error},
    {"UNIMPLEMENTED: ", Severity::error},
    {"NOTE: ", Severity::note},
};

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

// "0:12: rest" -> line 12 and "rest". The string part is a number, or a name
// when the shader used #line with a file name; it has no spaces.
bool split_location(std::string_view body, int& line, std::string_view& rest) {
  const std::size_t end = body.find(": ");
  if (end == std::string_view::npos) return false;
  const std::string_view loc = body.substr(0, end);
  if (loc.find(' ') != std::string_view::npos) return false;
  const std::size_t colon = loc.rfind(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  std::string_view line_text = loc.substr(colon + 1);
  std::string_view string_part = loc.substr(0, colon);
  // With column information glslang writes "0:12:5"; keep the line.
  if (const std::size_t c2 = string_part.rfind(':'); c2 != std::string_view::npos &&
                                                     all_digits(string_part.substr(c2 + 1)) &&
                                                     all_digits(line_text)) {
    line_text = string_part.substr(c2 + 1);
  }
  if (!all_digits(line_text) || line_text.size() > 9) return false;
  line = std::stoi(std::string(line_text));
  rest = body.substr(end + 2);
  return true;
}

bool is_summary(std::string_view message) {
  // "3 compilation errors.  No code generated." / "1 compilation errors."
  std::size_t i = 0;
  while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])) != 0) ++i;
  if (i > 0 && message.substr(i).starts_with(" compilation error")) return true;
  if (i > 0 && message.substr(i).starts_with(" compilation warning")) return true;
  return message == "'' : compilation terminated";
}

}  // namespace

std::vector<LogEntry> parse_info_log(std::string_view log) {
  std::vector<LogEntry> out;
  bool continuing = false;  // the last line started a message we kept
  while (!log.empty()) {
    std::size_t nl = log.find('\n');
    std::string_view raw = log.substr(0, nl);
    log = nl == std::string_view::npos ? std::string_view{} : log.substr(nl + 1);
    const std::string_view line = trim(raw);
    if (line.empty()) continue;

    const Prefix* prefix = nullptr;
    for (const Prefix& p : kPrefixes) {
      if (raw.starts_with(p.text) || line == trim(p.text)) {
        prefix = &p;
        break;
      }
    }
    if (prefix == nullptr) {
      // A continuation of the previous message, e.g. the stages of "Types must match:".
      if (continuing) {
        out.back().message += ' ';
        out.back().message += sanitize_utf8(line);
      } else {
        // Not a glslang message format we know: keep it rather than lose it.
        out.push_back({Severity::error, 0, false, sanitize_utf8(line)});
        continuing = true;
      }
      continue;
    }
    std::string_view body =
        raw.size() > prefix->text.size() ? raw.substr(prefix->text.size()) : std::string_view{};
    LogEntry e;
    e.severity = prefix->severity;
    std::string_view rest;
    if (split_location(body, e.line, rest)) {
      e.located = true;
      body = rest;
    }
    body = trim(body);
    if (is_summary(body) || body.empty()) {
      continuing = false;
      continue;
    }
    e.message = sanitize_utf8(body);
    out.push_back(std::move(e));
    continuing = true;
  }
  return out;
}

bool has_error(const std::vector<LogEntry>& log) {
  for (const LogEntry& e : log)
    if (e.severity == Severity::error) return true;
  return false;
}

}  // namespace sg::glsl
