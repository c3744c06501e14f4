// `calibrate --write`: the suggested bounds go into the sheet's own TOML text
// as a line edit, not by writing the parsed table back out, so that the
// comments, the order and the spacing a tutor chose survive. toml++ says
// where each task's tolerance is; only those lines change.
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <string_view>
#include <system_error>

#include "shadergrade/calibrate.hpp"
#include "shadergrade/files.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kCommentWidth = 79;  // columns, so every line stays under 80
constexpr std::string_view kCalibratedMark = "# Calibrated";

struct Line {
  std::string text;  // without its end
  std::string eol;   // "\n", "\r\n", or "" for a last line without one
};

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back({text.substr(start), ""});
      break;
    }
    const bool crlf = nl > start && text[nl - 1] == '\r';
    lines.push_back({text.substr(start, nl - start - (crlf ? 1 : 0)), crlf ? "\r\n" : "\n"});
    start = nl + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<Line>& lines) {
  std::string out;
  for (const Line& l : lines) out += l.text + l.eol;
  return out;
}

// toml++ counts columns in code points from 1; the edits need bytes.
std::size_t byte_of_column(const std::string& line, std::size_t column) {
  std::size_t i = 0;
  for (std::size_t c = 1; c < column && i < line.size(); ++c) {
    ++i;
    while (i < line.size() && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80) ++i;
  }
  return i;
}

std::string indent_of(const std::string& line) {
  return line.substr(0, std::min(line.size(), line.find_first_not_of(" \t")));
}

std::string_view trimmed(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  return first == std::string_view::npos ? std::string_view() : s.substr(first);
}

bool is_comment(const Line& l) { return trimmed(l.text).starts_with('#'); }

