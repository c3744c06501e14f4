// The `shadergrade` command: thin drivers over the pipeline library, one
// file per subcommand (*_command.cpp). Exit codes are in cli_common.hpp.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli_common.hpp"
#include "shadergrade/text.hpp"

namespace {

using AddCommand = sg::cli::Command (*)(CLI::App&);

struct NamedCommand {
  std::string_view name;  // as the command registers itself
  AddCommand add;
};

// In the order `--help` lists them.
constexpr NamedCommand kCommands[] = {
    {"check", sg::cli::add_check_command},       {"bake", sg::cli::add_bake_command},
    {"compare", sg::cli::add_compare_command},   {"calibrate", sg::cli::add_calibrate_command},
    {"grade", sg::cli::add_grade_command},       {"merge", sg::cli::add_merge_command},
    {"kit", sg::cli::add_kit_command},           {"view", sg::cli::add_view_command},
    {"validate", sg::cli::add_validate_command}, {"normalmap", sg::cli::add_normalmap_command},
    {"lean", sg::cli::add_lean_command},         {"new-sheet", sg::cli::add_new_sheet_command},
};

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const NamedCommand& named : kCommands) names.emplace_back(named.name);
  return names;
}

// The long options of `command`, with their dashes.
std::vector<std::string> long_options(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  return names;
}

// CLI11's own message ("The following argument was not expected: --jbos")
// with the command it is about, the option meant where one is near, and
// where to look: the student should not have to guess which word is wrong.
void report_parse_error(const CLI::ParseError& error, const CLI::App* command, int argc,
                        char** argv) {
  const std::string who = command ? "shadergrade " + command->get_name() : "shadergrade";
  std::cerr << "error: " << who << ": " << error.what() << "\n";
  // (Its name is the command's when a command raised it: the code says what.)
  if (command && error.get_exit_code() == static_cast<int>(CLI::ExitCodes::ExtrasError)) {
    const std::vector<std::string> options = long_options(*command);
    for (int i = 2; i < argc; ++i) {
      const std::string_view arg = argv[i];
      if (!arg.starts_with("--")) continue;
      const std::string name(arg.substr(0, arg.find('=')));
      if (std::find(options.begin(), options.end(), name) != options.end()) continue;
      if (const std::string guess = sg::closest_name(name, options); !guess.empty())
        std::cerr << "'" << name << "': did you mean '" << guess << "'?\n";
    }
  }
  std::cerr << "Run '" << who << " --help' for " << (command ? "its options" : "the commands")
            << ".\n";
}

}  // namespace

int main(int argc, char** argv) {
  // Each scene allocates and frees images of several megabytes. By default
  // glibc maps and unmaps such blocks every time, and the page faults of
  // fresh mappings cost more than FLIP itself; keeping them in the heap
  // lets each scene reuse the last one's memory.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{
      "shadergrade: grades GLSL exercises by rendering them headlessly and comparing "
      "each render with the reference",
      "shadergrade"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("shadergrade ") + SHADERGRADE_VERSION);

  // Setting up all twelve commands' options takes a millisecond, a twentieth
  // of a `compare`: when the first argument names a command, only that one
  // is set up; --help and --version get them all, for the listing.
  std::vector<sg::cli::Command> commands;
  const std::string_view first = argc > 1 ? argv[1] : "";
  for (const NamedCommand& named : kCommands) {
    if (named.name == first) commands.push_back(named.add(app));
  }
  const bool asks_for_help_or_version = first == "--help" || first == "-h" || first == "--version";
  if (commands.empty() && !first.empty() && !asks_for_help_or_version) {
    // Not a command: CLI11 would only say that one is required.
    const std::vector<std::string> names = command_names();
    if (first.front() == '-') {
      std::cerr << "error: shadergrade: unknown option '" << first
                << "'; a command comes first, its options after it";
    } else {
      std::cerr << "error: '" << first << "' is not a shadergrade command";
      if (const std::string guess = sg::closest_name(first, names); !guess.empty())
        std::cerr << "; did you mean '" << guess << "'?";
    }
    std::cerr << "\nThe commands: " << sg::join_names(names) << " ('shadergrade --help').\n";
    return sg::cli::kExitSetup;
  }
  if (commands.empty()) {
    for (const NamedCommand& named : kCommands) commands.push_back(named.add(app));
  }

  if (argc == 1) {
    std::cout << app.help();
    return sg::cli::kExitSetup;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here too, as errors that exit with 0.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    report_parse_error(e, commands.size() == 1 ? commands.front().app : nullptr, argc, argv);
    return sg::cli::kExitSetup;
  }
  for (const auto& command : commands) {
    if (command.app->parsed()) return command.run();
  }
  return sg::cli::kExitSetup;
}
