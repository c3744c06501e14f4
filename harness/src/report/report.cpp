#include "shadergrade/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <sstream>
#include <vector>

#include "report_text.hpp"
#include "shadergrade/flip.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/parallel.hpp"

namespace sg {

using namespace report_text;
namespace fs = std::filesystem;

namespace {

// "in the upper left (x 3-40, y 5-20)", ... of an image of the given size.
std::string where_in_image(const PixelRegion& r, int width, int height, const lang::Catalogue& w) {
  const bool wide = (r.x1 - r.x0 + 1) > width * 2 / 3;
  const bool tall = (r.y1 - r.y0 + 1) > height * 2 / 3;
  if (wide && tall) return w("where.most");
  const double cx = (r.x0 + r.x1) / 2.0 / width;
  const double cy = (r.y0 + r.y1) / 2.0 / height;
  const char* vertical = cy < 0.36 ? "upper" : (cy > 0.64 ? "lower" : "middle");
  const char* horizontal = cx < 0.36 ? "left" : (cx > 0.64 ? "right" : "middle");
  const std::string box = " (x " + std::to_string(r.x0) + "-" + std::to_string(r.x1) + ", y " +
                          std::to_string(r.y0) + "-" + std::to_string(r.y1) + ")";
  if (wide) {
    const char* band = cy < 0.36 ? "top" : (cy > 0.64 ? "bottom" : "middle");
    return w(std::string("where.band_across_") + band, {{"box", box}});
  }
  if (tall) {
    const char* band = cx < 0.36 ? "left" : (cx > 0.64 ? "right" : "middle");
    return w(std::string("where.band_down_") + band, {{"box", box}});
  }
  return w(std::string("where.") + vertical + "_" + horizontal, {{"box", box}});
}

const char* kChannelKeys[3] = {"channel.red", "channel.green", "channel.blue"};

struct Style {
  bool color;
  std::string operator()(const char* code, const std::string& text) const {
    return color ? std::string("\033[") + code + "m" + text + "\033[0m" : text;
  }
};

const char* verdict_color(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "32";
    case Verdict::fail:
      return "31";
    case Verdict::skipped:
      return "2";
    default:
      return "1;31";
  }
}

}  // namespace

namespace {

// Writes one scene's four images; returns their paths and any errors.
Diagnostics write_one_scene(const TaskResult& task, const SceneResult& scene,
                            const fs::path& out_dir, SceneImages& paths) {
  Diagnostics diagnostics;
  const fs::path dir = out_dir / task.task_id;
  std::error_code ec;
  fs::create_directories(dir, ec);
  paths.student = dir / (scene.scene_id + "-student.png");
  paths.reference = dir / (scene.scene_id + "-reference.png");
  paths.heatmap = dir / (scene.scene_id + "-heatmap.png");
  paths.strip = dir / (scene.scene_id + "-diff.png");
  const Image heat = magma_heatmap(scene.comparison.flip);
  const Image row = side_by_side({&scene.student, scene.reference.get(), &heat});
  // The legend sits under the strip: error 0 on the left, 1 on the right.
  const Image legend = magma_legend(row.width, 12);
  Image strip(row.width, row.height + 4 + legend.height, 1.0f);
  std::copy(row.pixels.begin(), row.pixels.end(), strip.pixels.begin());
  std::copy(legend.pixels.begin(), legend.pixels.end(),
            strip.pixels.begin() + static_cast<std::ptrdiff_t>(row.pixels.size()) +
                static_cast<std::ptrdiff_t>(4) * row.width * 3);
  diagnostics.append(write_image(scene.student, paths.student));
  diagnostics.append(write_image(*scene.reference, paths.reference));
  diagnostics.append(write_image(heat, paths.heatmap));
  diagnostics.append(write_image(strip, paths.strip));
  return diagnostics;
}

// Runs work(i) for every i below count, here and on a helper: the items are
// independent scenes.
template <class Work>
void on_two_threads(std::size_t count, const Work& work) {
  std::vector<std::function<void()>> tasks;
  tasks.reserve(count);
  for (std::size_t i = 0; i < count; ++i) tasks.emplace_back([&work, i] { work(i); });
  run_in_parallel(tasks, 2);
}

}  // namespace

