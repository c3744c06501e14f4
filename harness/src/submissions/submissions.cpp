#include "shadergrade/submissions.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <string_view>

#include "shadergrade/files.hpp"
#include "shadergrade/text.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

struct ArchiveSuffix {
  std::string_view suffix;
  Submission::Kind kind;
};

// The archive extension `name` ends with, compared ignoring case since course
// systems and Windows users write ".ZIP" too.
std::optional<ArchiveSuffix> archive_suffix(std::string_view name) {
  static constexpr ArchiveSuffix kSuffixes[] = {{".tar.gz", Submission::Kind::tar_gz},
                                                {".tgz", Submission::Kind::tar_gz},
                                                {".zip", Submission::Kind::zip}};
  for (const ArchiveSuffix& candidate : kSuffixes) {
    if (name.size() < candidate.suffix.size()) continue;
    const std::string_view tail = name.substr(name.size() - candidate.suffix.size());
    if (std::equal(tail.begin(), tail.end(), candidate.suffix.begin(), [](char a, char b) {
          return std::tolower(static_cast<unsigned char>(a)) == b;
        })) {
      return candidate;
    }
  }
  return std::nullopt;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool allowed_in_id(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || is_digit(c) || c == '.' || c == '_' ||
         c == '@' || c == '-';
}

// Moodle's bulk download names every entry "<full name>_<participant
// number>_assignsubmission_<plugin>_[<file name>]"; the number is the one
// part that identifies the student for the whole course.
std::optional<std::string> moodle_participant(std::string_view name) {
  const std::size_t marker = name.find("_assignsubmission_");
  if (marker == std::string_view::npos) return std::nullopt;
  std::string_view before = name.substr(0, marker);
  const std::size_t underscore = before.rfind('_');
  if (underscore != std::string_view::npos) before.remove_prefix(underscore + 1);
  if (before.empty() || !std::all_of(before.begin(), before.end(), is_digit)) return std::nullopt;
  return std::string(before);
}

// "Lastname_Firstname_login[_rest]": the third field, when there is one.
std::optional<std::string> third_field(std::string_view name) {
  const std::size_t first = name.find('_');
  if (first == std::string_view::npos) return std::nullopt;
  const std::size_t second = name.find('_', first + 1);
  if (second == std::string_view::npos) return std::nullopt;
  const std::size_t end = name.find('_', second + 1);
  std::string_view field = name.substr(
      second + 1, end == std::string_view::npos ? std::string_view::npos : end - second - 1);
  if (field.empty()) return std::nullopt;
  return std::string(field);
}

// A stray file in the folder is the tutor's (notes, an export); a shader
// or an LMS upload of one file is a student's.
bool looks_like_single_file_submission(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (std::string_view ext : {".vert", ".frag", ".glsl", ".vs", ".fs", ".rar", ".7z"}) {
    if (lower.size() > ext.size() && lower.ends_with(ext)) return true;
  }
  return moodle_participant(name).has_value();
}

std::string safe_id(std::string_view raw) {
  std::string id;
  id.reserve(raw.size());
  bool in_multibyte = false;  // inside a UTF-8 sequence already written as '-'
  for (char c : raw) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      in_multibyte = false;
      id += allowed_in_id(c) ? c : '-';
    } else if (in_multibyte && byte < 0xC0) {
      continue;  // a continuation byte of the character just replaced
    } else {
      in_multibyte = true;
      id += '-';
    }
  }
  if (id.empty()) return "-";
  if (id[0] == '.') id[0] = '-';
  return id;
}

}  // namespace

Submission::Kind kind_of_name(const std::string& file_name) {
  const auto suffix = archive_suffix(file_name);
  return suffix ? suffix->kind : Submission::Kind::folder;
}

std::string submission_id(const std::string& entry_name) {
  std::string_view name(entry_name);
  if (const auto suffix = archive_suffix(name)) name.remove_suffix(suffix->suffix.size());
  if (auto number = moodle_participant(name)) return safe_id(*number);
  if (auto login = third_field(name)) return safe_id(*login);
  return safe_id(name);
}

