#include "shadergrade/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "shadergrade/image.hpp"

namespace sg {

namespace {

CalibrationScore score(const Comparison& c, const Tolerance& t, std::string entry,
                       std::string scene, std::string reference) {
  CalibrationScore s;
  s.entry = std::move(entry);
  s.scene = std::move(scene);
  s.reference = std::move(reference);
  s.share = c.differing_share;
  s.mean = c.stats.mean;
  s.usage = std::max(t.max_error_share > 0 ? s.share / t.max_error_share : 0.0,
                     t.max_mean_error > 0 ? s.mean / t.max_mean_error : 0.0);
  if (c.size_mismatch) s.usage = 1e9;
  s.passed = c.passed();
  return s;
}

void keep_max(std::optional<CalibrationScore>& slot, const CalibrationScore& s) {
  if (!slot || s.usage > slot->usage) slot = s;
}

void keep_min(std::optional<CalibrationScore>& slot, const CalibrationScore& s) {
  if (!slot || s.usage < slot->usage) slot = s;
}

FlipOptions flip_options(const Grader& grader) {
  FlipOptions flip;
  flip.pixels_per_degree = grader.sheet().pixels_per_degree;
  flip.threads = 2;
  return flip;
}

// Renders one alternative on every scene and compares it with the
// references of this renderer and of every other set.
void score_alternative(Grader& grader, const TaskSpec& task, const AlternativeSpec& alternative,
                       const CalibrationOptions& options, TaskCalibration& out) {
  const FlipOptions flip = flip_options(grader);
  for (const SceneSpec* scene : grader.scenes_of(task)) {
    auto image = grader.render(task, *scene, alternative.dir);
    if (!image) {
      out.diagnostics.append(image.diagnostics());
      out.failing_alternatives.push_back({alternative.id, scene->id, "same renderer", 1, 1, 1e9});
      continue;
    }
    SceneCalibration& row = *std::find_if(out.scenes.begin(), out.scenes.end(),
                                          [&](const auto& r) { return r.scene == scene->id; });
    auto record = [&](const Image& reference, const std::string& name) {
      const CalibrationScore s = score(compare_images(reference, *image, task.tolerance, flip),
                                       task.tolerance, alternative.id, scene->id, name);
      keep_max(row.worst_alternative, s);
      keep_max(out.worst_alternative, s);
      if (!s.passed) out.failing_alternatives.push_back(s);
    };
    if (auto reference = grader.reference(task, *scene)) {
      record(*reference->image, "same renderer");
    } else {
      out.diagnostics.append(reference.diagnostics());
    }
    for (const ReferenceSet& set : options.other_references) {
      const std::filesystem::path path = set.dir / task.id / (scene->id + ".png");
      auto other = read_image(path);
      if (!other) {
        out.diagnostics.append(other.diagnostics());
        continue;
      }
      record(*other, set.name);
    }
  }
}

// Renders one known mistake on the public scenes, compares it with the
// reference and asks the diagnosis what it looks like.
void score_mistake(Grader& grader, const TaskSpec& task, const MistakeSpec& mistake,
                   TaskCalibration& out) {
  const FlipOptions flip = flip_options(grader);
  MistakeOutcome outcome;
  outcome.id = mistake.id;
  for (const SceneSpec* scene : grader.scenes_of(task)) {
    if (scene->hidden) continue;
    auto image = grader.render(task, *scene, mistake.dir, mistake.textures);
    auto reference = grader.reference(task, *scene);
    if (!image || !reference) {
      out.diagnostics.append(image.diagnostics());
      out.diagnostics.append(reference.diagnostics());
      continue;
    }
    const Comparison c = compare_images(*reference->image, *image, task.tolerance, flip);
    const CalibrationScore s = score(c, task.tolerance, mistake.id, scene->id, "same renderer");
    keep_max(outcome.strongest, s);
    ++outcome.public_scenes;
    SceneCalibration& row = *std::find_if(out.scenes.begin(), out.scenes.end(),
                                          [&](const auto& r) { return r.scene == scene->id; });
    if (s.passed) {
      ++row.mistakes_passing;
      continue;
    }
    keep_min(row.closest_caught_mistake, s);
    keep_min(outcome.least_caught, s);
    ++outcome.caught_on;
    const auto match = grader.diagnose(task, *scene, *image, c);
    if (match && match->id == mistake.id) {
      if (outcome.diagnosed_on.empty()) outcome.diagnosed_on = scene->id;
    } else if (match && std::find(outcome.confused_with.begin(), outcome.confused_with.end(),
                                  match->id) == outcome.confused_with.end()) {
      outcome.confused_with.push_back(match->id);
    }
  }
  out.mistakes.push_back(std::move(outcome));
}

std::string fixed(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Rows of cells, each column as wide as its widest cell and two spaces
// apart, each row indented by two: a long scene name (a hidden scene's,
// a generated one's) widens its column instead of pushing its row askew.
// Widths count bytes: the cells are ASCII names and figures.
void write_table(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    if (widths.size() < row.size()) widths.resize(row.size(), 0);
    for (std::size_t c = 0; c + 1 < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line = "  ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line.append(widths[c] + 2 - row[c].size(), ' ');
    }
    out << line << "\n";
  }
}

// "0.12% 0.0041 eye-space" (share, mean FLIP, entry), or "-".
std::string describe(const std::optional<CalibrationScore>& s, bool with_reference = false) {
  if (!s) return "-";
  std::string out = fixed("%.3f%%", s->share * 100) + " " + fixed("%.4f", s->mean) + " " + s->entry;
  if (with_reference && s->reference != "same renderer") out += " vs " + s->reference;
  return out;
}

std::string factor(double f) {
  if (!std::isfinite(f)) return "inf";
  return fixed(f >= 100 ? "x%.0f" : "x%.2g", f);
}

}  // namespace

const MistakeOutcome* TaskCalibration::weakest_mistake() const {
  const MistakeOutcome* weakest = nullptr;
  for (const auto& m : mistakes) {
    const double usage = m.strongest ? m.strongest->usage : 0.0;
    if (!weakest || usage < (weakest->strongest ? weakest->strongest->usage : 0.0)) weakest = &m;
  }
  return weakest;
}

double TaskCalibration::margin() const {
  const MistakeOutcome* weakest = weakest_mistake();
  const double high = weakest && weakest->strongest ? weakest->strongest->usage : 0.0;
  const double worst = worst_alternative ? worst_alternative->usage : 0.0;
  const double low = worst > 0 ? 1.0 / worst : INFINITY;
  if (!failing_alternatives.empty()) return 0.0;
  return std::min(low, high);
}

namespace {

// An alternative that matches exactly gives no lower end; a hundredth of the
// default bounds stands in for it, so the factor stays finite.
constexpr double kExactStandIn = 0.01;

// Usage against the default bounds (Tolerance{}), which the rule scales; it
// does not move when a spec's bounds do, so the rule has a fixed point.
double default_usage(const CalibrationScore& s) {
  const Tolerance defaults;
  return std::max(s.share / defaults.max_error_share, s.mean / defaults.max_mean_error);
}

// Two significant digits, so the numbers in a spec stay readable. The
// division by an exact power of ten makes the result the double nearest to
// the two-digit decimal, which prints as it: 0.00025, not 0.00025000000000000006.
double two_significant_digits(double v) {
  if (!(v > 0) || !std::isfinite(v)) return v;
  const int exponent = static_cast<int>(std::floor(std::log10(v))) - 1;
  double power = 1;  // 10^|exponent|, exact up to 10^22
  for (int i = 0; i < std::abs(exponent); ++i) power *= 10;
  return exponent < 0 ? std::round(v * power) / power : std::round(v / power) * power;
}

}  // namespace

double TaskCalibration::centring_factor() const {
  const MistakeOutcome* weakest = weakest_mistake();
  if (!weakest || !weakest->strongest || !worst_alternative) return 1.0;
  const double low = std::max(default_usage(*worst_alternative), kExactStandIn);
  return std::sqrt(low * default_usage(*weakest->strongest));
}

Tolerance TaskCalibration::suggested_tolerance() const {
  const double f = std::clamp(centring_factor(), kTighterLimit, 1.0);
  Tolerance t = tolerance;
  t.max_error_share = two_significant_digits(Tolerance{}.max_error_share * f);
  t.max_mean_error = two_significant_digits(Tolerance{}.max_mean_error * f);
  return t;
}

std::vector<TaskCalibration> calibrate(Grader& grader,
                                       const std::vector<AlternativeSpec>& alternatives,
                                       const CalibrationOptions& options) {
  std::vector<TaskCalibration> out;
  for (const TaskSpec& task : grader.sheet().tasks) {
    if (!options.task_ids.empty() && std::find(options.task_ids.begin(), options.task_ids.end(),
                                               task.id) == options.task_ids.end()) {
      continue;
    }
    TaskCalibration t;
    t.task = task.id;
    t.tolerance = task.tolerance;
    for (const SceneSpec* scene : grader.scenes_of(task)) {
      t.scenes.push_back({scene->id, scene->hidden, std::nullopt, std::nullopt, 0});
    }
    for (const AlternativeSpec& alternative : alternatives) {
      if (alternative.task != task.id) continue;
      ++t.alternatives;
      score_alternative(grader, task, alternative, options, t);
    }
    for (const MistakeSpec& mistake : grader.mistakes()) {
      if (mistake.task == task.id) score_mistake(grader, task, mistake, t);
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string calibration_report(const std::vector<TaskCalibration>& tasks) {
  std::ostringstream out;
  for (const TaskCalibration& t : tasks) {
    out << "task " << t.task << ": " << t.alternatives << " correct alternatives, "
        << t.mistakes.size() << " known mistakes; a scene passes with at most "
        << fixed("%.3g%%", t.tolerance.max_error_share * 100) << " of its pixels over FLIP "
        << fixed("%.3g", t.tolerance.error_threshold) << " and a mean FLIP of at most "
        << fixed("%.3g", t.tolerance.max_mean_error) << "\n";
    std::vector<std::vector<std::string>> scenes = {
        {"scene", "worst correct: share, mean", "closest caught mistake", "margin"}};
    for (const SceneCalibration& s : t.scenes) {
      std::string margin = "-";
      if (s.worst_alternative && s.closest_caught_mistake) {
        const double low =
            s.worst_alternative->usage > 0 ? 1 / s.worst_alternative->usage : INFINITY;
        margin = factor(std::min(low, s.closest_caught_mistake->usage));
      }
      std::string mistake = describe(s.closest_caught_mistake);
      if (!s.hidden && s.mistakes_passing > 0) {
        mistake += " (" + std::to_string(s.mistakes_passing) + " pass here)";
      }
      scenes.push_back({s.scene + (s.hidden ? " (hidden)" : ""),
                        describe(s.worst_alternative, true),
                        s.hidden ? "(mistakes are scored on public scenes)" : mistake, margin});
    }
    write_table(out, scenes);
    std::vector<std::vector<std::string>> mistakes = {
        {"known mistake", "most visible on: usage, share, mean", "least visible where caught",
         "named by the diagnosis on"}};
    for (const auto& m : t.mistakes) {
      std::string strongest = "-";
      if (m.strongest) {
        strongest = m.strongest->scene + ": " + fixed("%.2f", m.strongest->usage) + ", " +
                    fixed("%.3f%%", m.strongest->share * 100) + ", " +
                    fixed("%.4f", m.strongest->mean);
      }
      std::string least = "-";
      if (m.least_caught) {
        least = m.least_caught->scene + ": " + fixed("%.2f", m.least_caught->usage) + " (" +
                std::to_string(m.caught_on) + " of " + std::to_string(m.public_scenes) + ")";
      }
      mistakes.push_back(
          {m.id, strongest, least, m.diagnosed_on.empty() ? std::string("NEVER") : m.diagnosed_on});
    }
    write_table(out, mistakes);
    const MistakeOutcome* weakest = t.weakest_mistake();
    out << "  worst correct: "
        << (t.worst_alternative
                ? fixed("%.1f%%", t.worst_alternative->usage * 100) + " of the tolerance (" +
                      t.worst_alternative->entry + " on " + t.worst_alternative->scene + ", " +
                      t.worst_alternative->reference + ")"
                : std::string("-"))
        << "\n";
    out << "  weakest mistake: "
        << (weakest && weakest->strongest
                ? fixed("%.2f", weakest->strongest->usage) + " times the tolerance (" +
                      weakest->id + " on " + weakest->strongest->scene + ")"
                : std::string("-"))
        << "\n";
    const Tolerance suggested = t.suggested_tolerance();
    const bool as_suggested = std::abs(suggested.max_error_share - t.tolerance.max_error_share) <=
                                  1e-9 + 0.01 * suggested.max_error_share &&
                              std::abs(suggested.max_mean_error - t.tolerance.max_mean_error) <=
                                  1e-9 + 0.01 * suggested.max_mean_error;
    out << "  margin " << factor(t.margin()) << "; the rule puts the bounds at share "
        << fixed("%.2g%%", suggested.max_error_share * 100) << ", mean "
        << fixed("%.2g", suggested.max_mean_error) << " (centring factor "
        << fixed("%.2g", t.centring_factor()) << " of the defaults)"
        << (as_suggested ? ", as the spec has them" : ", the spec differs") << "\n";
    for (const auto& m : t.mistakes) {
      if (!m.caught()) out << "  NOT CAUGHT: mistake " << m.id << " passes every public scene\n";
      if (m.diagnosed_on.empty()) {
        out << "  NOT NAMED: the diagnosis never names mistake " << m.id;
        if (!m.confused_with.empty()) {
          out << " (it names " << m.confused_with.front() << " instead)";
        }
        out << "\n";
      }
    }
    for (const auto& a : t.failing_alternatives) {
      out << "  WRONG VERDICT: correct alternative " << a.entry << " fails scene " << a.scene
          << " (" << a.reference << ", share " << fixed("%.4f%%", a.share * 100) << ", mean "
          << fixed("%.4f", a.mean) << ")\n";
    }
    for (const auto& d : t.diagnostics) out << "  " << d.to_string() << "\n";
    out << "\n";
  }
  return out.str();
}

namespace {

// The task's wrong verdicts and failed renders.
void verdict_errors(const TaskCalibration& t, Diagnostics& out) {
  out.append(t.diagnostics);
  for (const auto& a : t.failing_alternatives) {
    out.error("", 0,
              "task " + t.task + ": correct alternative '" + a.entry + "' fails scene '" + a.scene +
                  "' (" + a.reference + ")");
  }
  for (const auto& m : t.mistakes) {
    if (!m.caught()) {
      out.error("", 0,
                "task " + t.task + ": known mistake '" + m.id + "' passes every public scene");
    }
  }
}

}  // namespace

Diagnostics check_calibration(const std::vector<TaskCalibration>& tasks, double required_margin) {
  Diagnostics out;
  for (const TaskCalibration& t : tasks) {
    verdict_errors(t, out);
    for (const auto& m : t.mistakes) {
      if (m.diagnosed_on.empty()) {
        out.error("", 0,
                  "task " + t.task + ": the diagnosis never names known mistake '" + m.id + "'");
      }
    }
    if (t.margin() < required_margin) {
      out.error("", 0,
                "task " + t.task + ": margin " + factor(t.margin()) + " is below the required " +
                    factor(required_margin));
    }
  }
  return out;
}

Diagnostics check_writable(const std::vector<TaskCalibration>& tasks) {
  Diagnostics out;
  if (tasks.empty()) out.error("", 0, "no task was calibrated");
  for (const TaskCalibration& t : tasks) {
    verdict_errors(t, out);
    if (t.alternatives == 0) out.error("", 0, "task " + t.task + ": no correct alternative");
    if (t.mistakes.empty()) out.error("", 0, "task " + t.task + ": no known mistake");
  }
  return out;
}

namespace {

// "11", "0.1", "132": two significant digits, whole numbers from 100 on.
std::string two_digits(double v) { return fixed(v >= 100 ? "%.0f" : "%.2g", v); }

// "a hidden scene vs softpipe", "scene sphere-lowpoly". The comment goes into
// the public sheet, which the students' kit holds: a hidden scene stays
// unnamed there (the calibration report names it).
std::string where(const TaskCalibration& t, const CalibrationScore& s) {
  const bool hidden = std::any_of(t.scenes.begin(), t.scenes.end(), [&](const auto& row) {
    return row.scene == s.scene && row.hidden;
  });
  return (hidden ? std::string("a hidden scene") : "scene " + s.scene) +
         (s.reference == "same renderer" ? "" : " vs " + s.reference);
}

}  // namespace

std::string calibration_comment(const TaskCalibration& t) {
  std::string out = "Calibrated: ";
  if (!t.worst_alternative) {
    out += "no correct alternative";
  } else if (const double u = default_usage(*t.worst_alternative); u == 0) {
    out += "alternatives exact";
  } else {
    out += "worst alternative " + t.worst_alternative->entry + " at " + two_digits(u * 100) +
           "% of the defaults (" + where(t, *t.worst_alternative) +
           (u < kExactStandIn ? ", counted as " + two_digits(kExactStandIn * 100) + "%" : "") + ")";
  }
  const MistakeOutcome* weakest = t.weakest_mistake();
  if (weakest && weakest->strongest) {
    out += "; weakest mistake " + weakest->id + " at " +
           two_digits(default_usage(*weakest->strongest)) + " times the defaults (" +
           where(t, *weakest->strongest) + ")";
  } else {
    out += "; no known mistake";
  }
  const double f = t.centring_factor();
  out += "; the rule gives " + two_digits(f);
  if (f > 1) out += ", held at the defaults";
  if (f < TaskCalibration::kTighterLimit) {
    out += ", held at " + two_digits(TaskCalibration::kTighterLimit);
  }
  return out + ".";
}

}  // namespace sg
