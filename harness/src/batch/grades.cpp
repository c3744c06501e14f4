#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "shadergrade/batch.hpp"
#include "shadergrade/files.hpp"

namespace sg {

namespace fs = std::filesystem;

double StudentGrade::total() const {
  double sum = 0;
  for (const auto& t : tasks) sum += t.points;
  return sum;
}

nlohmann::json to_json(const StudentGrade& grade) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& t : grade.tasks) {
    tasks.push_back({{"task", t.task},
                     {"verdict", verdict_name(t.verdict)},
                     {"points", t.points},
                     {"max_points", t.max_points},
                     {"failing_scenes", t.failing_scenes},
                     {"mistakes", t.mistakes},
                     {"submission", t.submission},
                     {"message", t.message}});
  }
  return {{"id", grade.id},
          {"source", grade.source},
          {"content_hash", grade.content_hash},
          {"problem", grade.problem},
          {"seconds", grade.seconds},
          {"max_rss_kb", grade.max_rss_kb},
          {"tasks", tasks}};
}

StudentGrade student_grade_from_json(const nlohmann::json& j) {
  StudentGrade g;
  g.id = j.value("id", std::string());
  g.source = j.value("source", std::string());
  g.content_hash = j.value("content_hash", std::string());
  g.problem = j.value("problem", std::string());
  g.seconds = j.value("seconds", 0.0);
  g.max_rss_kb = j.value("max_rss_kb", 0L);
  if (j.contains("tasks") && j["tasks"].is_array()) {
    for (const auto& t : j["tasks"]) {
      TaskGrade task;
      task.task = t.value("task", std::string());
      task.verdict =
          verdict_from_name(t.value("verdict", std::string())).value_or(Verdict::error);
      task.points = t.value("points", 0.0);
      task.max_points = t.value("max_points", 0.0);
      task.failing_scenes = t.value("failing_scenes", std::vector<std::string>());
      task.mistakes = t.value("mistakes", std::vector<std::string>());
      task.message = t.value("message", std::string());
      task.submission = t.value("submission", std::vector<std::string>());
      g.tasks.push_back(std::move(task));
    }
  }
  return g;
}

std::vector<TaskGrade> task_grades_from_check(const nlohmann::json& check) {
  std::vector<TaskGrade> out;
  const auto grades = protocol::grades_from_json(check);
  if (!grades) return out;
  for (const protocol::GradedTask& t : grades->tasks) {
    TaskGrade task;
    task.task = t.id;
    task.verdict = t.verdict;
    task.points = t.points;
    task.max_points = t.max_points;
    task.submission = t.submission;
    std::set<std::string> mistakes;
    for (const protocol::GradedScene& s : t.scenes) {
      if (s.rendered && !s.passed) task.failing_scenes.push_back(s.id);
      if (!s.mistake.empty() && mistakes.insert(s.mistake).second) {
        task.mistakes.push_back(s.mistake);
      }
    }
    for (const std::string& m : t.messages) {
      if (!task.message.empty()) task.message += "\n";
      task.message += m;
    }
    out.push_back(std::move(task));
  }
  return out;
}

Journal::Journal(fs::path file, std::string sheet_key)
    : file_(std::move(file)), sheet_key_(std::move(sheet_key)) {}

void Journal::load() {
  entries_.clear();
  std::ifstream in(file_);
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    // A line cut short by a kill, or one from another sheet version, is not a result.
    if (j.is_discarded() || !j.is_object() || j.value("sheet", std::string()) != sheet_key_) {
      continue;
    }
    entries_.push_back(student_grade_from_json(j["grade"]));
  }
}

const StudentGrade* Journal::find(const std::string& id, const std::string& content_hash) const {
  // The newest entry wins: a submission graded again appends a fresh line.
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    if (it->id == id && it->content_hash == content_hash) return &*it;
  }
  return nullptr;
}

std::vector<StudentGrade> Journal::latest() const {
  std::map<std::string, const StudentGrade*> newest;
  for (const auto& e : entries_) newest[e.id] = &e;
  std::vector<StudentGrade> out;
  for (const auto& [id, grade] : newest) out.push_back(*grade);
  return out;
}

Diagnostics Journal::append(const StudentGrade& grade) {
  Diagnostics d;
  const std::string line =
      nlohmann::json({{"sheet", sheet_key_}, {"grade", to_json(grade)}}).dump() + "\n";
  // One write of a whole line with O_APPEND semantics; flushed before the
  // next submission starts, so a kill loses only what was in flight.
  std::FILE* f = std::fopen(file_.c_str(), "ab");
  if (!f || std::fwrite(line.data(), 1, line.size(), f) != line.size() || std::fflush(f) != 0) {
    d.error(file_.generic_string(), 0, "cannot append to the journal");
  }
  if (f) std::fclose(f);
  entries_.push_back(grade);
  return d;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r;") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::vector<const StudentGrade*> sorted(const std::vector<StudentGrade>& grades) {
  std::vector<const StudentGrade*> out;
  for (const auto& g : grades) out.push_back(&g);
  std::sort(out.begin(), out.end(),
            [](const StudentGrade* a, const StudentGrade* b) { return a->id < b->id; });
  return out;
}

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : separator) + i;
  return out;
}

}  // namespace

