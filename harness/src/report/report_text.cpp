#include "report_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "shadergrade/files.hpp"
#include "shadergrade/text.hpp"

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

const lang::Catalogue& report_words(std::string_view language) { return lang::catalogue(language); }

std::string points(double p) { return format(p == std::floor(p) ? "%.0f" : "%.1f", p); }

double rounded_points(double p) { return std::round(p * 100) / 100; }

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

std::string not_rendered_reason(const SceneResult& scene, std::string_view language) {
  if (scene.diagnostics.empty()) return report_words(language)("scene.see_messages");
  std::string out;
  for (const auto& d : scene.diagnostics) {
    out += (out.empty() ? "" : "; ") + lang::in_language(d, language).message;
  }
  return out;
}

const std::string& mistake_title(const MistakeMatch& mistake, std::string_view language) {
  return in_language(mistake.title, mistake.title_translations, language);
}

const std::string& mistake_hint(const MistakeMatch& mistake, std::string_view language) {
  return in_language(mistake.hint, mistake.hint_translations, language);
}

const std::string& task_title(const TaskResult& task, const SheetSpec& sheet,
                              std::string_view language) {
  const TaskSpec* spec = sheet.find_task(task.task_id);
  return spec ? in_language(task.title, spec->title_translations, language) : task.title;
}

const std::string& scene_description(const SceneResult& scene, std::string_view language) {
  return in_language(scene.description, scene.description_translations, language);
}

std::string scene_statistics(const SceneResult& scene, const Tolerance& tolerance,
                             std::string_view language) {
  const Comparison& c = scene.comparison;
  return report_words(language)(
      "scene.statistics", {{"mean", format("%.4f", c.stats.mean)},
                           {"mean_limit", format("%.3g", tolerance.max_mean_error)},
                           {"share", percent(c.differing_share)},
                           {"share_limit", percent(tolerance.max_error_share)},
                           {"median", format("%.4f", c.stats.weighted_median)},
                           {"max", format("%.3f", c.stats.max)}});
}

std::string verdict_label(Verdict verdict, std::string_view language, bool capitals) {
  // Each language writes its capitals itself: toupper leaves an "ü".
  return report_words(language)(std::string(capitals ? "verdict_caps." : "verdict.") +
                                               verdict_name(verdict));
}

Tolerance task_tolerance(const SheetSpec& sheet, const TaskResult& task) {
  const TaskSpec* spec = sheet.find_task(task.task_id);
  return spec ? spec->tolerance : Tolerance{};
}

namespace {

bool is_selected(const SceneResult& scene, SceneSelection selection) {
  return selection == SceneSelection::all ||
         scene.hidden == (selection == SceneSelection::hidden_only);
}

}  // namespace

bool any_rendered(const TaskResult& task, SceneSelection selection) {
  return std::any_of(task.scenes.begin(), task.scenes.end(), [selection](const SceneResult& s) {
    return s.rendered && is_selected(s, selection);
  });
}

bool listed_as_not_rendered(const TaskResult& task, const SceneResult& scene) {
  return !scene.rendered && (!scene.diagnostics.empty() || any_rendered(task));
}

Verdict selection_verdict(const TaskResult& task, SceneSelection selection) {
  if (selection == SceneSelection::all) return task.verdict;
  if (task.verdict != Verdict::pass && task.verdict != Verdict::fail) return task.verdict;
  for (const auto& scene : task.scenes) {
    if (is_selected(scene, selection) && !scene.passed) return Verdict::fail;
  }
  return Verdict::pass;
}

std::string task_details(const TaskResult& task, const Tolerance& tolerance,
                         const ImageIndex& images, SceneSelection selection) {
  auto selected = [selection](const SceneResult& scene) { return is_selected(scene, selection); };
  int passed = 0, count = 0;
  for (const auto& scene : task.scenes) {
    if (!selected(scene)) continue;
    ++count;
    passed += scene.passed ? 1 : 0;
  }
  std::ostringstream output;
  output << verdict_name(selection_verdict(task, selection)) << ": ";
  if (any_rendered(task, selection)) {
    output << passed << " of " << count << " scenes pass\n";
  } else {
    output << "no scene rendered\n";
  }
  if (selection != SceneSelection::hidden_only) {
    for (const auto& d : task.diagnostics) output << d.to_string() << "\n";
  }
  for (const auto& scene : task.scenes) {
    if (!selected(scene)) continue;
    if (listed_as_not_rendered(task, scene)) {
      output << "FAIL " << scene.scene_id << ": not rendered: " << not_rendered_reason(scene)
             << "\n";
    }
    if (!scene.rendered) continue;
    output << (scene.passed ? "pass " : "FAIL ") << scene.scene_id << ": ";
    if (!scene.passed && scene.mistake) output << scene.mistake->hint << " ";
    if (!scene.passed) output << describe_difference(scene, tolerance) << " ";
    output << scene_statistics(scene, tolerance) << "\n";
    if (auto it = images.find(scene_key(task, scene)); it != images.end()) {
      output << "  diff image: " << display_path(it->second.strip) << "\n";
    }
  }
  return output.str();
}

std::string result_summary(const CheckResult& result, const std::string& total) {
  std::ostringstream summary;
  for (const auto& d : result.diagnostics) summary << d.to_string() << "\n";
  if (total.empty()) {
    summary << "Total " << points(result.score()) << " / " << points(result.max_score());
  } else {
    summary << total;
  }
  if (!result.renderer.empty()) {
    summary << "\nRendered by " << result.renderer;
    if (!result.backend.name.empty()) summary << " (" << backend_label(result.backend) << ")";
  }
  return summary.str();
}

std::string png_data_url(const std::filesystem::path& file) {
  if (file.empty()) return "";
  auto bytes = read_file(file);
  return bytes ? "data:image/png;base64," + base64(*bytes) : std::string();
}

}  // namespace sg::report_text