Result<std::vector<Submission>> discover_submissions(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return single_error(dir.string(), 0, "no such submissions folder");
  if (!fs::is_directory(status)) return single_error(dir.string(), 0, "not a folder");

  Diagnostics diagnostics;
  std::vector<Submission> found;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const fs::path& path = it->path();
    const std::string name = path.filename().string();
    if (name.empty() || name[0] == '.') continue;
    // Follows symlinks: a tutor may link in a folder kept elsewhere.
    std::error_code entry_ec;
    const fs::file_status entry_status = it->status(entry_ec);
    Submission s{submission_id(name), path, Submission::Kind::folder, name};
    if (fs::is_directory(entry_status)) {
      found.push_back(std::move(s));
    } else if (const auto suffix = archive_suffix(name);
               suffix && fs::is_regular_file(entry_status)) {
      s.kind = suffix->kind;
      found.push_back(std::move(s));
    } else if (looks_like_single_file_submission(name)) {
      // A student who uploaded one shader rather than the folder: graded
      // (as unusable), so that they are in the gradebook with the reason.
      s.kind = Submission::Kind::single_file;
      found.push_back(std::move(s));
    } else {
      diagnostics.warning(path.string(), 0,
                          "not a submission: expected a folder, .zip, .tar.gz or .tgz");
    }
  }
  if (ec) {
    diagnostics.error(dir.string(), 0, "cannot list this folder: " + ec.message());
    return diagnostics;
  }

  // Ties (only possible when ids collide) are broken by name so that the
  // same entry keeps the id on every machine.
  std::sort(found.begin(), found.end(), [](const Submission& a, const Submission& b) {
    return a.id != b.id ? a.id < b.id : a.name < b.name;
  });
  // Entries that share an id would overwrite each other's results; each is
  // graded under an id of its own and the tutor told which is which.
  std::set<std::string> taken;
  for (const Submission& s : found) taken.insert(s.id);
  for (std::size_t i = 0; i < found.size();) {
    std::size_t j = i + 1;
    while (j < found.size() && found[j].id == found[i].id) ++j;
    if (j - i > 1) {
      std::vector<std::string> names, renamed;
      for (std::size_t k = i; k < j; ++k) names.push_back('"' + found[k].name + '"');
      for (std::size_t k = i + 1, n = 2; k < j; ++k) {
        std::string id;
        do {
          id = found[i].id + "-" + std::to_string(n++);
        } while (taken.count(id) > 0);
        taken.insert(id);
        renamed.push_back('"' + found[k].name + "\" as \"" + id + '"');
        found[k].id = id;
      }
      diagnostics.warning(found[i].source.string(), 0,
                          join_names(names) + (names.size() == 2 ? " both" : " all") +
                              " have the submission id \"" + found[i].id + "\"; each is graded, " +
                              join_names(renamed) +
                              ": decide which one counts and remove the others");
    }
    i = j;
  }
  std::sort(found.begin(), found.end(),
            [](const Submission& a, const Submission& b) { return a.id < b.id; });
  if (diagnostics.has_errors()) return diagnostics;
  return {std::move(found), std::move(diagnostics)};
}

namespace {

std::string printable(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  }
  return s;
}

}  // namespace

Diagnostics write_skipped_entries(const fs::path& folder,
                                  const std::vector<SkippedEntry>& entries) {
  if (entries.empty()) return {};
  std::string text;
  for (const SkippedEntry& e : entries) {
    text += printable(e.reason) + '\t' + printable(e.detail) + '\t' + printable(e.path) + '\n';
  }
  return write_file_atomically(folder / kSkippedEntriesFile, {text});
}

std::vector<SkippedEntry> read_skipped_entries(const fs::path& folder) {
  std::vector<SkippedEntry> out;
  const std::optional<std::string> text = read_file(folder / kSkippedEntriesFile);
  if (!text) return out;
  std::size_t start = 0;
  while (start < text->size()) {
    std::size_t end = text->find('\n', start);
    if (end == std::string::npos) end = text->size();
    const std::string_view line = std::string_view(*text).substr(start, end - start);
    start = end + 1;
    const std::size_t a = line.find('\t');
    const std::size_t b = a == std::string_view::npos ? a : line.find('\t', a + 1);
    if (b == std::string_view::npos) continue;
    out.push_back({std::string(line.substr(b + 1)), std::string(line.substr(0, a)),
                   std::string(line.substr(a + 1, b - a - 1))});
  }
  return out;
}

std::string submission_content_hash(const fs::path& folder) {
  std::vector<std::pair<std::string, fs::path>> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code type_ec;
    // symlink_status: a link is neither hashed nor followed.
    if (it->symlink_status(type_ec).type() != fs::file_type::regular) continue;
    files.emplace_back(it->path().lexically_relative(folder).generic_string(), it->path());
  }
  const bool incomplete = static_cast<bool>(ec);
  std::sort(files.begin(), files.end());

  // Each file is framed by its path and size, so that moving bytes from one
  // file to the next, or renaming one, changes the hash.
  std::uint64_t hash = 0;
  for (const auto& [relative, path] : files) {
    const std::optional<std::string> bytes = read_file(path);
    std::string frame = relative;
    frame += '\0';
    frame += bytes ? std::to_string(bytes->size()) : std::string("unreadable");
    frame += '\0';
    hash = content_hash(frame, hash);
    if (bytes) hash = content_hash(*bytes, hash);
  }
  if (incomplete) hash = content_hash(std::string_view("\0incomplete listing", 19), hash);
  return hex64(hash);
}

}  // namespace sg
