// Shared by the end-to-end tests: one grader (one GL context) per test
// binary, paths into the repository, and running the real command.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shadergrade/pipeline.hpp"
#include "shadergrade/spec.hpp"
#include "temp_dir.hpp"

namespace sg::e2e {

inline std::filesystem::path source_dir() { return SHADERGRADE_SOURCE_DIR; }
inline std::filesystem::path sheet1_dir() { return source_dir() / "exercises/sheet1"; }
inline std::filesystem::path reference1_dir() { return source_dir() / "reference/sheet1"; }

inline std::filesystem::path grading1_file() { return source_dir() / "grading/sheet1.toml"; }

inline std::filesystem::path sheet2_dir() { return source_dir() / "exercises/sheet2"; }
inline std::filesystem::path reference2_dir() { return source_dir() / "reference/sheet2"; }
inline std::filesystem::path grading2_file() { return source_dir() / "grading/sheet2.toml"; }

// The Sheet 1 grader shared by every test in the binary (a GL context costs
// about 50 ms, the reference renders more): public scenes only.
Grader& sheet1_grader();

// The same on the tutors' grading file: public and hidden scenes.
Grader& grading1_grader();

// The grader of a sheet's grading file (grading/<sheet>.toml) on one
// backend ("osmesa", "egl"), one per sheet and backend for the binary.
Grader& grading_grader_on(const std::string& sheet, const std::string& backend);

// Sheet 2's, likewise.
Grader& sheet2_grader();
Grader& grading2_grader();

// A fresh grader (not shared) for `spec` with the test cache; `adjust` may
// change the loaded sheet and the options first.
std::unique_ptr<Grader> make_grader(
    const std::filesystem::path& spec,
    const std::function<void(SheetSpec&, GraderOptions&)>& adjust = {});

// A fresh temporary folder, removed with the object.
using test_support::TempDir;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// How often `what` occurs in `text`.
int occurrences(const std::string& text, const std::string& what);

// The lines of a CSV (a gradebook, tasks.csv) by their first field.
std::map<std::string, std::string> csv_rows_by_first_field(const std::string& csv);

// Copies the files (not the folders) of each folder in turn into `to`,
// later ones replacing earlier ones: a student made of the reference
// solutions and, say, one known mistake's shaders.
void copy_shaders(const std::vector<std::filesystem::path>& from, const std::filesystem::path& to);

// Runs a shell command line; its stdout and stderr together.
CommandResult run_command(const std::string& command);

// Runs the shadergrade binary with the given arguments from the repository
// root; `environment` ("NAME=value ...") is set for that command alone.
CommandResult run_shadergrade(const std::string& arguments, const std::string& environment = "");

}  // namespace sg::e2e
