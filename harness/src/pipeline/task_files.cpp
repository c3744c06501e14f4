#include "shadergrade/task_files.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <string_view>
#include <tuple>

namespace sg {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The other names a tool gives a file of this extension.
std::vector<std::string_view> alternatives_of(std::string_view extension) {
  if (extension == ".vert") return {".vs", ".vsh", ".vert.glsl"};
  if (extension == ".frag") return {".fs", ".fsh", ".frag.glsl"};
  return {};
}

bool skipped_folder(const std::string& name) {
  return name.empty() || name[0] == '.' || name == "__MACOSX";
}

int rank(const TaskFilePlace& p) {
  return (p.vertex ? static_cast<int>(p.vertex->match) : 9) +
         (p.fragment ? static_cast<int>(p.fragment->match) : 9);
}

int depth(const fs::path& relative) {
  return static_cast<int>(std::distance(relative.begin(), relative.end()));
}

bool is_sheet_folder(const fs::path& relative, const std::string& sheet_id) {
  if (sheet_id.empty() || relative.empty()) return false;
  const std::string last = relative.filename().string();
  if (lower(last) != lower(sheet_id)) return false;
  const fs::path parent = relative.parent_path();
  return parent.empty() || lower(parent.filename().string()) == "student";
}

// Keeps the better of two matches for a stage: the closer name, then the
// first by name, so that every machine picks the same file.
void keep_best(std::optional<FoundShader>& slot, const fs::path& path, NameMatch match) {
  if (!slot || match < slot->match ||
      (match == slot->match && path.filename() < slot->path.filename())) {
    slot = FoundShader{path, match};
  }
}

}  // namespace

std::optional<NameMatch> match_task_file(const std::string& file_name, const std::string& wanted) {
  if (file_name == wanted) return NameMatch::exact;
  std::string name = lower(file_name);
  const std::string want = lower(wanted);
  if (name == want) return NameMatch::other_case;
  bool txt = false;
  if (name.size() > 4 && name.ends_with(".txt")) {
    name.resize(name.size() - 4);
    txt = true;
  }
  if (txt && name == want) return NameMatch::txt_suffix;
  const std::size_t dot = want.rfind('.');
  if (dot == std::string::npos || dot == 0) return std::nullopt;
  const std::string_view stem = std::string_view(want).substr(0, dot);
  for (std::string_view alternative : alternatives_of(std::string_view(want).substr(dot))) {
    if (name.size() == stem.size() + alternative.size() && name.starts_with(stem) &&
        name.ends_with(alternative)) {
      return NameMatch::alternative;
    }
  }
  return std::nullopt;
}

std::vector<TaskFilePlace> find_task_files(const fs::path& dir, const std::string& vertex_file,
                                           const std::string& fragment_file,
                                           const std::string& sheet_id,
                                           const TaskFileSearch& limits) {
  std::error_code ec;
  // The layout the sheet asks for needs no search: today's submissions, and
  // every reference and known mistake, cost two stat calls.
  if (fs::exists(fs::symlink_status(dir / vertex_file, ec)) &&
      fs::exists(fs::symlink_status(dir / fragment_file, ec))) {
    TaskFilePlace top;
    top.folder = dir;
    top.vertex = FoundShader{dir / vertex_file, NameMatch::exact};
    top.fragment = FoundShader{dir / fragment_file, NameMatch::exact};
    return {top};
  }
  // A sheet that names its files with folders ("task1/x.vert") is matched
  // by those names below the top only, as before.
  const bool plain_names = fs::path(vertex_file).filename() == fs::path(vertex_file) &&
                           fs::path(fragment_file).filename() == fs::path(fragment_file);

  std::map<fs::path, TaskFilePlace> places;  // by folder below the top
  auto place_of = [&](const fs::path& relative) -> TaskFilePlace& {
    TaskFilePlace& p = places[relative];
    p.folder = relative.empty() ? dir : dir / relative;
    p.relative = relative;
    p.sheet_folder = is_sheet_folder(relative, sheet_id);
    return p;
  };
  auto consider = [&](const fs::path& path, const fs::path& relative_folder) {
    const std::string name = path.filename().string();
    if (auto m = match_task_file(name, fs::path(vertex_file).filename().string())) {
      keep_best(place_of(relative_folder).vertex, path, *m);
    } else if (auto f = match_task_file(name, fs::path(fragment_file).filename().string())) {
      keep_best(place_of(relative_folder).fragment, path, *f);
    }
  };

  if (!plain_names) {
    for (const auto& [file, is_vertex] : {std::pair{vertex_file, true}, {fragment_file, false}}) {
      if (!fs::exists(fs::symlink_status(dir / file, ec))) continue;
      TaskFilePlace& p = place_of({});
      (is_vertex ? p.vertex : p.fragment) = FoundShader{dir / file, NameMatch::exact};
    }
  } else {
    std::size_t seen = 0;
    fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (++seen > limits.max_entries) break;
      const std::string name = it->path().filename().string();
      std::error_code type_ec;
      // symlink_status: a link to a folder is not entered (it may lead out
      // of the submission, or round in a circle); a link to a file is
      // found, and read_shader refuses it if it leads outside.
      const fs::file_type type = it->symlink_status(type_ec).type();
      if (type == fs::file_type::directory) {
        if (skipped_folder(name) || it.depth() + 1 > limits.max_depth) {
          it.disable_recursion_pending();
        }
        continue;
      }
      if (name.empty() || name[0] == '.') continue;
      fs::path relative = it->path().parent_path().lexically_relative(dir);
      if (relative == ".") relative.clear();
      consider(it->path(), relative);
    }
  }

  std::vector<TaskFilePlace> out;
  for (auto& [relative, place] : places) out.push_back(std::move(place));
  std::sort(out.begin(), out.end(), [](const TaskFilePlace& a, const TaskFilePlace& b) {
    return std::make_tuple(!a.complete(), rank(a), !a.sheet_folder, depth(a.relative),
                           a.relative.generic_string()) <
           std::make_tuple(!b.complete(), rank(b), !b.sheet_folder, depth(b.relative),
                           b.relative.generic_string());
  });
  return out;
}

EditorHabits normalise_editor_habits(std::string& text) {
  EditorHabits habits;
  std::size_t from = 0;
  if (text.starts_with("\xEF\xBB\xBF")) {
    habits.bom = true;
    from = 3;
  }
  if (!habits.bom && text.find('\r') == std::string::npos) return habits;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = from; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 < text.size() && text[i + 1] == '\n') {
      ++habits.crlf;  // the LF that follows is copied next
    } else {
      ++habits.lone_cr;
      out += '\n';
    }
  }
  text = std::move(out);
  return habits;
}

}  // namespace sg