Diagnostics write_scene_images(const CheckResult& result, const fs::path& out_dir,
                               ImagePolicy policy, ImageIndex& index) {
  Diagnostics diagnostics;
  if (policy == ImagePolicy::none) return diagnostics;
  struct Job {
    const TaskResult* task;
    const SceneResult* scene;
    SceneImages paths;
    Diagnostics diagnostics;
  };
  std::vector<Job> jobs;
  for (const auto& task : result.tasks) {
    for (const auto& scene : task.scenes) {
      if (!scene.rendered || !scene.reference || (policy == ImagePolicy::failing && scene.passed)) {
        continue;
      }
      jobs.push_back({&task, &scene, {}, {}});
    }
  }
  // Encoding PNGs is most of this function's time: two workers take turns
  // through the list.
  on_two_threads(jobs.size(), [&](std::size_t i) {
    jobs[i].diagnostics = write_one_scene(*jobs[i].task, *jobs[i].scene, out_dir, jobs[i].paths);
  });
  for (const Job& job : jobs) {
    diagnostics.append(job.diagnostics);
    index[scene_key(*job.task, *job.scene)] = job.paths;
  }
  return diagnostics;
}

void measure_differences(CheckResult& result) {
  std::vector<SceneResult*> failing;
  for (auto& task : result.tasks) {
    for (auto& scene : task.scenes) {
      if (scene.rendered && !scene.passed && scene.reference && !scene.measures)
        failing.push_back(&scene);
    }
  }
  on_two_threads(failing.size(), [&](std::size_t i) {
    failing[i]->measures = measure_difference(*failing[i]->reference, failing[i]->student);
  });
}

