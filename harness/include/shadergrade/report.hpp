// What a check run shows: the terminal table, the Gradescope-style
// results.json, and the diff images (student | reference | heat map).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "shadergrade/pipeline.hpp"

namespace sg {

// Where one scene's images were written (empty paths when not written).
struct SceneImages {
  std::filesystem::path student;
  std::filesystem::path reference;
  std::filesystem::path heatmap;
  std::filesystem::path strip;  // student | reference | heat map, with the legend below
};

// Keyed by "task/scene".
using ImageIndex = std::map<std::string, SceneImages>;

enum class ImagePolicy { failing, all, none };

// Writes the images of every rendered scene that the policy selects into
// out_dir/<task>/<scene>-{student,reference,heatmap,diff}.png.
Diagnostics write_scene_images(const CheckResult& result, const std::filesystem::path& out_dir,
                               ImagePolicy policy, ImageIndex& index);

// Measures every failing scene that has its reference (SceneResult::measures),
// two scenes at a time, so that the reports written next describe each from
// one measurement.
void measure_differences(CheckResult& result);

// One or two sentences on how a failing render differs: how much of the
// image, where, brighter or darker, which channel; in `language` ("de").
std::string describe_difference(const SceneResult& scene, const Tolerance& tolerance,
                                std::string_view language = "en");

struct TerminalOptions {
  bool color = false;
  bool verbose = false;  // also list the statistics of passing scenes
  bool quiet = false;    // only the tasks' lines, their compile messages and the total
  // The report's language ("de"): its sentences, and the sheet's texts
  // where the sheet translates them.
  std::string language = "en";
};

// The table a student reads: a line per task with verdict and points, per
// failing scene what is wrong and where the images are, and the total.
std::string terminal_report(const CheckResult& result, const SheetSpec& sheet,
                            const ImageIndex& images, const TerminalOptions& options);

// Gradescope's results.json layout: top-level score, tests[] with name,
// score, max_score, status, output and visibility: one test per task, and
// for a task with hidden scenes a second one with those scenes and their
// share of the points, shown to students after publication.
nlohmann::json gradescope_results(const CheckResult& result, const SheetSpec& sheet,
                                  const ImageIndex& images);

struct HtmlOptions {
  std::string language = "en";  // "de": task and mistake titles, hints and labels in German
};

// One self-contained page (style, script and images inline): per task its
// verdict and points and its compile messages with the source lines they
// point at; per scene its verdict, the known mistake's hint, what differs,
// the student's render, the reference and the heat map with its legend
// (from the files in `images`, never a hidden scene's), a wipe between
// render and reference, and the statistics. Passing scenes without images
// are listed in one line each.
std::string html_report(const CheckResult& result, const SheetSpec& sheet, const ImageIndex& images,
                        const HtmlOptions& options);

// JUnit XML for CI servers: per task a testcase "build" (an <error> when it
// does not build, with the compile messages) and a testcase per scene (a
// <failure> with the hint or what differs, and GitLab's [[ATTACHMENT|path]]
// naming the diff image in <system-out>; an <error> with the messages that
// say why when it was not rendered; <skipped> when its task does not build).
std::string junit_xml(const CheckResult& result, const SheetSpec& sheet, const ImageIndex& images);

// GitHub Actions workflow commands, one line per compile message
// (::error file=...,line=...,title=...::message, escaped as the runner
// wants), at most `limit` of them (the runner shows ten per step), then a
// ::notice counting the rest.
std::string github_annotations(const CheckResult& result, std::size_t limit = 10);

// Markdown for $GITHUB_STEP_SUMMARY: the points, a table of the tasks, and
// the hints of the known mistakes found.
std::string github_step_summary(const CheckResult& result, const SheetSpec& sheet);

// What GitHub Classroom's autograding reporter reads from a runner, before
// it is base64-encoded: version 1, status ("pass" when every task passes,
// "error" when the check could not grade for a reason that is not the
// student's, else "fail"), max_score, and per task a test with name,
// status, score, max_score and a short message (at most
// kClassroomMessageLimit bytes: the reporter prints it in the job's log).
inline constexpr std::size_t kClassroomMessageLimit = 1000;
nlohmann::json classroom_results(const CheckResult& result, const SheetSpec& sheet);

// PrairieLearn takes a results.json of at most 1 MiB and fails the whole
// grading job on a larger one; prairielearn_results stays under this.
inline constexpr std::size_t kPrairieLearnFileLimit = 1000 * 1000;
// At most this many failing scenes' diff images are embedded.
inline constexpr std::size_t kPrairieLearnImageLimit = 8;

// PrairieLearn's external grader results.json: gradable (false only when
// the check could not grade for a reason that is not the student's),
// score from 0 to 1, message and output, per task a test with name,
// description, points, max_points, message and output, and as images the
// diff images (from `images`) of the first failing scenes as data: URLs,
// as many as fit into kPrairieLearnFileLimit once dumped, up to
// kPrairieLearnImageLimit. The output says when some are left out.
nlohmann::json prairielearn_results(const CheckResult& result, const SheetSpec& sheet,
                                    const ImageIndex& images);

// The whole result, machine-readable (what a batch reads back from each
// child): per task its verdict, points and messages, per scene whether it
// passed, its figures and the known mistake it resembles.
nlohmann::json check_result_json(const CheckResult& result);

// {"name": "egl", "renderer": ..., "gl_version": ..., "driver_version": ...,
// "vendor": ..., "context": ...}: what rendered, in every result file.
nlohmann::json backend_json(const BackendInfo& info);
BackendInfo backend_from_json(const nlohmann::json& json);  // missing fields stay empty
// "egl: EGL 1.5 (Mesa Project), surfaceless platform"; empty for no backend.
std::string backend_label(const BackendInfo& info);

}  // namespace sg
