// `shadergrade validate`: glslang's verdict on shader files, without
// rendering, in a compiler's message format, for editors and quick checks.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/spec.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  std::string stage;  // a short name ("frag"), or "" to go by each file's name
  std::string sheet;
  std::string task;
};

// Always "file:line: severity: message", line 0 when unknown, so that every
// editor's compiler error format matches every line. (Columns are left out:
// glslang gives none, the harness's are guesses.)
void print_lint(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (!d.file.empty()) std::cout << d.file << ':' << d.line << ": ";
    std::cout << severity_name(d.severity) << ": " << d.message << '\n';
  }
  std::cout.flush();
}

// glslang prints all its built-in declarations on stdout when they fail to
// parse (a compute shader of GLSL 1.10 to 1.40 makes it so), which would bury
// the messages an editor reads. Its stdout goes nowhere while this lives.
class QuietStdout {
 public:
  QuietStdout() {
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) dup2(null, STDOUT_FILENO);
    if (null >= 0) close(null);
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      dup2(saved_, STDOUT_FILENO);
      close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

// The rules to check against: any version, or the sheet's.
struct Rules {
  ValidationOptions options{.required_version = 0, .require_core_profile = false};
  std::optional<SheetSpec> sheet;
  std::optional<TaskSpec> task;
};

// Loads the sheet and finds the task; prints why not and returns nullopt.
std::optional<Rules> load_rules(const ValidateOptions& opt) {
  Rules rules;
  if (opt.sheet.empty()) return rules;
  auto sheet = load_sheet(opt.sheet);
  print_lint(sheet.diagnostics());
  if (!sheet) return std::nullopt;
  rules.sheet = std::move(sheet.value());
  rules.options = rules.sheet->validation;
  if (opt.task.empty()) return rules;
  const TaskSpec* task = rules.sheet->find_task(opt.task);
  if (task == nullptr) {
    std::string ids;
    for (const TaskSpec& t : rules.sheet->tasks) ids += (ids.empty() ? "" : ", ") + t.id;
    std::cerr << "error: the sheet " << opt.sheet << " has no task '" << opt.task
              << "'; its tasks are: " << ids << "\n";
    return std::nullopt;
  }
  rules.task = *task;
  return rules;
}

// A file read with its stage, or why it cannot be checked.
struct Input {
  ShaderSource source;
  Diagnostics problem;  // the file cannot be checked at all
  bool usable() const { return problem.empty(); }
};

Input read_input(const std::string& path, const std::optional<ShaderStage>& forced) {
  Input in;
  in.source.path = path;
  const std::optional<ShaderStage> stage = forced ? forced : stage_from_path(path);
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    in.problem.error(path, 0, "no such file");
  } else if (fs::is_directory(path, ec)) {
    in.problem.error(path, 0, "is a folder, not a shader file");
  } else if (!fs::is_regular_file(path, ec)) {
    // A FIFO or a device could block or never end.
    in.problem.error(path, 0, "not a regular file");
  } else if (!stage) {
    in.problem.error(path, 0,
                     "cannot tell the shader stage from the file name: name it .vert, .frag, "
                     ".geom, .tesc, .tese or .comp (or x.vert.glsl ...), or give --stage");
  } else if (auto text = read_file(path)) {
    in.source.stage = *stage;
    in.source.text = std::move(*text);
  } else {
    in.problem.error(path, 0, "cannot be read");
  }
  return in;
}

// With a task, its vertex and fragment shader are one program, as grading
// links them; nullopt unless exactly one of each was given.
std::optional<std::pair<std::size_t, std::size_t>> task_program(const std::vector<Input>& inputs) {
  std::vector<std::size_t> vertex, fragment;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!inputs[i].usable()) continue;
    if (inputs[i].source.stage == ShaderStage::vertex) vertex.push_back(i);
    if (inputs[i].source.stage == ShaderStage::fragment) fragment.push_back(i);
  }
  if (vertex.size() != 1 || fragment.size() != 1) return std::nullopt;
  return std::make_pair(vertex[0], fragment[0]);
}

int run_validate(const ValidateOptions& opt) {
  std::optional<ShaderStage> forced;
  if (!opt.stage.empty()) forced = stage_from_short_name(opt.stage);
  const std::optional<Rules> rules = load_rules(opt);
  if (!rules) return kExitSetup;

  std::vector<Input> inputs;
  for (const std::string& path : opt.files) inputs.push_back(read_input(path, forced));
  const auto program = rules->task ? task_program(inputs) : std::nullopt;

  bool unusable = false;
  bool errors = false;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const Input& in = inputs[i];
    Diagnostics d = in.problem;
    if (!in.usable()) {
      unusable = true;
    } else if (program && i == program->first) {
      const QuietStdout quiet;
      d = validate_program(in.source, inputs[program->second].source, rules->sheet->interface,
                           rules->options)
              .diagnostics;
    } else if (!program || i != program->second) {
      const QuietStdout quiet;
      d = validate_stage(in.source, rules->options);
    }
    print_lint(d);
    errors = errors || d.has_errors();
  }
  if (unusable) return kExitSetup;
  return errors ? kExitFail : kExitPass;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "check shaders with glslang without rendering, as a quick lint\n\n"
      "Prints every message as `file:line: error: message` (line 0: about the whole file) on\n"
      "stdout and exits 0 when every file compiles, 1 when one has errors, 2 when a file\n"
      "cannot be read or its stage is unknown, or on a usage error. Each file is compiled and\n"
      "linked alone, like `glslangValidator -l -d FILE`: the stage comes from the extension\n"
      "(.vert .frag .geom .tesc .tese .comp, .vs .fs .gs, x.frag.glsl) or --stage; the version\n"
      "from the file's own #version (1.10 without one; `100`, `300 es` ... are OpenGL ES).\n"
      "Lines are the file's own: `#line` directives are ignored (glslangValidator honours\n"
      "them), so that an editor jumps to the right line.\n\n"
      "With --sheet, the sheet's rules apply instead (`#version 330 core`); with --task too,\n"
      "a vertex and a fragment shader given together are linked and checked against the\n"
      "task's interface, as grading does.\n\n"
      "Examples:\n"
      "  shadergrade validate shaders/*.vert shaders/*.frag\n"
      "  shadergrade validate --stage frag effect.glsl\n"
      "  shadergrade validate --sheet exercises/sheet1 --task phong student/sheet1/phong.vert "
      "student/sheet1/phong.frag");
  cmd->add_option("FILE", opt->files, "shader files")->required();
  cmd->add_option("--stage", opt->stage, "the stage of every file, instead of its extension")
      ->check(CLI::IsMember({"vert", "frag", "geom", "tesc", "tese", "comp"}));
  CLI::Option* sheet =
      cmd->add_option("--sheet", opt->sheet, "check against this sheet's rules (folder or spec)");
  cmd->add_option("--task", opt->task, "the task whose shaders these are (needs --sheet)")
      ->needs(sheet);
  return {cmd, [opt] { return run_validate(*opt); }};
}

}  // namespace sg::cli
