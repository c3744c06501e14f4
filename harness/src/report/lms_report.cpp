// What learning platforms read: GitHub Classroom's autograding reporter
// (a runner's result, which `check --classroom` writes base64-encoded) and
// PrairieLearn's external grader results.json. Both are made from the
// result as `check` hands it to every report, so with --conceal-hidden the
// hidden scenes appear only as hidden-1, hidden-2, ... and have no images,
// as in the Gradescope results.json and report.html.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "report_text.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/text.hpp"

namespace sg {

using namespace report_text;

namespace {

// How many of a task's messages a short message repeats: the first compile
// error says what to fix first; the log and the report have all of them.
constexpr std::size_t kFirstMessages = 3;

// At most `limit` bytes of the text, cut between characters (never inside
// a UTF-8 sequence) and ending in "..." when cut.
std::string shortened(std::string text, std::size_t limit) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (text.size() <= limit) return text;
  std::size_t end = limit - 3;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  text.resize(end);
  return text + "...";
}

// "fail: 3 of 5 scenes pass"; only the verdict for a task that did not
// build, whose scenes were not compared.
std::string verdict_line(const TaskResult& task) {
  std::string line = verdict_name(task.verdict);
  if ((task.verdict == Verdict::pass || task.verdict == Verdict::fail) && any_rendered(task)) {
    line += ": " + std::to_string(task.scenes_passed()) + " of " +
            std::to_string(task.scenes.size()) + " scenes pass";
  }
  return line;
}

// The failing scenes' names, each known mistake's hint once, and what
// differs in the first failing scene that no known mistake explains.
std::string failing_scenes(const TaskResult& task, const Tolerance& tolerance) {
  std::vector<std::string> failing, hinted;
  std::string hints;
  const SceneResult* unexplained = nullptr;
  for (const auto& scene : task.scenes) {
    if (!scene.rendered || scene.passed) continue;
    failing.push_back(scene.scene_id);
    if (!scene.mistake) {
      if (!unexplained) unexplained = &scene;
    } else if (std::find(hinted.begin(), hinted.end(), scene.mistake->id) == hinted.end()) {
      hinted.push_back(scene.mistake->id);
      hints += "Hint: " + scene.mistake->hint + "\n";
    }
  }
  if (failing.empty()) return "";
  std::string out = "Failing scenes: " + join_names(failing) + "\n" + hints;
  if (unexplained) {
    out += unexplained->scene_id + ": " + describe_difference(*unexplained, tolerance) + "\n";
  }
  return out;
}

// A task in a few lines, for a platform that shows one message per test:
// the verdict, the first messages, the failing scenes and the hints.
std::string short_message(const TaskResult& task, const Tolerance& tolerance) {
  std::ostringstream out;
  out << verdict_line(task) << "\n";
  std::size_t shown = 0;
  for (const auto& d : task.diagnostics) {
    if (shown++ == kFirstMessages) {
      out << "(" << task.diagnostics.size() - kFirstMessages << " more messages in the log)\n";
      break;
    }
    out << d.to_string() << "\n";
  }
  out << failing_scenes(task, tolerance);
  return shortened(out.str(), kClassroomMessageLimit);
}

const char* classroom_status(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
    case Verdict::skipped:  // not graded: no points, but nothing went wrong
      return "fail";
    default:  // error, timeout, crash: the shaders did not build or run
      return "error";
  }
}

}  // namespace

nlohmann::json classroom_results(const CheckResult& result, const SheetSpec& sheet) {
  nlohmann::json tests = nlohmann::json::array();
  if (result.diagnostics.has_errors()) {
    // What stopped the check outside any task, as a test worth no points:
    // the reporter's log shows a test's message, and nothing else of ours.
    tests.push_back(
        {{"name", "shadergrade"},
         {"status", "error"},
         {"score", 0},
         {"max_score", 0},
         {"message", shortened(result.diagnostics.to_string(), kClassroomMessageLimit)}});
  }
  for (const auto& task : result.tasks) {
    tests.push_back({{"name", task.task_id + ": " + task.title},
                     {"status", classroom_status(task.verdict)},
                     {"score", rounded_points(task.points)},
                     {"max_score", rounded_points(task.max_points)},
                     {"message", short_message(task, task_tolerance(sheet, task))}});
  }
  const char* status = result.setup_failed() ? "error" : result.all_passed() ? "pass" : "fail";
  return {{"version", 1},
          {"status", status},
          {"max_score", rounded_points(result.max_score())},
          {"tests", tests}};
}

