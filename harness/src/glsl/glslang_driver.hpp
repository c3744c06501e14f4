// The only code that talks to glslang. It compiles, links and reflects, and
// copies what the checks need into plain structs, so that no glslang type (or
// its pool-allocated memory) outlives the call.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "glsl/info_log.hpp"
#include "glsl/syntax_scan.hpp"
#include "shadergrade/glsl.hpp"

namespace sg::glsl {

struct StageFacts {
  bool compiled = false;
  std::vector<LogEntry> log;
  // From the syntax scan (see SyntaxFacts), whether or not it compiled.
  std::vector<DeclaredVariable> globals;
  std::map<std::string, int> used;
  int max_depth = 0;
  int deepest_line = 0;
  bool depth_is_lower_bound = false;
  std::vector<int> endless_loops;
  std::vector<RunawayLoop> runaway_loops;
  std::vector<PrivateArray> private_arrays;
  // compile_stage with link_alone: the stage linked as a program by itself.
  bool linked_alone = false;
  std::vector<LogEntry> link_log;
};

struct ProgramFacts {
  StageFacts vertex;
  StageFacts fragment;
  bool link_attempted = false;
  bool linked = false;
  std::vector<LogEntry> link_log;
  ReflectedProgram reflection;                // when linked
  std::optional<std::string> internal_error;  // glslang threw or could not start
};

// Compiles one stage (`text` already prepared) and, with `link_alone` and
// when it compiled, links it as a program of that one stage. A source
// without #version is compiled as `default_version`, core profile from 150.
// Never throws.
StageFacts compile_stage(ShaderStage stage, const std::string& text, int default_version,
                         std::optional<std::string>* internal_error = nullptr,
                         bool link_alone = false);

// Compiles both stages and, when both compiled, links and reflects. Never throws.
// `default_version` as for compile_stage.
ProgramFacts compile_and_link(const std::string& vertex_text, const std::string& fragment_text,
                              int default_version);

// "vec3" for GL_FLOAT_VEC3 (0x8B51) and so on; "" when unknown.
std::string gl_type_name(int gl_type);

}  // namespace sg::glsl
