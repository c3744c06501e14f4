// Wording and figures that every report (terminal, JSON, HTML) shares, so
// that they say the same thing the same way.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "shadergrade/lang.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/report.hpp"

namespace sg::report_text {

// printf with one number.
std::string format(const char* fmt, double value);

// A share as a percentage with as many digits as it needs: "0.025%", "3.1%".
std::string percent(double share);

// The sentences of a report in its language ("en", "de"); English for a
// language the command has no catalogue of.
const lang::Catalogue& report_words(std::string_view language);

// Points without needless decimals: "10", "4.5".
std::string points(double p);

// Points as the machine-readable outputs give them to course systems:
// rounded to two decimals, as the gradebook's CSV writes them, so that 10/3
// is 3.33 and not 3.3333333333333335; whole points stay whole.
double rounded_points(double p);

// 12345 as "12,345".
std::string with_thousands(std::int64_t n);

// "task/scene": the key of a scene's images in an ImageIndex.
std::string scene_key(const TaskResult& task, const SceneResult& scene);

// Why a scene that was not rendered has no render, in a line: its own
// messages, or where it has none (its task did not build, so no scene was
// tried) a pointer to the task's.
std::string not_rendered_reason(const SceneResult& scene, std::string_view language = "en");

// Whether the reports list a scene as not rendered: one that was tried, in
// a task that rendered others or with messages of its own. A task that
// does not build tries none; its line says "no scene rendered", and its
// messages why.
bool listed_as_not_rendered(const TaskResult& task, const SceneResult& scene);

// The sheet's texts in the report's language: their translation where the
// sheet has one, else the English text.
const std::string& mistake_title(const MistakeMatch& mistake, std::string_view language);
const std::string& mistake_hint(const MistakeMatch& mistake, std::string_view language);
const std::string& task_title(const TaskResult& task, const SheetSpec& sheet,
                              std::string_view language);
const std::string& scene_description(const SceneResult& scene, std::string_view language);

// "mean FLIP 0.0123 (limit 0.05), differing 0.31% (limit 0.1%), ...", in
// German "mittlerer FLIP 0.0123 (Grenze 0.05), ...".
std::string scene_statistics(const SceneResult& scene, const Tolerance& tolerance,
                             std::string_view language = "en");

// A verdict as the terminal and the page show it: verdict_name, or for a
// German report a German word ("nicht bestanden"); `capitals` as the
// terminal writes it ("NICHT BESTANDEN", "ÜBERSPRUNGEN").
std::string verdict_label(Verdict verdict, std::string_view language, bool capitals = false);

// The task's tolerance in the sheet (the default one for a task it lacks).
Tolerance task_tolerance(const SheetSpec& sheet, const TaskResult& task);

// A task in full, as Gradescope's and PrairieLearn's output show it: the
// verdict and scenes passing, the messages, and per scene its verdict, the
// known mistake's hint, what differs, the statistics and the diff image.
// `selection` narrows the scenes to the public or the hidden ones; the
// hidden ones' details come without the task's messages.
enum class SceneSelection { all, public_only, hidden_only };
std::string task_details(const TaskResult& task, const Tolerance& tolerance,
                         const ImageIndex& images, SceneSelection selection = SceneSelection::all);

// Whether any of the selected scenes was rendered. Where none was (the task
// does not build, or ran out of time or crashed before one was done), a
// count of passing scenes, "0 of 0", says nothing: the reports say "no
// scene rendered" instead.
bool any_rendered(const TaskResult& task, SceneSelection selection = SceneSelection::all);

// The verdict of the selected scenes alone, so that what is shown of the
// public scenes says nothing of the hidden ones: for a task that rendered
// (pass or fail), pass when each selected scene passes; otherwise the
// task's own (a task that does not build fails all its scenes alike).
Verdict selection_verdict(const TaskResult& task, SceneSelection selection);

// The messages outside any task, the total (or `total` in its place), and
// what rendered.
std::string result_summary(const CheckResult& result, const std::string& total = "");

// A data: URL of a PNG file (one that write_scene_images wrote), or ""
// when it cannot be read: the HTML report and PrairieLearn embed images so.
std::string png_data_url(const std::filesystem::path& file);

}  // namespace sg::report_text