namespace {

// "30 / 40 points, 1 of 4 tasks need work", or why nothing was graded.
std::string prairielearn_message(const CheckResult& result) {
  if (result.setup_failed()) {
    return "This submission could not be graded: the grader's setup failed (not your shaders). "
           "It costs no attempt.";
  }
  std::string message = points(result.score()) + " / " + points(result.max_score()) + " points, ";
  if (result.all_passed()) return message + "every task passes";
  int failing = 0;
  for (const auto& t : result.tasks) failing += t.verdict != Verdict::pass ? 1 : 0;
  return message + std::to_string(failing) + " of " + std::to_string(result.tasks.size()) +
         " tasks need work";
}

// The longest output of one test: a task's details are a few kilobytes,
// but hundreds of compile messages must not push the file over
// PrairieLearn's limit.
constexpr std::size_t kPrairieLearnOutputLimit = 20000;

struct EmbeddedImages {
  nlohmann::json list = nlohmann::json::array();
  std::size_t failing_with_images = 0;  // embedded or not
};

// The diff images (render | reference | heat map) of the first failing
// scenes, as data: URLs, in at most `budget` bytes of JSON. A diff image is
// 200 to 400 KB of base64, so two to four fit into PrairieLearn's 1 MiB.
EmbeddedImages failing_images(const CheckResult& result, const ImageIndex& images,
                              std::size_t budget) {
  EmbeddedImages out;
  std::size_t used = 0;
  for (const auto& task : result.tasks) {
    for (const auto& scene : task.scenes) {
      if (!scene.rendered || scene.passed) continue;
      auto it = images.find(scene_key(task, scene));
      if (it == images.end() || it->second.strip.empty()) continue;
      ++out.failing_with_images;
      if (out.list.size() == kPrairieLearnImageLimit) continue;
      std::string url = png_data_url(it->second.strip);
      const std::string label = scene_key(task, scene) +
                                ": your render | the reference | FLIP heat map (black = same, "
                                "yellow = very different)";
      // The entry's keys, quotes, braces and comma besides the two strings.
      const std::size_t size = url.size() + label.size() + 32;
      if (url.empty() || used + size > budget) continue;
      used += size;
      out.list.push_back({{"label", label}, {"url", std::move(url)}});
    }
  }
  return out;
}

std::string json_text(const nlohmann::json& json) {
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

nlohmann::json prairielearn_results(const CheckResult& result, const SheetSpec& sheet,
                                    const ImageIndex& images) {
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& task : result.tasks) {
    const Tolerance tolerance = task_tolerance(sheet, task);
    tests.push_back(
        {{"name", task.task_id},
         {"description", task.title},
         {"points", rounded_points(task.points)},
         {"max_points", rounded_points(task.max_points)},
         {"message", short_message(task, tolerance)},
         {"output", shortened(task_details(task, tolerance, images), kPrairieLearnOutputLimit)}});
  }
  const double max = result.max_score();
  // The share to four decimals: a percentage to two, as the points are.
  const double share = max > 0 ? std::round(result.score() / max * 10000) / 10000 : 0.0;
  nlohmann::json json = {{"gradable", !result.setup_failed()},
                         {"score", share},
                         {"message", prairielearn_message(result)},
                         {"output", result_summary(result)},
                         {"tests", tests}};
  // The images get what the texts leave, less room for a line on them.
  const std::size_t text = json_text(json).size() + 200;
  EmbeddedImages embedded = failing_images(
      result, images, text < kPrairieLearnFileLimit ? kPrairieLearnFileLimit - text : 0);
  if (embedded.list.size() < embedded.failing_with_images) {
    json["output"] = json["output"].get<std::string>() + "\nDiff images of " +
                     std::to_string(embedded.list.size()) + " of " +
                     std::to_string(embedded.failing_with_images) +
                     " failing scenes are shown here, to keep the results small (PrairieLearn "
                     "takes at most 1 MiB).";
  }
  json["images"] = std::move(embedded.list);
  return json;
}

}  // namespace sg
