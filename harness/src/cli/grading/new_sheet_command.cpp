// `shadergrade new-sheet DIR`: a new sheet to start an exercise from
// (scaffold.hpp), and what to do next.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "shadergrade/scaffold.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct NewSheetOptions {
  std::string dir;
  std::string title;
};

int run_new_sheet(const NewSheetOptions& opt) {
  auto layout = sheet_layout(opt.dir);
  if (!layout) {
    print_diagnostics(layout.diagnostics());
    return kExitSetup;
  }
  ScaffoldOptions options;
  options.title = opt.title;
  auto written = scaffold_sheet(*layout, options);
  if (!written) {
    print_diagnostics(written.diagnostics());
    return kExitSetup;
  }
  // Paths as the tutor will type them: from the course folder.
  auto shown = [&](const fs::path& path) {
    return fs::relative(path, layout->course).generic_string();
  };
  std::cout << "wrote the sheet '" << layout->id << "' in " << layout->course.string() << ":\n";
  for (const fs::path& path : *written) std::cout << "  " << shown(path) << "\n";
  const std::string sheet = shown(layout->sheet_dir);
  std::cout << "\nNext, from " << layout->course.string() << ":\n"
            << "  shadergrade check --sheet " << sheet << " --student "
            << shown(layout->reference_dir) << "   the reference passes\n"
            << "  shadergrade bake --sheet " << sheet
            << "   the images a student's kit grades with\n"
            << "  shadergrade calibrate --sheet " << shown(layout->grading_file)
            << " --alternatives " << shown(layout->alternatives_dir / "alternatives.toml")
            << " --write\n"
            << "  shadergrade check --sheet " << sheet << "   the templates score 0\n"
            << "The format is described in exercises/writing-a-sheet.md.\n";
  return kExitPass;
}

}  // namespace

Command add_new_sheet_command(CLI::App& app) {
  auto opt = std::make_shared<NewSheetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "new-sheet",
      "Starts a new sheet: writes exercises/ID/sheet.toml with a documented contract, one task\n"
      "with two scenes, its reference, template, two known mistakes, one correct alternative,\n"
      "a grading file with hidden scenes, and the students' README, laid out as the course's\n"
      "sheets are. It passes the conformance suite as written; change it into your exercise.\n"
      "Writes over no file.\n\n"
      "Example:\n  shadergrade new-sheet exercises/sheet3 --title \"Sheet 3: shadows\"");
  cmd->add_option("DIR", opt->dir, "the new sheet's folder, exercises/ID in the course folder")
      ->required();
  cmd->add_option("--title", opt->title, "the sheet's title (default: Sheet ID)");
  return {cmd, [opt] { return run_new_sheet(*opt); }};
}

}  // namespace sg::cli