// The sentence as "# " lines of at most kCommentWidth columns, broken
// between words; a word longer than a line gets a line of its own.
std::vector<std::string> comment_lines(const std::string& sentence, const std::string& indent) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < sentence.size()) {
    std::size_t end = sentence.find(' ', start);
    if (end == std::string::npos) end = sentence.size();
    const std::string word = sentence.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    if (!line.empty() && line.size() + 1 + word.size() > kCommentWidth) {
      lines.push_back(line);
      line.clear();
    }
    line += line.empty() ? indent + "# " + word : " " + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// A table that has a header of its own ([task.x], [[task.x]]) holds no key
// line of the task itself.
bool under_own_header(const toml::node& value) {
  if (const toml::table* t = value.as_table()) return !t->is_inline();
  if (const toml::array* a = value.as_array()) {
    return a->is_array_of_tables() && !a->empty() && !(*a)[0].as_table()->is_inline();
  }
  return false;
}

// The 0-based index of the task's last key line (the end of a multi-line
// array such as `scenes` counts).
std::size_t last_key_line(const toml::table& task) {
  std::size_t last = task.source().begin.line;  // the [[task]] header
  for (const auto& [key, value] : task) {
    if (!under_own_header(value)) last = std::max<std::size_t>(last, value.source().end.line);
  }
  return last - 1;
}

// The tolerance line with the two bounds set. A key that is there gets its
// value replaced in place; a missing one is added before the closing brace.
// Null when the columns toml++ gives do not land on the braces.
std::optional<std::string> set_bounds(const std::string& line, const toml::table& tolerance,
                                      const ToleranceEdit& edit) {
  const std::size_t open = byte_of_column(line, tolerance.source().begin.column);
  const std::size_t close = byte_of_column(line, tolerance.source().end.column) - 1;
  if (close >= line.size() || open >= close || line[open] != '{' || line[close] != '}') {
    return std::nullopt;
  }
  struct Splice {
    std::size_t begin, end;
    std::string text;
  };
  std::vector<Splice> splices;
  std::string added;
  const std::pair<const char*, double> bounds[] = {{"max_error_share", edit.max_error_share},
                                                   {"max_mean_error", edit.max_mean_error}};
  for (const auto& [key, value] : bounds) {
    if (const toml::node* n = tolerance.get(key)) {
      splices.push_back({byte_of_column(line, n->source().begin.column),
                         byte_of_column(line, n->source().end.column), toml_float(value)});
    } else {
      added += (added.empty() && tolerance.empty() ? " " : ", ") + std::string(key) + " = " +
               toml_float(value);
    }
  }
  if (!added.empty()) {
    std::size_t at = close;  // after the last entry, before the spaces that pad the brace
    while (at > open + 1 && (line[at - 1] == ' ' || line[at - 1] == '\t')) --at;
    if (tolerance.empty()) {
      splices.push_back({open + 1, close, added + " "});
    } else {
      splices.push_back({at, at, added});
    }
  }
  // From the right, so that the offsets of the others stay valid.
  std::sort(splices.begin(), splices.end(),
            [](const Splice& a, const Splice& b) { return a.begin > b.begin; });
  std::string out = line;
  for (const Splice& s : splices) out.replace(s.begin, s.end - s.begin, s.text);
  return out;
}

// Lines [first, last) of the file become `lines`.
struct Replacement {
  std::size_t first = 0, last = 0;
  std::vector<std::string> lines;
  std::string task;
};

const toml::table* find_task(const toml::table& root, const std::string& id) {
  const toml::array* tasks = root.get_as<toml::array>("task");
  if (!tasks) return nullptr;
  for (const toml::node& n : *tasks) {
    const toml::table* t = n.as_table();
    if (t && t->get_as<std::string>("id") && t->get_as<std::string>("id")->get() == id) return t;
  }
  return nullptr;
}

// The replacement for one task, or an error about its place in the file.
Result<Replacement> replacement_for(const std::vector<Line>& lines, const toml::table& task,
                                    const ToleranceEdit& edit, const std::string& file) {
  Replacement r;
  r.task = edit.task;
  const toml::node* tolerance = task.get("tolerance");
  if (!tolerance) {
    // After the last key line, with that line's indentation.
    r.first = r.last = last_key_line(task) + 1;
    const std::string indent = indent_of(lines[r.first - 1].text);
    r.lines = comment_lines(edit.comment, indent);
    r.lines.push_back(indent +
                      "tolerance = { max_error_share = " + toml_float(edit.max_error_share) +
                      ", max_mean_error = " + toml_float(edit.max_mean_error) + " }");
    return r;
  }
  const int line_no = static_cast<int>(tolerance->source().begin.line);
  const toml::table* table = tolerance->as_table();
  if (!table || !table->is_inline() ||
      tolerance->source().end.line != tolerance->source().begin.line) {
    return single_error(file, line_no,
                        "the tolerance of task '" + edit.task +
                            "' is not an inline table on one line; write it as "
                            "`tolerance = { ... }` so that calibrate can set its bounds");
  }
  const std::size_t at = static_cast<std::size_t>(line_no) - 1;
  auto line = set_bounds(lines[at].text, *table, edit);
  if (!line) {
    return single_error(file, line_no,
                        "cannot find the braces of the tolerance of task '" + edit.task + "'");
  }
  // The nearest "# Calibrated" line in the comment block right above goes,
  // with what follows it down to the tolerance line.
  r.first = at;
  for (std::size_t i = at; i > 0 && is_comment(lines[i - 1]); --i) {
    if (trimmed(lines[i - 1].text).starts_with(kCalibratedMark)) {
      r.first = i - 1;
      break;
    }
  }
  r.last = at + 1;
  r.lines = comment_lines(edit.comment, indent_of(lines[at].text));
  r.lines.push_back(*line);
  return r;
}

// New lines take the file's line ends; a last line without one gets one
// before lines are added after it, and the file keeps ending as it did.
void apply(std::vector<Line>& lines, const Replacement& r, const std::string& eol) {
  std::vector<Line> added;
  for (const std::string& text : r.lines) added.push_back({text, eol});
  if (r.last > r.first) {
    added.back().eol = lines[r.last - 1].eol;
  } else if (r.first == lines.size() && !lines.empty() && lines.back().eol.empty()) {
    lines.back().eol = eol;
    added.back().eol = "";
  }
  lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(r.first),
              lines.begin() + static_cast<std::ptrdiff_t>(r.last));
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(r.first), added.begin(), added.end());
}

bool unchanged(const std::vector<Line>& lines, const Replacement& r) {
  if (r.last - r.first != r.lines.size()) return false;
  for (std::size_t i = 0; i < r.lines.size(); ++i) {
    if (lines[r.first + i].text != r.lines[i]) return false;
  }
  return true;
}

