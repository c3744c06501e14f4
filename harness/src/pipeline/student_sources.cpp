// The student's shaders of a task as the grader compiles them: found where
// the student put them, freed of what editors add, and each such habit
// said, priced or refused as the sheet's [submission] table says.
#include <algorithm>
#include <set>

#include "shadergrade/glsl.hpp"
#include "shadergrade/lang.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/submissions.hpp"
#include "shadergrade/task_files.hpp"
#include "shadergrade/text.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

// More complete sets than this are not validated: past two, a submission
// is a copy of a whole course tree, and the first ones by rank decide.
constexpr std::size_t kMaxValidatedPlaces = 4;

std::string place_name(const TaskFilePlace& place) {
  return place.relative.empty() ? std::string("./") : place.relative.generic_string() + "/";
}

std::string points_text(double points) {
  std::string s = std::to_string(points);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// One place's two files, read and normalised.
struct LoadedPlace {
  const TaskFilePlace* place = nullptr;
  std::optional<ShaderSource> vertex, fragment;
  EditorHabits vertex_habits, fragment_habits;
  Diagnostics errors;  // of reading the files
  bool validates = false;
};

LoadedPlace load_place(const TaskFilePlace& place, const fs::path& dir) {
  LoadedPlace loaded;
  loaded.place = &place;
  auto vertex = read_shader(place.vertex->path, ShaderStage::vertex, dir);
  auto fragment = read_shader(place.fragment->path, ShaderStage::fragment, dir);
  loaded.errors.append(vertex.diagnostics());
  loaded.errors.append(fragment.diagnostics());
  if (vertex) {
    loaded.vertex_habits = normalise_editor_habits(vertex->text);
    loaded.vertex = std::move(*vertex);
  }
  if (fragment) {
    loaded.fragment_habits = normalise_editor_habits(fragment->text);
    loaded.fragment = std::move(*fragment);
  }
  return loaded;
}

// Applies a [submission] rule to one habit found: `warning` is the message
// the student gets (with its file), `note` the tutor's short line.
class HabitJudge {
 public:
  HabitJudge(const TaskSpec& task, TaskResult& result) : task_(task), result_(result) {}

  void judge(const HabitRule& rule, const std::string& habit, Diagnostic warning,
             std::string note) {
    switch (rule.policy) {
      case HabitPolicy::accept:
        return;
      case HabitPolicy::warn:
        result_.diagnostics.add(std::move(warning));
        break;
      case HabitPolicy::deduct: {
        const std::string file = warning.file;
        result_.diagnostics.add(std::move(warning));
        // Once per habit and task: a BOM in both files is one habit.
        if (deducted_.insert(habit).second) {
          result_.deducted += rule.deduction;
          result_.diagnostics.add(lang::message(Severity::warning, file, 0, "submission.deducted",
                                                {{"points", points_text(rule.deduction)},
                                                 {"max", points_text(task_.points)},
                                                 {"task", task_.id}}));
        }
        note += " (-" + points_text(rule.deduction) + ")";
        break;
      }
      case HabitPolicy::refuse: {
        // Said in place of the warning, whose "it is graded" would not hold;
        // the habit's own slots (the names, the folder) word what and fix.
        lang::Slots slots = warning.slots;
        slots.emplace_back("task", task_.id);
        slots.emplace_back("@what", "submission.what_" + habit);
        slots.emplace_back("@fix", "submission.fix_" + habit);
        result_.diagnostics.add(lang::message(Severity::error, warning.file, warning.line,
                                              "submission.refused", std::move(slots)));
        note += " (refused)";
        refused_ = true;
        break;
      }
    }
    result_.submission_notes.push_back(std::move(note));
  }

  bool refused() const { return refused_; }

 private:
  const TaskSpec& task_;
  TaskResult& result_;
  std::set<std::string> deducted_;
  bool refused_ = false;
};

void judge_file(HabitJudge& judge, const SubmissionRules& rules, const ShaderSource& source,
                const FoundShader& found, const std::string& wanted, const EditorHabits& habits) {
  const std::string name = found.path.filename().string();
  if (found.match != NameMatch::exact) {
    judge.judge(rules.file_name, "file_name",
                lang::message(Severity::warning, source.path, 0, "files.renamed",
                              {{"found", name}, {"expected", wanted}}),
                name + " for " + wanted);
  }
  if (habits.bom) {
    judge.judge(rules.bom, "bom", lang::message(Severity::warning, source.path, 1, "files.bom"),
                "BOM in " + name);
  }
  if (habits.any_line_endings()) {
    const bool windows = habits.crlf >= habits.lone_cr;
    judge.judge(
        rules.line_endings, "line_endings",
        lang::message(Severity::warning, source.path, 0, windows ? "files.crlf" : "files.lone_cr",
                      {{"lines", std::to_string(windows ? habits.crlf : habits.lone_cr)}}),
        std::string(windows ? "CRLF" : "CR") + " in " + name);
  }
}

bool is_file_of(const SkippedEntry& entry, const TaskSpec& task) {
  const std::string name = fs::path(entry.path).filename().string();
  return match_task_file(name, fs::path(task.vertex_file).filename().string()) ||
         match_task_file(name, fs::path(task.fragment_file).filename().string());
}

Diagnostic skipped_entry_message(Severity severity, const std::string& file,
                                 const SkippedEntry& entry, const std::string& key) {
  return lang::message(
      severity, file, 0, key,
      {{"entry", entry.path}, {"@reason", "archive." + entry.reason}, {"detail", entry.detail}});
}

}  // namespace

