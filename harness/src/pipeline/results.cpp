// The results model: a task's points and verdict from its scenes, and a
// check's totals.
#include "shadergrade/pipeline.hpp"

namespace sg {

double task_points(double max_points, int scenes_passed, int scenes_total) {
  if (scenes_total <= 0) return 0.0;
  return max_points * scenes_passed / scenes_total;
}

Verdict task_verdict(int scenes_passed, int scenes_total, bool any_scene_error) {
  if (any_scene_error && scenes_passed == 0) return Verdict::error;
  return scenes_total > 0 && scenes_passed == scenes_total ? Verdict::pass : Verdict::fail;
}

int TaskResult::scenes_passed() const {
  int n = 0;
  for (const auto& s : scenes) n += s.passed ? 1 : 0;
  return n;
}

bool CheckResult::setup_failed() const {
  if (diagnostics.has_errors()) return true;
  for (const auto& t : tasks)
    if (t.reference_missing) return true;
  return false;
}

double CheckResult::score() const {
  double total = 0;
  for (const auto& t : tasks) total += t.points;
  return total;
}

double CheckResult::max_score() const {
  double total = 0;
  for (const auto& t : tasks) total += t.max_points;
  return total;
}

bool CheckResult::all_passed() const {
  if (diagnostics.has_errors() || tasks.empty()) return false;
  for (const auto& t : tasks)
    if (t.verdict != Verdict::pass) return false;
  return true;
}

}  // namespace sg
