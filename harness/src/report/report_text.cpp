#include "report_text.hpp"

#include <cmath>
#include <cstdio>

namespace sg::report_text {

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

std::string percent(double share) {
  if (share == 0) return "0%";
  if (share < 0.001) return format("%.3f%%", share * 100);
  if (share < 0.1) return format("%.2f%%", share * 100);
  return format("%.1f%%", share * 100);
}

std::string points(double p) { return format(p == std::floor(p) ? "%.0f" : "%.1f", p); }

std::string with_thousands(std::int64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string scene_key(const TaskResult& task, const SceneResult& scene) {
  return task.task_id + "/" + scene.scene_id;
}

std::string scene_statistics(const SceneResult& scene, const Tolerance& tolerance) {
  const Comparison& c = scene.comparison;
  return "mean FLIP " + format("%.4f", c.stats.mean) + " (limit " +
         format("%.3g", tolerance.max_mean_error) + "), differing " + percent(c.differing_share) +
         " (limit " + percent(tolerance.max_error_share) + "), weighted median " +
         format("%.4f", c.stats.weighted_median) + ", max " + format("%.3f", c.stats.max);
}

}  // namespace sg::report_text
