// What the subcommands of `shadergrade` share: exit codes, options every
// command takes, the watchdog, and how a command registers itself.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/pipeline.hpp"

namespace sg::cli {

// Exit codes: 0 every task passes (compare: within tolerance; calibrate:
// every verdict right), 1 some task fails or does not build, 2 usage or
// setup error (bad spec, no renderer, a reference that cannot be had), 3 a
// compile or render ran past the time limit and the run was stopped (a
// batch marks that task `timeout`).
constexpr int kExitPass = protocol::kExitPass;
constexpr int kExitFail = protocol::kExitFail;
constexpr int kExitSetup = protocol::kExitSetup;
constexpr int kExitTimeout = protocol::kExitTimeout;

void print_diagnostics(const Diagnostics& diagnostics);

// Writes an output file atomically and prints what went wrong, if anything;
// true when it was written.
bool write_output(const std::filesystem::path& path, const std::string& text);

// "auto" colours a terminal unless NO_COLOR is set.
bool use_color(const std::string& mode);

// The sheet a command grades when --sheet is not given: exercises/sheet1, or
// where that is absent the only sheet under exercises/ (a student kit of
// another sheet holds just that one); with no exercises/ here, the same in
// the installed sheets (PREFIX/share/shadergrade/exercises).
std::string default_sheet();

struct CommonOptions {
  std::string sheet = default_sheet();
  std::string driver;
  std::string backend = "auto";
  int threads = 2;
  double time_limit = 60;
};

void add_common(CLI::App* app, CommonOptions& common);
GraderOptions grader_options(const CommonOptions& common);

// A subcommand registers its options on the app and returns what runs it.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_check_command(CLI::App& app);
Command add_bake_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_grade_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_kit_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_normalmap_command(CLI::App& app);
Command add_lean_command(CLI::App& app);
Command add_new_sheet_command(CLI::App& app);

}  // namespace sg::cli