Result<toml::table> parse(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    Diagnostics d;
    d.error(file, static_cast<int>(e.source().begin.line), std::string(e.description()),
            static_cast<int>(e.source().begin.column));
    return d;
  }
}

// A check of the edit itself: the new text parses and each task reads back
// the bounds it was given.
Diagnostics check_read_back(const std::string& text, const std::string& file,
                            const std::vector<ToleranceEdit>& edits) {
  auto root = parse(text, file);
  if (!root) return root.diagnostics();
  Diagnostics d;
  for (const ToleranceEdit& e : edits) {
    const toml::table* task = find_task(*root, e.task);
    const toml::table* t = task ? task->get_as<toml::table>("tolerance") : nullptr;
    auto bound = [&](const char* key) {
      const toml::node* n = t ? t->get(key) : nullptr;
      return n ? n->value<double>() : std::nullopt;
    };
    if (bound("max_error_share") != e.max_error_share ||
        bound("max_mean_error") != e.max_mean_error) {
      d.error(file, task ? static_cast<int>(task->source().begin.line) : 0,
              "the rewritten tolerance of task '" + e.task + "' does not read back as written");
    }
  }
  return d;
}

fs::path spec_file_of(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) || path.extension() != ".toml" ? path / "sheet.toml" : path;
}

}  // namespace

std::string toml_float(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
  std::string out = ec == std::errc() ? std::string(buf, end) : std::to_string(value);
  // Without a point TOML reads an integer, which a bound must not be.
  if (out.find('.') == std::string::npos) out += ".0";
  return out;
}

Result<ToleranceRewrite> edit_tolerances(const std::string& text, const std::string& display_path,
                                         const std::vector<ToleranceEdit>& edits) {
  auto root = parse(text, display_path);
  if (!root) return root.diagnostics();
  std::vector<Line> lines = split_lines(text);
  Diagnostics diagnostics;
  std::vector<Replacement> replacements;
  for (const ToleranceEdit& edit : edits) {
    // Two edits of one task would overlap.
    if (std::count_if(edits.begin(), edits.end(),
                      [&](const ToleranceEdit& e) { return e.task == edit.task; }) > 1) {
      diagnostics.error(display_path, 0, "task '" + edit.task + "' is edited twice");
      continue;
    }
    const toml::table* task = find_task(*root, edit.task);
    if (!task) {
      diagnostics.error(display_path, 0, "no [[task]] with id '" + edit.task + "' here");
      continue;
    }
    auto r = replacement_for(lines, *task, edit, display_path);
    if (!r) {
      diagnostics.append(r.diagnostics());
      continue;
    }
    replacements.push_back(std::move(*r));
  }
  if (diagnostics.has_errors()) return diagnostics;

  ToleranceRewrite out;
  for (const Replacement& r : replacements) {
    if (!unchanged(lines, r)) out.changed.push_back(r.task);
  }
  const std::string eol = !lines.empty() && lines.front().eol == "\r\n" ? "\r\n" : "\n";
  // From the bottom up, so that the line numbers above stay valid.
  std::sort(replacements.begin(), replacements.end(),
            [](const Replacement& a, const Replacement& b) { return a.first > b.first; });
  for (const Replacement& r : replacements) apply(lines, r, eol);
  out.text = join_lines(lines);
  Diagnostics check = check_read_back(out.text, display_path, edits);
  if (check.has_errors()) return check;
  return out;
}

Result<fs::path> task_file_of(const fs::path& path) {
  const fs::path file = spec_file_of(path);
  auto text = read_file(file);
  if (!text) return single_error(file.generic_string(), 0, "cannot read the sheet spec");
  auto root = parse(*text, file.generic_string());
  if (!root) return root.diagnostics();
  const toml::table* grading = root->get_as<toml::table>("grading");
  if (!grading) return file;
  const toml::value<std::string>* sheet = grading->get_as<std::string>("sheet");
  if (!sheet) {
    return single_error(file.generic_string(), static_cast<int>(grading->source().begin.line),
                        "the [grading] table names no public sheet ('sheet')");
  }
  return spec_file_of((file.parent_path() / sheet->get()).lexically_normal());
}

}  // namespace sg
