#include "shadergrade/protocol.hpp"

#include <array>
#include <type_traits>

namespace sg {

namespace {
constexpr std::array<Verdict, 6> kVerdicts = {Verdict::pass,    Verdict::fail,  Verdict::error,
                                              Verdict::timeout, Verdict::crash, Verdict::skipped};
constexpr std::string_view kTimeoutMarker = "timeout-task: ";
}  // namespace

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::error:
      return "error";
    case Verdict::timeout:
      return "timeout";
    case Verdict::crash:
      return "crash";
    case Verdict::skipped:
      return "skipped";
  }
  return "error";
}

std::optional<Verdict> verdict_from_name(std::string_view name) {
  for (Verdict v : kVerdicts)
    if (name == verdict_name(v)) return v;
  return std::nullopt;
}

namespace protocol {

std::string timeout_task_line(const std::string& task) {
  return std::string(kTimeoutMarker) + task + "\n";
}

std::optional<std::string> timed_out_task(std::string_view output) {
  const std::size_t at = output.rfind(kTimeoutMarker);
  if (at == std::string_view::npos) return std::nullopt;
  // The marker starts a line of its own.
  if (at > 0 && output[at - 1] != '\n') return std::nullopt;
  const std::size_t begin = at + kTimeoutMarker.size();
  const std::size_t end = output.find('\n', begin);
  std::string task(output.substr(begin, end == std::string_view::npos ? end : end - begin));
  if (task.empty()) return std::nullopt;
  return task;
}

bool reports_out_of_memory(std::string_view output) {
  return output.find("std::bad_alloc") != std::string_view::npos ||
         output.find("Cannot allocate memory") != std::string_view::npos ||
         output.find("out of memory") != std::string_view::npos;
}

nlohmann::json to_json(const GradesFile& grades) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const GradedTask& task : grades.tasks) {
    nlohmann::json scenes = nlohmann::json::array();
    for (const GradedScene& scene : task.scenes) {
      nlohmann::json s = {{"id", scene.id},
                          {"hidden", scene.hidden},
                          {"rendered", scene.rendered},
                          {"passed", scene.passed}};
      if (scene.rendered) {
        s["differing_share"] = scene.differing_share;
        s["mean_error"] = scene.mean_error;
      }
      if (!scene.mistake.empty()) s["mistake"] = scene.mistake;
      scenes.push_back(std::move(s));
    }
    tasks.push_back({{"id", task.id},
                     {"verdict", verdict_name(task.verdict)},
                     {"points", task.points},
                     {"max_points", task.max_points},
                     {"messages", task.messages},
                     {"submission", task.submission},
                     {"scenes", scenes}});
  }
  return {{"sheet", grades.sheet},       {"sheet_version", grades.sheet_version},
          {"renderer", grades.renderer}, {"backend", grades.backend},
          {"score", grades.score},       {"max_score", grades.max_score},
          {"messages", grades.messages}, {"tasks", tasks}};
}

namespace {

template <class T>
T field(const nlohmann::json& j, const char* key, T fallback) {
  if (!j.is_object() || !j.contains(key)) return fallback;
  const nlohmann::json& v = j[key];
  if constexpr (std::is_same_v<T, std::string>) {
    return v.is_string() ? v.get<std::string>() : fallback;
  } else if constexpr (std::is_same_v<T, bool>) {
    return v.is_boolean() ? v.get<bool>() : fallback;
  } else {
    return v.is_number() ? v.get<T>() : fallback;
  }
}

std::vector<std::string> strings(const nlohmann::json& j, const char* key) {
  std::vector<std::string> out;
  if (!j.is_object() || !j.contains(key) || !j[key].is_array()) return out;
  for (const auto& e : j[key])
    if (e.is_string()) out.push_back(e.get<std::string>());
  return out;
}

}  // namespace

std::optional<GradesFile> grades_from_json(const nlohmann::json& json) {
  if (!json.is_object() || !json.contains("tasks") || !json["tasks"].is_array()) {
    return std::nullopt;
  }
  GradesFile grades;
  grades.sheet = field(json, "sheet", std::string());
  grades.sheet_version = field(json, "sheet_version", std::string());
  grades.renderer = field(json, "renderer", std::string());
  if (json.contains("backend") && json["backend"].is_object()) grades.backend = json["backend"];
  grades.score = field(json, "score", 0.0);
  grades.max_score = field(json, "max_score", 0.0);
  grades.messages = strings(json, "messages");
  for (const auto& t : json["tasks"]) {
    GradedTask task;
    task.id = field(t, "id", std::string());
    task.verdict = verdict_from_name(field(t, "verdict", std::string())).value_or(Verdict::error);
    task.points = field(t, "points", 0.0);
    task.max_points = field(t, "max_points", 0.0);
    task.messages = strings(t, "messages");
    task.submission = strings(t, "submission");
    if (t.is_object() && t.contains("scenes") && t["scenes"].is_array()) {
      for (const auto& s : t["scenes"]) {
        GradedScene scene;
        scene.id = field(s, "id", std::string());
        scene.hidden = field(s, "hidden", false);
        scene.rendered = field(s, "rendered", false);
        scene.passed = field(s, "passed", false);
        scene.differing_share = field(s, "differing_share", 0.0);
        scene.mean_error = field(s, "mean_error", 0.0);
        scene.mistake = field(s, "mistake", std::string());
        task.scenes.push_back(std::move(scene));
      }
    }
    grades.tasks.push_back(std::move(task));
  }
  return grades;
}

}  // namespace protocol
}  // namespace sg