namespace {

// What happened to the specular highlight, as sentences, or "" when the
// reference has none or it is about the same. Each clause is measured on
// its own: a dimmer highlight of the right shape is "dimmer", not
// "narrower" (its shape is taken at its own brightness), and it has moved
// only when its centre has.
std::string describe_highlight(const HighlightChange& h, const lang::Catalogue& w) {
  if (!h.has_highlight) return "";
  const double ref = static_cast<double>(h.reference.pixels);
  const double radius = std::sqrt(ref / 3.14159265358979);
  const double far_enough = std::max(6.0, radius);
  auto distance = [&](const BrightRegion& r) {
    return std::hypot(r.x - h.reference.x, r.y - h.reference.y);
  };
  auto position = [&](const BrightRegion& r, const BrightRegion& in_reference) {
    return w("highlight.at", {{"x", format("%.0f", r.x)},
                              {"y", format("%.0f", r.y)},
                              {"reference_x", format("%.0f", in_reference.x)},
                              {"reference_y", format("%.0f", in_reference.y)}});
  };
  const HighlightChange::Local& mine = h.local;
  const HighlightChange::Local& theirs = h.reference_local;
  // The brightest spot elsewhere, as bright as a highlight, is where it went.
  const bool elsewhere = h.brightest.pixels > 0 && distance(h.brightest) > 4 * radius &&
                         h.test_peak >= 0.8 * h.reference_peak && h.test_peak > 1.1 * mine.peak;
  // No distinct peak where the reference has one: what is brightest there
  // stands out no more than 15% above its surroundings (the diffuse light).
  const bool none_here = mine.peak < 1.15 * mine.rim || mine.peak < 0.05;
  if (none_here || elsewhere) {
    if (elsewhere) return position(h.brightest, h.reference);
    return w("highlight.missing");
  }

  std::vector<std::string> clauses;
  const std::string percent_of = format("%.0f", 100 * h.brightness_ratio);
  if (h.brightness_ratio < 0.8 && mine.peak < 0.85 * h.reference_peak) {
    clauses.push_back(w("highlight.dimmer", {{"percent", percent_of}}));
  } else if (h.brightness_ratio > 1.25) {
    clauses.push_back(w("highlight.brighter", {{"percent", percent_of}}));
  }
  // The shapes compared at half their height above the light around them.
  const double size = static_cast<double>(mine.half_maximum.pixels);
  const double reference_size = static_cast<double>(theirs.half_maximum.pixels);
  const lang::Args sizes = {{"pixels", with_thousands(mine.half_maximum.pixels)},
                            {"reference", with_thousands(theirs.half_maximum.pixels)}};
  if (size > 1.6 * reference_size) {
    clauses.push_back(w("highlight.wider", sizes));
  } else if (size < 0.6 * reference_size) {
    clauses.push_back(w("highlight.narrower", sizes));
  }
  int tinted = -1;
  double most = 0.04;
  for (int c = 0; c < 3; ++c) {
    const double more = h.test_chroma[c] - h.reference_chroma[c];
    if (more > most) most = more, tinted = c;
  }
  if (tinted >= 0) clauses.push_back(w("highlight.tinted", {{"channel", w(kChannelKeys[tinted])}}));

  std::string out;
  if (!clauses.empty()) {
    std::string listed;
    for (std::size_t i = 0; i < clauses.size(); ++i) {
      if (i > 0) listed += i + 1 == clauses.size() ? w("list.and") : w("list.comma");
      listed += clauses[i];
    }
    out = w("highlight.is", {{"clauses", listed}});
  }
  const double moved = std::hypot(mine.half_maximum.x - theirs.half_maximum.x,
                                  mine.half_maximum.y - theirs.half_maximum.y);
  if (moved > far_enough) out += position(mine.half_maximum, theirs.half_maximum);
  return out;
}

// The image's relation to the reference as a whole, when one model
// explains it, as a sentence; "" otherwise.
std::string describe_global_change(const ImageRelation& rel, GlobalChange change,
                                   const lang::Catalogue& w) {
  switch (change) {
    case GlobalChange::none:
      return "";
    case GlobalChange::intensity:
      return w(rel.gain < 1 ? "global.darker" : "global.brighter",
               {{"percent", format("%.0f", std::abs(rel.gain - 1) * 100)},
                {"gain", format("%.2f", rel.gain)}});
    case GlobalChange::tint:
      return w("global.tint", {{"red", format("%.2f", rel.channel_gain[0])},
                               {"green", format("%.2f", rel.channel_gain[1])},
                               {"blue", format("%.2f", rel.channel_gain[2])}});
    case GlobalChange::power: {
      const double p = rel.exponent;
      if (std::abs(p - 1 / 2.2) < 0.08) return w("global.encoded_once_more");
      if (std::abs(p - 2.2) < 0.35) return w("global.decoded_once_more");
      return w("global.power", {{"exponent", format("%.2f", p)}});
    }
  }
  return "";
}

}  // namespace