void Grader::tell_skipped_entries(const fs::path& dir, CheckResult& result) const {
  for (const SkippedEntry& entry : read_skipped_entries(dir)) {
    const bool of_a_task = std::any_of(sheet_.tasks.begin(), sheet_.tasks.end(),
                                       [&](const TaskSpec& t) { return is_file_of(entry, t); });
    // The task it is a file of says so itself, as an error.
    if (of_a_task) continue;
    result.diagnostics.add(
        skipped_entry_message(Severity::warning, display_path(dir), entry, "archive.skipped"));
  }
}

std::optional<Grader::StudentSources> Grader::student_sources(const TaskSpec& task,
                                                              const fs::path& dir,
                                                              TaskResult& result) const {
  // An archive entry left out of the folder that is, or would have
  // replaced, one of the task's files: grading what is there instead would
  // grade what the student did not mean.
  bool skipped = false;
  for (const SkippedEntry& entry : read_skipped_entries(dir)) {
    if (!is_file_of(entry, task)) continue;
    result.diagnostics.add(
        skipped_entry_message(Severity::error, display_path(dir), entry, "files.skipped_entry"));
    result.submission_notes.push_back(entry.path + " not unpacked (" + entry.reason + ")");
    skipped = true;
  }
  if (skipped) return std::nullopt;

  const std::vector<TaskFilePlace> places =
      find_task_files(dir, task.vertex_file, task.fragment_file, sheet_.id);
  std::vector<const TaskFilePlace*> complete;
  for (const TaskFilePlace& p : places) {
    if (p.complete()) complete.push_back(&p);
  }
  if (complete.empty()) {
    // As the sheet names them, so the error says which file the task needs;
    // a half found elsewhere is named too, since "not found" alone would
    // puzzle a student who sees the file in their folder.
    for (const auto& [file, stage] : {std::pair{task.vertex_file, ShaderStage::vertex},
                                      std::pair{task.fragment_file, ShaderStage::fragment}}) {
      const TaskFilePlace* half = nullptr;
      for (const TaskFilePlace& p : places) {
        if ((stage == ShaderStage::vertex ? p.vertex : p.fragment).has_value()) {
          half = &p;
          break;
        }
      }
      if (half == nullptr) {
        result.diagnostics.append(read_shader(dir / file, stage, dir).diagnostics());
        continue;
      }
      // At the top, where the sheet wants it, it needs no word: the other
      // file's "not found" says what is missing.
      if (half->relative.empty()) continue;
      const FoundShader& found = *(stage == ShaderStage::vertex ? half->vertex : half->fragment);
      const std::string missing =
          stage == ShaderStage::vertex ? task.fragment_file : task.vertex_file;
      result.diagnostics.add(lang::message(Severity::error, display_path(found.path), 0,
                                           "files.incomplete",
                                           {{"found", found.path.filename().string()},
                                            {"missing", missing},
                                            {"folder", place_name(*half)}}));
    }
    if (!result.diagnostics.has_errors()) {
      result.diagnostics.add(
          lang::message(Severity::error, display_path(dir), 0, "files.not_found",
                        {{"vertex", task.vertex_file}, {"fragment", task.fragment_file}}));
    }
    return std::nullopt;
  }

  std::vector<LoadedPlace> loaded;
  for (std::size_t i = 0; i < complete.size() && i < kMaxValidatedPlaces; ++i) {
    loaded.push_back(load_place(*complete[i], dir));
  }
  // The set graded: the first by rank that passes validation, else the
  // first that reads; only a choice between places costs a validation.
  std::size_t chosen = 0;
  std::vector<std::size_t> validating;
  if (loaded.size() > 1) {
    for (std::size_t i = 0; i < loaded.size(); ++i) {
      LoadedPlace& l = loaded[i];
      l.validates =
          l.vertex && l.fragment &&
          validate_program(*l.vertex, *l.fragment, sheet_.interface, sheet_.validation).ok();
      if (l.validates) validating.push_back(i);
    }
    if (!validating.empty()) {
      chosen = validating.front();
    } else {
      for (std::size_t i = 0; i < loaded.size(); ++i) {
        if (loaded[i].vertex && loaded[i].fragment) {
          chosen = i;
          break;
        }
      }
    }
  }
  LoadedPlace& use = loaded[chosen];
  result.diagnostics.append(use.errors);
  if (!use.vertex || !use.fragment) return std::nullopt;

  if (loaded.size() > 1) {
    std::vector<std::string> names;
    for (const TaskFilePlace* p : complete) names.push_back('"' + place_name(*p) + '"');
    const std::string graded = place_name(*use.place);
    const bool same = std::all_of(loaded.begin(), loaded.end(),
                                  [&](const LoadedPlace& l) {
                                    return l.vertex && l.fragment &&
                                           l.vertex->text == use.vertex->text &&
                                           l.fragment->text == use.fragment->text;
                                  }) &&
                      loaded.size() == complete.size();
    const char* key = same                     ? "files.places_same"
                      : validating.size() > 1  ? "files.places_all_compile"
                      : validating.size() == 1 ? "files.places_one_compiles"
                                               : "files.places_none_compile";
    result.diagnostics.add(
        lang::message(Severity::warning, use.vertex->path, 0, key,
                      {{"task", task.id}, {"places", join_names(names)}, {"graded", graded}}));
    std::string note = join_names(names) + ": " + graded + " graded";
    if (same) {
      note += ", the same files";
    } else if (validating.size() > 1) {
      note += ", all compile: student asked which is meant";
    } else if (validating.size() == 1) {
      note += ", the others do not compile";
    } else {
      note += ", none compiles";
    }
    result.submission_notes.push_back(std::move(note));
  }

  HabitJudge judge(task, result);
  if (!use.place->relative.empty()) {
    judge.judge(sheet_.submission.folder, "folder",
                lang::message(Severity::warning, use.vertex->path, 0, "files.in_folder",
                              {{"folder", place_name(*use.place)}}),
                "in " + place_name(*use.place));
  }
  judge_file(judge, sheet_.submission, *use.vertex, *use.place->vertex,
             fs::path(task.vertex_file).filename().string(), use.vertex_habits);
  judge_file(judge, sheet_.submission, *use.fragment, *use.place->fragment,
             fs::path(task.fragment_file).filename().string(), use.fragment_habits);
  if (judge.refused()) return std::nullopt;
  return StudentSources{std::move(*use.vertex), std::move(*use.fragment), use.place->folder};
}

}  // namespace sg
