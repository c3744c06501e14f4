// What a check run shows: the terminal table, the Gradescope-style
// results.json, and the diff images (student | reference | heat map).
#pragma once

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

// One or two sentences on how a failing render differs: how much of the
// image, where, brighter or darker, which channel.
std::string describe_difference(const SceneResult& scene, const Tolerance& tolerance);

struct TerminalOptions {
  bool color = false;
  bool verbose = false;  // also list the statistics of passing scenes
};

// The table a student reads: a line per task with verdict and points, per
// failing scene what is wrong and where the images are, and the total.
std::string terminal_report(const CheckResult& result, const SheetSpec& sheet,
                            const ImageIndex& images, const TerminalOptions& options);

// Gradescope's results.json layout: top-level score, tests[] with name,
// score, max_score, status, output (one test per task).
nlohmann::json gradescope_results(const CheckResult& result, const SheetSpec& sheet,
                                  const ImageIndex& images);

// The whole result, machine-readable (what a batch reads back from each
// child): per task its verdict, points and messages, per scene whether it
// passed, its figures and the known mistake it resembles.
nlohmann::json check_result_json(const CheckResult& result);

}  // namespace sg