std::string describe_difference(const SceneResult& scene, const Tolerance& tolerance,
                                std::string_view language) {
  const lang::Catalogue& w = report_words(language);
  const Comparison& c = scene.comparison;
  const int width = scene.student.width, height = scene.student.height;
  std::string out;
  if (c.differing_pixels > 0) {
    out += w("difference.pixels",
             {{"share", percent(c.differing_share)},
              {"pixels", with_thousands(c.differing_pixels)},
              {"where", where_in_image(c.differing_region, width, height, w)}});
    const double delta = c.mean_luminance_delta;
    if (std::abs(delta) < 0.02) {
      out += w("difference.same_brightness");
    } else {
      out += w(delta > 0 ? "difference.brighter" : "difference.darker",
               {{"amount", format("%.2f", std::abs(delta))}});
      int strongest = 0;
      for (int ch = 1; ch < 3; ++ch)
        if (std::abs(c.mean_channel_delta[ch]) > std::abs(c.mean_channel_delta[strongest]))
          strongest = ch;
      const double others = (std::abs(c.mean_channel_delta[(strongest + 1) % 3]) +
                             std::abs(c.mean_channel_delta[(strongest + 2) % 3])) /
                            2;
      if (std::abs(c.mean_channel_delta[strongest]) > 2 * others + 0.01) {
        out += w("difference.mostly_in", {{"channel", w(kChannelKeys[strongest])}});
      }
    }
    out += ".";
  } else {
    out += w("difference.nothing_stands_out");
  }
  // A change of the whole image explains its highlight too, so the
  // highlight is described only when no such change is found.
  // Without its reference (a concealed hidden scene) only the numbers are told.
  if (scene.reference) {
    std::optional<DifferenceMeasures> measured;
    if (!scene.measures) measured = measure_difference(*scene.reference, scene.student);
    const DifferenceMeasures& m = scene.measures ? *scene.measures : *measured;
    const GlobalChange change = global_change(m.relation);
    out += change != GlobalChange::none ? describe_global_change(m.relation, change, w)
                                        : describe_highlight(*m.highlight, w);
  }
  if (!c.mean_ok) {
    out += w("difference.mean_over", {{"mean", format("%.3f", c.stats.mean)},
                                      {"limit", format("%.3g", tolerance.max_mean_error)}});
  }
  return out;
}

