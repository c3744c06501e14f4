// What CI servers read: JUnit XML (GitLab, Jenkins and most others render
// it), and on GitHub Actions workflow commands and a step summary.
#include <algorithm>
#include <sstream>

#include "report_text.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/text.hpp"

namespace sg {

using namespace report_text;

namespace {

std::string xml(std::string_view text) { return markup_escape(text); }

// The diff image of a scene, when one was written.
const SceneImages* images_of(const ImageIndex& images, const TaskResult& task,
                             const SceneResult& scene) {
  auto it = images.find(scene_key(task, scene));
  return it == images.end() || it->second.strip.empty() ? nullptr : &it->second;
}

std::string compile_messages(const TaskResult& task) {
  std::string out;
  for (const auto& d : task.diagnostics) out += d.to_string() + "\n";
  return out;
}

// GitHub's workflow-command escaping: the message, and (stricter) the
// properties such as file and title.
std::string github_data(std::string_view text) {
  std::string out;
  for (char c : valid_utf8(text)) {
    if (c == '%') {
      out += "%25";
    } else if (c == '\r') {
      out += "%0D";
    } else if (c == '\n') {
      out += "%0A";
    } else {
      out += c;
    }
  }
  return out;
}

std::string github_property(std::string_view text) {
  std::string out;
  for (char c : github_data(text)) {
    if (c == ':') {
      out += "%3A";
    } else if (c == ',') {
      out += "%2C";
    } else {
      out += c;
    }
  }
  return out;
}

std::string markdown_cell(std::string_view text) {
  std::string out;
  for (char c : valid_utf8(text)) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string junit_xml(const CheckResult& result, const SheetSpec& sheet, const ImageIndex& images) {
  // One testcase per task for building it, and one per scene.
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  std::ostringstream cases;
  for (const auto& task : result.tasks) {
    const TaskSpec* spec = sheet.find_task(task.task_id);
    const Tolerance tolerance = spec ? spec->tolerance : Tolerance{};
    const std::string suite = result.sheet_id + "." + task.task_id;
    ++tests;
    cases << "    <testcase classname=\"" << xml(suite) << "\" name=\"build\">";
    const bool built = task.verdict == Verdict::pass || task.verdict == Verdict::fail;
    if (!built) {
      ++errors;
      cases << "<error type=\"" << verdict_name(task.verdict) << "\" message=\""
            << xml(task.title + ": " + verdict_name(task.verdict)) << "\">"
            << xml(compile_messages(task)) << "</error>";
    }
    cases << "</testcase>\n";
    for (const auto& scene : task.scenes) {
      ++tests;
      cases << "    <testcase classname=\"" << xml(suite) << "\" name=\"" << xml(scene.scene_id)
            << "\">";
      if (!scene.rendered && scene.diagnostics.empty() && !built) {
        // No scene of a task that does not build is tried; its build
        // testcase has the error, the scenes are there to keep the count.
        ++skipped;
        cases << "<skipped message=\"not rendered: the task does not build\"/>";
      } else if (!scene.rendered) {
        ++errors;
        cases << "<error type=\"render\" message=\""
              << xml("not rendered: " + not_rendered_reason(scene)) << "\">"
              << xml(scene.diagnostics.to_string()) << "</error>";
      } else if (!scene.passed) {
        ++failures;
        std::string message =
            scene.mistake ? scene.mistake->hint : describe_difference(scene, tolerance);
        cases << "<failure type=\"image\" message=\"" << xml(message) << "\">"
              << xml(describe_difference(scene, tolerance) + "\n" +
                     scene_statistics(scene, tolerance))
              << "</failure>";
        if (const SceneImages* im = images_of(images, task, scene)) {
          // GitLab shows this image with the failure.
          cases << "<system-out>[[ATTACHMENT|" << xml(display_path(im->strip)) << "]]</system-out>";
        }
      }
      cases << "</testcase>\n";
    }
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadergrade\" tests=\""
      << tests << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n"
      << "  <testsuite name=\"" << xml(result.sheet_id) << "\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"" << skipped
      << "\">\n";
  // What rendered, as JUnit's testsuite properties.
  if (!result.renderer.empty()) {
    out << "    <properties>\n"
        << "      <property name=\"renderer\" value=\"" << xml(result.renderer) << "\"/>\n";
    const std::pair<const char*, const std::string*> fields[] = {
        {"backend", &result.backend.name},
        {"gl_version", &result.backend.gl_version},
        {"driver_version", &result.backend.driver_version},
        {"context", &result.backend.context}};
    for (const auto& [name, value] : fields) {
      if (value->empty()) continue;
      out << "      <property name=\"" << name << "\" value=\"" << xml(*value) << "\"/>\n";
    }
    out << "    </properties>\n";
  }
  out << cases.str() << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

std::string github_annotations(const CheckResult& result, std::size_t limit) {
  std::vector<std::string> lines;
  for (const auto& task : result.tasks) {
    for (const auto& d : task.diagnostics) {
      if (d.severity == Severity::note) continue;
      std::string line = d.severity == Severity::error ? "::error" : "::warning";
      std::string properties;
      if (!d.file.empty()) properties += "file=" + github_property(d.file);
      if (d.line > 0) properties += ",line=" + std::to_string(d.line);
      if (d.column > 0) properties += ",col=" + std::to_string(d.column);
      properties += std::string(properties.empty() ? "" : ",") +
                    "title=" + github_property("shadergrade: " + task.task_id);
      lines.push_back(line + " " + properties + "::" + github_data(d.message));
    }
  }
  std::string out;
  for (std::size_t i = 0; i < lines.size() && i < limit; ++i) out += lines[i] + "\n";
  if (lines.size() > limit) {
    out += "::notice title=shadergrade::" + std::to_string(lines.size() - limit) +
           " more messages are in the log and in report.html\n";
  }
  return out;
}

std::string github_step_summary(const CheckResult& result, const SheetSpec& sheet) {
  std::ostringstream out;
  out << "### " << markdown_cell(sheet.title) << ": " << points(result.score()) << " / "
      << points(result.max_score()) << " points\n\n"
      << "| task | verdict | points | scenes passing |\n|---|---|---|---|\n";
  for (const auto& task : result.tasks) {
    out << "| " << markdown_cell(task.task_id) << " | " << verdict_name(task.verdict) << " | "
        << points(task.points) << " / " << points(task.max_points) << " | ";
    if ((task.verdict == Verdict::pass || task.verdict == Verdict::fail) && any_rendered(task)) {
      out << task.scenes_passed() << " / " << task.scenes.size();
    }
    out << " |\n";
  }
  bool header = false;
  for (const auto& task : result.tasks) {
    std::vector<std::string> hinted;
    for (const auto& scene : task.scenes) {
      if (!scene.rendered || scene.passed || !scene.mistake) continue;
      if (std::find(hinted.begin(), hinted.end(), scene.mistake->id) != hinted.end()) continue;
      hinted.push_back(scene.mistake->id);
      if (!header) out << "\n**Hints**\n\n";
      header = true;
      out << "- **" << markdown_cell(task.task_id) << "** (" << markdown_cell(scene.scene_id)
          << "): " << markdown_cell(scene.mistake->hint) << "\n";
    }
  }
  out << "\n";
  return out.str();
}

}  // namespace sg
