// Calibration: how far the tolerances sit from both catalogues. Every correct
// alternative must pass every scene (also against references from other
// renderers), every known mistake must fail a public scene, and the diagnosis
// must name each mistake on some scene. The margins say how much room the
// tolerances leave on either side.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shadergrade/pipeline.hpp"

namespace sg {

// Reference images made by another renderer configuration: a folder that
// `shadergrade bake` wrote (<dir>/<task>/<scene>.png).
struct ReferenceSet {
  std::string name;  // e.g. "softpipe"
  std::filesystem::path dir;
};

// One render compared with one reference image.
struct CalibrationScore {
  std::string entry;  // the alternative's or the mistake's id
  std::string scene;
  std::string reference;  // "same renderer" or a ReferenceSet's name
  double share = 0;       // differing share
  double mean = 0;        // mean FLIP
  // How much of the tolerance the render uses: the larger of share over
  // max_error_share and mean over max_mean_error. A render passes when it is
  // at most 1.
  double usage = 0;
  bool passed = false;
};

struct MistakeOutcome {
  std::string id;
  std::optional<CalibrationScore> strongest;  // its public scene with the largest usage
  // Of the public scenes that catch it, the one nearest to passing: the
  // scene a tutor cannot drop without weakening the catch most.
  std::optional<CalibrationScore> least_caught;
  int public_scenes = 0, caught_on = 0;  // public scenes scored, and those that fail it
  bool caught() const { return strongest && !strongest->passed; }
  std::string diagnosed_on;                // a scene where the diagnosis named this mistake
  std::vector<std::string> confused_with;  // other mistakes the diagnosis named for it
};

struct SceneCalibration {
  std::string scene;
  bool hidden = false;
  std::optional<CalibrationScore> worst_alternative;
  // Of the mistakes this (public) scene catches, the one nearest to passing.
  std::optional<CalibrationScore> closest_caught_mistake;
  int mistakes_passing = 0;  // mistakes that look correct on this scene
};

struct TaskCalibration {
  std::string task;
  Tolerance tolerance;
  int alternatives = 0;
  std::vector<SceneCalibration> scenes;
  std::vector<MistakeOutcome> mistakes;
  std::vector<CalibrationScore> failing_alternatives;  // must stay empty
  std::optional<CalibrationScore> worst_alternative;   // over every scene and reference
  const MistakeOutcome* weakest_mistake() const;       // smallest strongest usage
  // How far the tolerance could be scaled before a verdict flips: the
  // smaller of 1 / (worst alternative's usage) and the weakest mistake's
  // usage. Above 1 both catalogues are separated; 0 when a verdict is wrong.
  double margin() const;
  // The factor to multiply the default bounds (Tolerance{}) by so that they
  // sit at the geometric middle between the worst alternative and the
  // weakest mistake. An exact alternative counts as using 1% of the defaults.
  double centring_factor() const;
  // The rule that sets a task's bounds: the default bounds (0.1% of the
  // pixels clearly different, mean FLIP 0.05: what a careful viewer
  // accepts) times the centring factor, but never looser than the defaults
  // and never tighter than kTighterLimit of them (room for renderers not
  // measured here); two significant digits.
  Tolerance suggested_tolerance() const;
  static constexpr double kTighterLimit = 0.25;
  Diagnostics diagnostics;  // entries that did not build or render
};

struct CalibrationOptions {
  std::vector<ReferenceSet> other_references;
  std::vector<std::string> task_ids;  // empty: every task
};

// Renders both catalogues with the grader's backend and scores them. Known
// mistakes come from the grader's sheet; alternatives are given.
std::vector<TaskCalibration> calibrate(Grader& grader,
                                       const std::vector<AlternativeSpec>& alternatives,
                                       const CalibrationOptions& options);

// The table: per task and scene the worst alternative, the closest caught
// mistake and the margin; then per task the summary and any problem.
std::string calibration_report(const std::vector<TaskCalibration>& tasks);

// Every verdict right and every task's margin at least `required_margin`;
// what is wrong otherwise, one message each.
Diagnostics check_calibration(const std::vector<TaskCalibration>& tasks, double required_margin);

// What stops `calibrate --write`: a correct alternative that fails or did
// not render, a mistake that passes, a render that failed, or a task with no
// alternative or no mistake (the rule then has no end to centre between).
// Empty when every task's suggested bounds may be written.
Diagnostics check_writable(const std::vector<TaskCalibration>& tasks);

// What set a task's suggested bounds, as one sentence for the comment above
// its tolerance line: the worst alternative and the weakest mistake, as
// shares of the default bounds, and what the rule made of them.
std::string calibration_comment(const TaskCalibration& task);

// --- Writing the bounds into a sheet (write_tolerances.cpp) ----------------

// One task's new bounds, and the sentence that explains them.
struct ToleranceEdit {
  std::string task;
  double max_error_share = 0;
  double max_mean_error = 0;
  std::string comment;  // "Calibrated: ...", written above as a block of # lines
};

struct ToleranceRewrite {
  std::string text;
  std::vector<std::string> changed;  // the tasks whose lines differ, in the edits' order
};

// The sheet's TOML text with each edited [[task]]'s tolerance line set:
// max_error_share and max_mean_error replaced or added in its inline table,
// every other key and byte of the line kept; a task without one gets a
// tolerance line after its last key. Above the line, a comment block that
// starts with "# Calibrated" is replaced by the edit's comment (wrapped into
// lines under 80 columns); any other comment stays. Nothing else changes, so
// applying the same edits again gives the same text. Errors (the text does
// not parse, a task is not there, a tolerance that is no one-line inline
// table) name `display_path` and the line.
Result<ToleranceRewrite> edit_tolerances(const std::string& text, const std::string& display_path,
                                         const std::vector<ToleranceEdit>& edits);

// The spec file that holds the tasks of the sheet `path` names (a folder's
// sheet.toml or the file itself), as load_sheet resolves it: for a grading
// file, the public sheet its [grading] table names.
Result<std::filesystem::path> task_file_of(const std::filesystem::path& path);

// A bound as TOML: the shortest decimal that reads back as the same double,
// in fixed notation and always with a point ("0.00025", "0.05", "1.0").
std::string toml_float(double value);

}  // namespace sg