std::string gradebook_csv(const std::vector<StudentGrade>& grades,
                          const std::vector<std::string>& task_ids, const std::string& id_column) {
  std::string out = csv_field(id_column);
  for (const auto& t : task_ids) out += "," + csv_field(t);
  out += ",total\n";
  for (const StudentGrade* g : sorted(grades)) {
    out += csv_field(g->id);
    for (const auto& id : task_ids) {
      double points = 0;
      for (const auto& t : g->tasks)
        if (t.task == id) points = t.points;
      out += "," + number(points);
    }
    out += "," + number(g->total()) + "\n";
  }
  return out;
}

std::string task_details_csv(const std::vector<StudentGrade>& grades) {
  std::string out =
      "id,task,verdict,points,max_points,failing_scenes,mistakes,submission,message\n";
  for (const StudentGrade* g : sorted(grades)) {
    if (!g->problem.empty() && g->tasks.empty()) {
      out += csv_field(g->id) + ",,error,0,0,,,," + csv_field(g->problem) + "\n";
    }
    for (const auto& t : g->tasks) {
      out += csv_field(g->id) + "," + csv_field(t.task) + "," + verdict_name(t.verdict) + "," + number(t.points) +
             "," + number(t.max_points) + "," + csv_field(join(t.failing_scenes, " ")) + "," +
             csv_field(join(t.mistakes, " ")) + "," + csv_field(join(t.submission, "; ")) + "," +
             csv_field(t.message) + "\n";
    }
  }
  return out;
}

}  // namespace sg

namespace sg {

std::vector<StudentGrade> read_journal(const fs::path& file) {
  std::map<std::string, StudentGrade> newest;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("grade")) continue;
    StudentGrade g = student_grade_from_json(j["grade"]);
    newest[g.id] = std::move(g);
  }
  std::vector<StudentGrade> out;
  for (auto& [id, g] : newest) out.push_back(std::move(g));
  return out;
}

std::string grade_diff(const std::vector<StudentGrade>& before,
                       const std::vector<StudentGrade>& after) {
  std::map<std::string, const StudentGrade*> old_by_id;
  for (const auto& g : before) old_by_id[g.id] = &g;
  std::string out;
  int changed = 0;
  auto points = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return std::string(buf);
  };
  for (const StudentGrade* g : sorted(after)) {
    auto it = old_by_id.find(g->id);
    if (it == old_by_id.end()) {
      out += g->id + ": new, " + points(g->total()) + "\n";
      ++changed;
      continue;
    }
    const StudentGrade& old = *it->second;
    std::string why;
    for (const auto& t : g->tasks) {
      const TaskGrade* o = nullptr;
      for (const auto& ot : old.tasks)
        if (ot.task == t.task) o = &ot;
      if (o && o->points == t.points && o->verdict == t.verdict) continue;
      why += "  " + t.task + ": " + (o ? verdict_name(o->verdict) + std::string(" ") + points(o->points) : "absent") + " -> " +
             verdict_name(t.verdict) + " " + points(t.points);
      if (o) {
        std::vector<std::string> now_failing, now_passing;
        for (const auto& s : t.failing_scenes)
          if (std::find(o->failing_scenes.begin(), o->failing_scenes.end(), s) ==
              o->failing_scenes.end())
            now_failing.push_back(s);
        for (const auto& s : o->failing_scenes)
          if (std::find(t.failing_scenes.begin(), t.failing_scenes.end(), s) ==
              t.failing_scenes.end())
            now_passing.push_back(s);
        if (!now_failing.empty()) why += "; now failing " + join(now_failing, ", ");
        if (!now_passing.empty()) why += "; now passing " + join(now_passing, ", ");
      }
      why += "\n";
    }
    if (why.empty()) continue;
    ++changed;
    out += g->id + ": " + points(old.total()) + " -> " + points(g->total()) + "\n" + why;
  }
  for (const auto& g : before) {
    if (std::none_of(after.begin(), after.end(), [&](const auto& a) { return a.id == g.id; })) {
      out += g.id + ": no longer in the submissions (was " + points(g.total()) + ")\n";
      ++changed;
    }
  }
  return std::to_string(changed) + " students changed\n" + out;
}

}  // namespace sg
