// grades/summary.html: what a tutor looks at after a batch. Plain HTML with
// inline styles and bars drawn with divs, so it opens anywhere, offline.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "shadergrade/batch.hpp"
#include "shadergrade/text.hpp"

namespace sg {

namespace {

// Student ids and file names come from the submissions: escaped and made valid UTF-8.
std::string escape(const std::string& text) { return markup_escape(text); }

std::string fixed(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A horizontal bar of `share` (0..1) with a label after it.
std::string bar(double share, const std::string& label) {
  return "<div class=bar><div style=\"width:" + fixed("%.1f", 100 * std::clamp(share, 0.0, 1.0)) +
         "%\"></div></div> " + escape(label);
}

}  // namespace

std::string summary_html(const std::vector<StudentGrade>& grades,
                         const std::vector<std::string>& task_ids,
                         const std::map<std::string, double>& task_points,
                         const std::string& title) {
  double max_total = 0;
  for (const auto& id : task_ids) {
    auto it = task_points.find(id);
    if (it != task_points.end()) max_total += it->second;
  }
  const double n = static_cast<double>(std::max<std::size_t>(grades.size(), 1));

  std::string out =
      "<!doctype html>\n<html lang=en><head><meta charset=utf-8><title>" + escape(title) +
      "</title>\n<style>body{font:15px/1.45 system-ui,sans-serif;margin:2em auto;max-width:60em;"
      "padding:0 1em;color:#222}table{border-collapse:collapse;margin:.5em 0 1.5em}"
      "td,th{padding:.2em .8em;text-align:left;border-bottom:1px solid #ddd}"
      "th{background:#f4f4f4}.bar{display:inline-block;width:12em;height:.8em;background:#eee;"
      "vertical-align:middle}.bar div{height:100%;background:#3b7dd8}"
      ".num{text-align:right;font-variant-numeric:tabular-nums}</style></head><body>\n";
  out += "<h1>" + escape(title) + "</h1>\n<p>" + std::to_string(grades.size()) +
         " submissions graded.</p>\n";

  // Score distribution in tenths of the maximum.
  std::vector<int> buckets(11, 0);
  double sum = 0;
  for (const auto& g : grades) {
    sum += g.total();
    const int b = max_total > 0 ? static_cast<int>(std::floor(10 * g.total() / max_total)) : 0;
    ++buckets[static_cast<std::size_t>(std::clamp(b, 0, 10))];
  }
  out += "<h2>Scores</h2>\n<p>Mean " + fixed("%.1f", sum / n) + " of " + fixed("%.0f", max_total) +
         " points.</p>\n<table><tr><th>points</th><th>students</th></tr>\n";
  const int most = std::max(1, *std::max_element(buckets.begin(), buckets.end()));
  for (int b = 10; b >= 0; --b) {
    const std::string range = b == 10 ? fixed("%.0f", max_total)
                                      : fixed("%.1f", max_total * b / 10) + " &ndash; " +
                                            fixed("%.1f", max_total * (b + 1) / 10);
    out += "<tr><td class=num>" + range + "</td><td>" +
           bar(static_cast<double>(buckets[static_cast<std::size_t>(b)]) / most,
               std::to_string(buckets[static_cast<std::size_t>(b)])) +
           "</td></tr>\n";
  }
  out += "</table>\n";

  // Per task: verdicts and the scenes that fail most.
  out +=
      "<h2>Tasks</h2>\n<table><tr><th>task</th><th>pass rate</th><th>fail</th><th>error</th>"
      "<th>timeout</th><th>crash</th><th>scenes failed most</th></tr>\n";
  std::map<std::string, int> mistakes;
  for (const auto& id : task_ids) {
    std::map<std::string, int> verdicts, scenes;
    for (const auto& g : grades) {
      for (const auto& t : g.tasks) {
        if (t.task != id) continue;
        ++verdicts[verdict_name(t.verdict)];
        for (const auto& s : t.failing_scenes) ++scenes[s];
        for (const auto& m : t.mistakes) ++mistakes[id + "/" + m];
      }
    }
    std::vector<std::pair<int, std::string>> ranked;
    for (const auto& [scene, count] : scenes) ranked.push_back({-count, scene});
    std::sort(ranked.begin(), ranked.end());
    std::string worst;
    for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) {
      worst += (i ? ", " : "") + escape(ranked[i].second) + " (" +
               std::to_string(-ranked[i].first) + ")";
    }
    out += "<tr><td>" + escape(id) + "</td><td>" +
           bar(verdicts["pass"] / n, fixed("%.0f%%", 100 * verdicts["pass"] / n)) +
           "</td><td class=num>" + std::to_string(verdicts["fail"]) + "</td><td class=num>" +
           std::to_string(verdicts["error"]) + "</td><td class=num>" +
           std::to_string(verdicts["timeout"]) + "</td><td class=num>" +
           std::to_string(verdicts["crash"]) + "</td><td>" + worst + "</td></tr>\n";
  }
  out += "</table>\n";

  out += "<h2>Most frequent known mistakes</h2>\n";
  if (mistakes.empty()) {
    out += "<p>None was diagnosed.</p>\n";
  } else {
    std::vector<std::pair<int, std::string>> ranked;
    for (const auto& [m, count] : mistakes) ranked.push_back({-count, m});
    std::sort(ranked.begin(), ranked.end());
    out += "<table><tr><th>task / mistake</th><th>students</th></tr>\n";
    for (std::size_t i = 0; i < ranked.size() && i < 12; ++i) {
      out += "<tr><td>" + escape(ranked[i].second) + "</td><td>" +
             bar(-ranked[i].first / n, std::to_string(-ranked[i].first)) + "</td></tr>\n";
    }
    out += "</table>\n";
  }

  out +=
      "<h2>Slowest submissions</h2>\n<table><tr><th>student</th><th>seconds</th>"
      "<th>verdicts</th></tr>\n";
  std::vector<const StudentGrade*> slow;
  for (const auto& g : grades) slow.push_back(&g);
  std::sort(slow.begin(), slow.end(), [](const StudentGrade* a, const StudentGrade* b) {
    return a->seconds != b->seconds ? a->seconds > b->seconds : a->id < b->id;
  });
  for (std::size_t i = 0; i < slow.size() && i < 10; ++i) {
    std::string verdicts;
    for (const auto& t : slow[i]->tasks) {
      if (!verdicts.empty()) verdicts += ' ';
      verdicts += verdict_name(t.verdict);
    }
    out += "<tr><td>" + escape(slow[i]->id) + "</td><td class=num>" +
           fixed("%.1f", slow[i]->seconds) + "</td><td>" + escape(verdicts) + "</td></tr>\n";
  }
  out += "</table>\n</body></html>\n";
  return out;
}

}  // namespace sg
