// `shadergrade new-sheet`: a new sheet laid out as the course lays its
// sheets, complete enough to pass the conformance suite as it is written,
// for a tutor to change into the exercise they want.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg {

// Where the parts of a sheet go. `sheet_dir` is <course>/exercises/<id>;
// the rest lie beside exercises/, as the course's own sheets do.
struct SheetLayout {
  std::string id;
  std::filesystem::path course;  // the folder that holds exercises/
  std::filesystem::path sheet_dir;
  std::filesystem::path reference_dir;
  std::filesystem::path student_dir;
  std::filesystem::path grading_file;
  std::filesystem::path alternatives_dir;
};

// The layout of a sheet at `sheet_dir`, or an error when that is not
// <course>/exercises/<id> with an id of letters, digits, '-' and '_'.
Result<SheetLayout> sheet_layout(const std::filesystem::path& sheet_dir);

struct ScaffoldOptions {
  std::string title;  // default: "Sheet <id>"
};

// Writes the new sheet's files: sheet.toml with a documented contract, one
// task over two public scenes, its reference, template, a known-mistakes
// catalogue with two mistakes, an alternatives catalogue with one correct
// alternative, a grading file with a hidden and generated scenes, and the
// students' README. Refuses to write over any file that exists. Returns the
// files written, in the order written.
Result<std::vector<std::filesystem::path>> scaffold_sheet(const SheetLayout& layout,
                                                          const ScaffoldOptions& options);

}  // namespace sg
