// The `shadergrade` command: thin drivers over the pipeline library, one
// file per subcommand (*_command.cpp). Exit codes are in cli_common.hpp.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.hpp"

int main(int argc, char** argv) {
  // Each scene allocates and frees images of several megabytes. By default
  // glibc maps and unmaps such blocks every time, and the page faults of
  // fresh mappings cost more than FLIP itself; keeping them in the heap
  // lets each scene reuse the last one's memory.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{
      "shadergrade: grades GLSL exercises by rendering them headlessly and comparing "
      "each render with the reference"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("shadergrade ") + SHADERGRADE_VERSION);

  const std::vector<sg::cli::Command> commands = {
      sg::cli::add_check_command(app),    sg::cli::add_bake_command(app),
      sg::cli::add_compare_command(app),  sg::cli::add_calibrate_command(app),
      sg::cli::add_grade_command(app),    sg::cli::add_merge_command(app),
      sg::cli::add_kit_command(app),      sg::cli::add_view_command(app),
      sg::cli::add_validate_command(app), sg::cli::add_normalmap_command(app),
      sg::cli::add_lean_command(app),     sg::cli::add_new_sheet_command(app),
  };

  if (argc == 1) {
    std::cout << app.help();
    return sg::cli::kExitSetup;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : sg::cli::kExitSetup;
  }
  for (const auto& command : commands) {
    if (command.app->parsed()) return command.run();
  }
  return sg::cli::kExitSetup;
}
