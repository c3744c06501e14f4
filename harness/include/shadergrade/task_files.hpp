// Where a task's shaders are in a student's submission, and what the
// student's editor did to them. `check` and `grade` both find the files
// here (through Grader::run_task), so a student sees before uploading what
// the tutor's batch will grade.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sg {

// How far a file's name is from the one the sheet gives, best first.
enum class NameMatch {
  exact,        // byte for byte
  other_case,   // "Phong.frag" for "phong.frag"
  txt_suffix,   // "phong.frag.txt": an editor or a mail client added ".txt"
  alternative,  // "phong.fs", "phong.fsh", "phong.frag.glsl" (any case, with or without .txt)
};

// How `file_name` (a name, no folder) matches `wanted` (the sheet's name of
// a task's file), or nothing when it does not. The alternatives are those of
// the common tools: .vs/.vsh/.vert.glsl for .vert, .fs/.fsh/.frag.glsl for
// .frag.
std::optional<NameMatch> match_task_file(const std::string& file_name, const std::string& wanted);

// One file found for a stage.
struct FoundShader {
  std::filesystem::path path;  // the file, below the submission's folder
  NameMatch match = NameMatch::exact;
};

// A folder of the submission that holds files of a task.
struct TaskFilePlace {
  std::filesystem::path folder;    // the folder itself
  std::filesystem::path relative;  // the folder below the submission's top ("" for the top)
  std::optional<FoundShader> vertex;
  std::optional<FoundShader> fragment;
  bool complete() const { return vertex.has_value() && fragment.has_value(); }
  // The folder is `student/<sheet id>` or `<sheet id>`: the layout of the
  // course's repository, which a student who zips the whole checkout sends.
  bool sheet_folder = false;
};

// Bounds on the search, so that an uploaded home folder costs little.
struct TaskFileSearch {
  int max_depth = 6;                // folders below the top
  std::size_t max_entries = 20000;  // entries looked at in all
};

// Every folder of `dir` (the top and below, at most `limits.max_depth`
// deep) that holds a file matching the task's vertex or fragment file name
// (match_task_file; in each folder the best match of each stage, ties by
// name). Hidden entries, macOS's __MACOSX tree and links to folders are not
// entered. The complete places (both stages) come first, ordered by how
// well their names match (an exact match always wins), then the sheet's
// own folder layout (TaskFilePlace::sheet_folder), then depth, then path;
// the incomplete ones follow in the same order. When the top holds both
// files under their exact names, that is the one place returned and no
// folder is walked.
std::vector<TaskFilePlace> find_task_files(const std::filesystem::path& dir,
                                           const std::string& vertex_file,
                                           const std::string& fragment_file,
                                           const std::string& sheet_id,
                                           const TaskFileSearch& limits = {});

// What an editor put into a shader's text that GLSL does not need.
struct EditorHabits {
  bool bom = false;  // a UTF-8 byte-order mark at the start
  int crlf = 0;      // lines ended by CR LF (Windows)
  int lone_cr = 0;   // lines ended by CR alone (old Mac OS)
  bool any_line_endings() const { return crlf > 0 || lone_cr > 0; }
};

// Removes a leading UTF-8 byte-order mark and turns CR LF and lone CR into
// LF, in place, and says which it found. Every line keeps its number (a CR
// ends a line, as GLSL and every editor count), so messages about the
// result name the lines the student sees.
EditorHabits normalise_editor_habits(std::string& text);

}  // namespace sg