namespace {

// Characters, not bytes, so that "ÜBERSPRUNGEN" lines up with the rest.
std::size_t display_width(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

}  // namespace

std::string terminal_report(const CheckResult& result, const SheetSpec& sheet,
                            const ImageIndex& images, const TerminalOptions& options) {
  const Style style{options.color};
  const std::string& language = options.language;
  const lang::Catalogue& w = report_words(language);
  std::ostringstream out;
  out << style("1", "shadergrade check") << ": "
      << in_language(sheet.title, sheet.title_translations, language) << " (" << result.sheet_id << "), "
      << w("terminal.student_folder") << " " << result.student_dir << "\n";
  if (!result.renderer.empty()) {
    out << w("terminal.renderer") << ": " << result.renderer;
    if (!result.backend.name.empty()) out << " (" << backend_label(result.backend) << ")";
    out << "\n";
  }
  for (const auto& d : result.diagnostics) out << d.to_string() << "\n";
  out << "\n";

  std::size_t id_width = 4;
  for (const auto& t : result.tasks) id_width = std::max(id_width, t.task_id.size());
  // The verdict column is as wide as the language's longest verdict.
  std::size_t verdict_width = 0;
  for (Verdict v : {Verdict::pass, Verdict::fail, Verdict::error, Verdict::timeout, Verdict::crash,
                    Verdict::skipped}) {
    verdict_width = std::max(verdict_width, display_width(verdict_label(v, language, true)) + 1);
  }

  for (const auto& task : result.tasks) {
    const TaskSpec* spec = sheet.find_task(task.task_id);
    const Tolerance tolerance = spec ? spec->tolerance : Tolerance{};
    std::string id = task.task_id;
    id.resize(id_width + 2, ' ');
    std::string verdict = verdict_label(task.verdict, language, true);
    verdict.append(verdict_width - display_width(verdict), ' ');
    out << "  " << style("1", id) << style(verdict_color(task.verdict), verdict)
        << points(task.points) << " / " << points(task.max_points) << " " << w("report.points");
    if (!any_rendered(task)) {
      out << "   " << w("report.no_scene_rendered");
    } else if (task.verdict == Verdict::pass || task.verdict == Verdict::fail) {
      out << "   " << task.scenes_passed() << " " << w("terminal.of") << " " << task.scenes.size() << " "
          << w("terminal.scenes");
    }
    out << "   " << task_title(task, sheet, language) << "\n";

    for (const auto& d : task.diagnostics) {
      out << "      " << lang::in_language(d, language).to_string() << "\n";
    }
    if (options.quiet) continue;
    // Known mistakes whose hint this task has shown, and the scene that showed it.
    std::vector<std::pair<std::string, std::string>> hinted;
    for (const auto& scene : task.scenes) {
      if (!scene.rendered && !listed_as_not_rendered(task, scene)) continue;
      if (scene.passed && !options.verbose) continue;
      const std::string mark = scene.passed ? w("terminal.pass_mark") : w("terminal.fail_mark");
      out << "    " << style(scene.passed ? "32" : "31", mark) << " " << scene.scene_id;
      const std::string& description = scene_description(scene, language);
      if (!description.empty()) out << style("2", " (" + description + ")");
      out << "\n";
      if (!scene.rendered) {
        out << "         " << w("terminal.not_rendered") << ": " << not_rendered_reason(scene, language)
            << "\n";
        continue;
      }
      if (!scene.passed && scene.mistake) {
        // The hint in full once per task; later scenes only point back to
        // the scene that showed it.
        const auto shown = std::find_if(hinted.begin(), hinted.end(), [&](const auto& h) {
          return h.first == scene.mistake->id;
        });
        const std::string& hint = mistake_hint(*scene.mistake, language);
        const std::string text = shown == hinted.end()
                                     ? hint
                                     : w("report.same_mistake") + " " + shown->second +
                                           ": " + mistake_title(*scene.mistake, language) + ".";
        out << "         " << style("33", text) << "\n";
        if (shown == hinted.end()) hinted.emplace_back(scene.mistake->id, scene.scene_id);
      }
      if (!scene.passed) out << "         " << describe_difference(scene, tolerance, language) << "\n";
      out << "         " << style("2", scene_statistics(scene, tolerance, language)) << "\n";
      if (auto it = images.find(scene_key(task, scene)); it != images.end()) {
        out << "         " << w("terminal.images") << ": " << display_path(it->second.strip) << "  "
            << w("terminal.images_legend") << "\n";
      }
    }
  }
  out << "\n  " << style("1", w("terminal.total")) << "  " << points(result.score()) << " / "
      << points(result.max_score()) << " " << w("report.points");
  if (result.all_passed()) {
    out << "   " << style("32", w("terminal.every_task_passes")) << "\n";
  } else {
    int failing = 0;
    for (const auto& t : result.tasks) failing += t.verdict != Verdict::pass ? 1 : 0;
    out << "   " << failing << " " << w("terminal.of") << " " << result.tasks.size() << " "
        << w("terminal.tasks_need_work") << "\n";
  }
  return out.str();
}

nlohmann::json gradescope_results(const CheckResult& result, const SheetSpec& sheet,
                                  const ImageIndex& images) {
  nlohmann::json tests = nlohmann::json::array();
  int number = 1;
  for (const auto& task : result.tasks) {
    const Tolerance tolerance = task_tolerance(sheet, task);
    std::vector<const SceneResult*> visible, hidden;
    for (const auto& scene : task.scenes) (scene.hidden ? hidden : visible).push_back(&scene);
    // A task with hidden scenes is two tests: Gradescope shows the hidden
    // scenes' one to students only once the grades are published. The
    // points split as the scenes do (each scene is worth the same).
    const std::size_t total = task.scenes.size();
    int visible_passed = 0;
    for (const SceneResult* scene : visible) visible_passed += scene->passed ? 1 : 0;
    const double visible_max =
        hidden.empty() || total == 0 ? task.max_points
                                     : task.max_points * static_cast<double>(visible.size()) /
                                           static_cast<double>(total);
    const double visible_points =
        hidden.empty() || total == 0
            ? task.points
            : std::min(task.points, task.max_points * visible_passed / static_cast<double>(total));
    // Each test's status and tag come from the scenes it shows: the public
    // scenes' test must not give away how the hidden ones went.
    auto test = [&](const std::string& name, double score, double max_score,
                    SceneSelection selection, const char* visibility) {
      const Verdict verdict = selection_verdict(task, selection);
      tests.push_back({
          {"name", name},
          {"number", std::to_string(number++)},
          {"score", score},
          {"max_score", max_score},
          {"status", verdict == Verdict::pass ? "passed" : "failed"},
          {"output", task_details(task, tolerance, images, selection)},
          {"tags", nlohmann::json::array({verdict_name(verdict)})},
          {"visibility", visibility},
      });
    };
    const double points_got = rounded_points(task.points);
    const double points_max = rounded_points(task.max_points);
    if (hidden.empty()) {
      test(task.task_id + ": " + task.title, points_got, points_max, SceneSelection::all,
           "visible");
      continue;
    }
    // The hidden share is what the rounded public share leaves of the
    // rounded task, so that the two tests add up to the task's points.
    const double shown_got = rounded_points(visible_points);
    const double shown_max = rounded_points(visible_max);
    test(task.task_id + ": " + task.title, shown_got, shown_max, SceneSelection::public_only,
         "visible");
    test(task.task_id + ": " + task.title + " (hidden scenes)",
         std::max(0.0, rounded_points(points_got - shown_got)),
         rounded_points(points_max - shown_max), SceneSelection::hidden_only, "after_published");
  }
  // The total names only what students may see before publication.
  double shown = 0, shown_max = 0;
  bool any_hidden = false;
  for (const auto& test : tests) {
    if (test["visibility"] != "visible") {
      any_hidden = true;
      continue;
    }
    shown += test["score"].get<double>();
    shown_max += test["max_score"].get<double>();
  }
  const std::string total =
      any_hidden ? "Public scenes: " + points(shown) + " / " + points(shown_max) +
                       " (the hidden scenes' results appear when the grades are published)"
                 : "";
  return {
      {"score", rounded_points(result.score())},
      {"output", result_summary(result, total)},
      {"visibility", "visible"},
      {"stdout_visibility", "visible"},
      {"tests", tests},
      // Gradescope keeps extra_data with the submission, unshown.
      {"extra_data", {{"renderer", result.renderer}, {"backend", backend_json(result.backend)}}},
  };
}

nlohmann::json backend_json(const BackendInfo& info) {
  return {{"name", info.name},
          {"renderer", info.renderer},
          {"gl_version", info.gl_version},
          {"driver_version", info.driver_version},
          {"vendor", info.vendor},
          {"context", info.context}};
}

BackendInfo backend_from_json(const nlohmann::json& json) {
  BackendInfo info;
  auto field = [&json](const char* name) {
    auto it = json.find(name);
    return it != json.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  info.name = field("name");
  info.renderer = field("renderer");
  info.gl_version = field("gl_version");
  info.driver_version = field("driver_version");
  info.vendor = field("vendor");
  info.context = field("context");
  return info;
}

std::string backend_label(const BackendInfo& info) {
  if (info.name.empty()) return {};
  return info.name + (info.context.empty() ? "" : ": " + info.context);
}

nlohmann::json check_result_json(const CheckResult& result) {
  protocol::GradesFile grades;
  for (const auto& task : result.tasks) {
    protocol::GradedTask t;
    t.id = task.task_id;
    t.verdict = task.verdict;
    t.points = task.points;
    t.max_points = task.max_points;
    for (const auto& d : task.diagnostics) t.messages.push_back(d.to_string());
    t.submission = task.submission_notes;
    for (const auto& scene : task.scenes) {
      protocol::GradedScene s;
      s.id = scene.scene_id;
      s.hidden = scene.hidden;
      s.rendered = scene.rendered;
      s.passed = scene.passed;
      if (scene.rendered) {
        s.differing_share = scene.comparison.differing_share;
        s.mean_error = scene.comparison.stats.mean;
      }
      if (scene.mistake) s.mistake = scene.mistake->id;
      t.scenes.push_back(std::move(s));
    }
    grades.tasks.push_back(std::move(t));
  }
  for (const auto& d : result.diagnostics) grades.messages.push_back(d.to_string());
  grades.sheet = result.sheet_id;
  grades.sheet_version = result.sheet_version;
  grades.renderer = result.renderer;
  grades.backend = backend_json(result.backend);
  grades.score = result.score();
  grades.max_score = result.max_score();
  return protocol::to_json(grades);
}

}  // namespace sg
